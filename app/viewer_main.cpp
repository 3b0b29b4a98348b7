// mocap-viewer entry point: parses the command line (the options table,
// app/viewer_options.h) and dispatches to one command.
#include <CLI/CLI.hpp>

#include "app/process_setup.h"
#include "app/viewer_options.h"

using mocap::app::ViewerOptions;

int main(int argc, char** argv) {
  mocap::app::prepare_process();
  ViewerOptions o;
  CLI::App cli{"mocap-viewer: live Perception Neuron viewer and BVH player"};
  cli.allow_windows_style_options(false);  // "/work/take.bvh" is a path, not an option
  mocap::app::add_command_line(cli, o);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e);
  }
  mocap::app::finish_command_line(cli, o);

  if (o.info) return mocap::app::run_info(o);
  if (!o.export_positions.empty()) return mocap::app::run_export_positions(o);
  if (!o.export_angles.empty()) return mocap::app::run_export_angles(o);
  if (o.headless && o.screenshot.empty() && (!o.connect.empty() || o.demo))
    return mocap::app::run_headless_record(o);
  return mocap::app::run_viewer(o);
}
