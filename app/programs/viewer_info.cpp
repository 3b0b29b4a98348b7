// mocap-viewer --info FILE.bvh: one "key: value" a line about a file; a bad file exits 1
// with its file:line:col error on stderr.
#include <cstdio>
#include <string>

#include "app/programs/command_clip.h"
#include "app/cli/viewer_options.h"
#include "stream/bvh/bvh_reader.h"
#include "stream/bvh/bvh_writer.h"
#include "stream/model/neuron_skeleton.h"

namespace mocap::app {
namespace {

std::string number(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

}  // namespace

int run_info(const ViewerOptions& options) {
  Clip clip;
  if (const int code = load_command_clip(options, "--info", clip)) return code;
  const Skeleton& s = clip.skeleton;
  std::string orders;
  for (EulerOrder o : s.rotation_orders()) {
    if (!orders.empty()) orders += ", ";
    orders += to_string(o);
  }
  std::string frame_time;
  append_double(clip.frame_time, frame_time);
  const auto neuron = recognize_neuron(s);
  std::string skeleton = "generic", layout = "generic";
  if (neuron) {
    skeleton = "Neuron (" + std::string(to_string(neuron->layout.variant)) + "), " +
               (neuron->layout.displacement ? "with displacement" : "no displacement") +
               (neuron->layout.reference ? ", with reference" : ", no reference");
    layout = describe(neuron->layout);
  }
  std::printf("file: %s\n", options.file.c_str());
  std::printf("joints: %zu\n", s.joints.size());
  std::printf("end sites: %zu\n", s.end_sites.size());
  std::printf("frames: %zu\n", clip.frame_count);
  std::printf("frame time: %s\n", frame_time.c_str());
  std::printf("frame rate: %s\n",
              clip.frame_time > 0 ? number(1.0 / clip.frame_time).c_str() : "n/a");
  std::printf("duration: %s\n",
              number(static_cast<double>(clip.frame_count) * clip.frame_time).c_str());
  std::printf("values per frame: %zu\n", s.values_per_frame);
  std::printf("rotation orders: %s\n", orders.empty() ? "none" : orders.c_str());
  std::printf("skeleton: %s\n", skeleton.c_str());
  std::printf("detected layout: %s\n", layout.c_str());
  return 0;
}

}  // namespace mocap::app
