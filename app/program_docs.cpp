// The man pages' words around the options of mocap-viewer and mocap-stream-sim: summary,
// description, examples, files. The options themselves come from the command line.
#include <CLI/CLI.hpp>

#include "app/command_docs.h"

namespace mocap::app {

CommandDoc viewer_command_doc(const CLI::App& cli) {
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
      "display. Exit status: 0 on success, 1 when a file or the connection fails, 2 for bad "
      "options, 130 when interrupted (an export then leaves no file).";
  d.options = doc_options_of(cli);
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

CommandDoc sim_command_doc(const CLI::App& cli) {
  CommandDoc d;
  d.program = "mocap-stream-sim";
  d.summary = "serve a .bvh clip as a Perception Neuron (Axis Neuron) stream";
  d.synopsis = "FILE.bvh [OPTIONS]";
  d.description =
      "mocap-stream-sim is a sender emulator: it listens for TCP clients as Axis Neuron does "
      "(several at once) and sends the clip's frames as text or binary BVH data at the clip's "
      "rate, optionally as UDP datagrams too, so the viewer can be tried without a suit.";
  d.options = doc_options_of(cli);
  d.examples = {
      {"mocap-stream-sim take.bvh --port 7001 --format binary --loop",
       "serve a take forever, binary frames"},
      {"mocap-stream-sim take.bvh --port 0", "pick a free port and print it"},
  };
  return d;
}

}  // namespace mocap::app
