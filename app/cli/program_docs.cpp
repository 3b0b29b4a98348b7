// mocap-stream-sim's man page: the words around its options (which come from its CLI11
// command line).
#include <CLI/CLI.hpp>

#include "app/cli/command_docs.h"

namespace mocap::app {

CommandDoc sim_command_doc(const CLI::App& cli) {
  CommandDoc d;
  d.program = "mocap-stream-sim";
  d.summary = "serve a .bvh clip as a Perception Neuron (Axis Neuron) stream";
  d.synopsis = "FILE.bvh [OPTIONS]";
  d.description =
      "mocap-stream-sim is a sender emulator: it listens for TCP clients as Axis Neuron does "
      "(several at once) and sends the clip's frames as text or binary BVH data at the clip's "
      "rate, optionally as UDP datagrams too, so the viewer can be tried without a suit. "
      "Ctrl+C is its normal end: it then exits as done.";
  d.interruptible = false;
  d.options = doc_options_of(cli);
  d.examples = {
      {"mocap-stream-sim take.bvh --port 7001 --format binary --loop",
       "serve a take forever, binary frames"},
      {"mocap-stream-sim take.bvh --port 0", "pick a free port and print it"},
  };
  return d;
}

}  // namespace mocap::app
