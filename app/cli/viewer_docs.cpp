// mocap-viewer's man page and completion: the options from the options table
// (app/cli/viewer_options.h, by-name iteration), the words around them here.
#include <CLI/CLI.hpp>

#include "app/cli/command_docs.h"
#include "app/cli/option_values.h"
#include "app/cli/viewer_options.h"

namespace mocap::app {
namespace {

// Every command-line row of the table, in --help order.
std::vector<DocOption> doc_options_of_table() {
  std::vector<DocOption> out;
  for (const OptionInfo& row : option_table()) {
    if (!row.on_command_line()) continue;  // settings.ini only
    DocOption d;
    d.help = option_help(row);
    if (row.min)
      d.range =
          option_values::format_double(*row.min) + ".." + option_values::format_double(*row.max);
    if (row.positional) {
      d.positional = row.name;
      d.takes_path = true;
    } else {
      if (!row.short_flag.empty()) d.flags.push_back(row.short_flag);
      d.flags.push_back(row.long_flag);
      if (!row.negation.empty()) d.flags.push_back(row.negation);
      d.value_name = row.size ? "WxH" : row.value_name;
      d.choices = row.choices;
      d.takes_path = d.choices.empty() && !d.value_name.empty() && mentions_path(d.help, "");
    }
    out.push_back(std::move(d));
  }
  out.push_back({{"-h", "--help"}, "", "", "print the options and exit", {}, false, ""});
  return out;
}

}  // namespace

CommandDoc viewer_command_doc(const CLI::App&) {
  CommandDoc d;
  d.program = "mocap-viewer";
  d.summary = "live Perception Neuron motion capture viewer and BVH player";
  d.synopsis = "[OPTIONS] [FILE.bvh]";
  d.description =
      "mocap-viewer connects to an Axis Neuron or Perception Axis sender over TCP or UDP and "
      "shows the 59-bone skeleton, fingers included, in real time; it records the stream "
      "losslessly to .bvh and plays any .bvh file.\n\n"
      "Every setting is also an option, so a screenshot, a clip or a contact sheet is "
      "reproducible from one command line; --headless renders them through OSMesa without a "
      "display.";
  d.options = doc_options_of_table();
  d.examples = {
      {"mocap-viewer --demo", "the built-in sender streams the demo clip over loopback TCP"},
      {"mocap-viewer --connect 192.168.1.20:7001", "live from Axis Neuron"},
      {"mocap-viewer take.bvh", "play a file"},
      {"mocap-viewer --headless --video take.mp4 --camera side take.bvh",
       "every frame of the take as H.264 at its own rate (.gif and .webm too)"},
      {"mocap-viewer --headless --contact-sheet sheet.png --count 12 take.bvh",
       "twelve evenly spaced frames in a grid with frame numbers and times"},
      {"mocap-viewer --headless --connect HOST:PORT --video live.mp4 --duration 30",
       "thirty seconds of the live view"},
      {"mocap-viewer --connect HOST:PORT --record out.bvh --headless --duration 60",
       "record a minute without a window"},
  };
  d.files =
      "$XDG_CONFIG_HOME/mocap-viewer/settings.ini (or ~/.config/mocap-viewer/settings.ini): the "
      "settings of a window session; imgui.ini beside it: the window layout.";
  return d;
}

}  // namespace mocap::app
