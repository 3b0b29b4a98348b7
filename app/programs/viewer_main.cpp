// mocap-viewer entry point: parses the command line (the options table,
// app/cli/viewer_options.h) and dispatches to one command.
#include <CLI/CLI.hpp>

#include "app/cli/command_docs.h"
#include "app/cli/exit_codes.h"
#include "app/cli/viewer_options.h"
#include "stream/platform/process.h"

using mocap::app::ViewerOptions;

int main(int argc, char** argv) {
  mocap::platform::prepare_process(argc, argv);
  ViewerOptions o;
  CLI::App cli{"mocap-viewer: live Perception Neuron viewer and BVH player"};
  cli.allow_windows_style_options(false);  // "/work/take.bvh" is a path, not an option
  mocap::app::add_command_line(cli, o);
  cli.footer(mocap::app::exit_status_help());
  if (mocap::app::print_docs_if_asked(argc, argv, mocap::app::viewer_command_doc(cli)))
    return mocap::app::kExitDone;
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return mocap::app::parse_error_exit(cli, e);
  }
  mocap::app::finish_command_line(cli, o);

  if (o.info) return mocap::app::run_info(o);
  if (!o.export_positions.empty()) return mocap::app::run_export_positions(o);
  if (!o.export_angles.empty()) return mocap::app::run_export_angles(o);
  if (o.headless && !o.renders_to_file() && (!o.connect.empty() || o.demo))
    return mocap::app::run_headless_record(o);
  return mocap::app::run_viewer(o);
}
