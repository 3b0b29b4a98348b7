// bench_render_frame: the viewer's frame at 1280x720 through OSMesa (llvmpipe), all panels
// open, sensor labels on, a real clip playing (pn-354-boxing-176f.bvh, or the T-pose with
// changing values when ../shared/data is absent). glFinish ends every frame.
//
// Prints, over 300 frames (median and 95th percentile):
//   - frame time (wall, FK to glFinish) against a same-run baseline: clear + glFinish only;
//   - the render thread's own CPU time outside the GL driver: FK + instance lists + ImGui
//     NewFrame..Render (panels, table, labels); target < 1 ms;
//   - GL submission (SceneRenderer::draw + ImGui_ImplOpenGL3_RenderDrawData) and the
//     glFinish wait, which are llvmpipe's work;
//   - operator new calls per frame in steady state (expected 0).
// Usage: bench_render_frame [FRAMES] [WxH]  (defaults 300, 1280x720)
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <string>
#include <vector>

#include "stream/bvh/bvh_reader.h"
#include "stream/model/neuron_skeleton.h"
#include "support/allocation_counter.h"
#include "viewer/render/render_backend.h"
#include "viewer/viewer.h"

// Every operator new in the process is counted (tests/support/counting_new.cpp), to check
// that a steady-state frame allocates nothing (ImGui and Mesa use malloc directly and are
// not counted).

namespace {

using Clock = std::chrono::steady_clock;
double ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

struct Stats {
  double median = 0, p95 = 0;
};
Stats stats(std::vector<double> v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  return {v[v.size() / 2], v[std::min(v.size() - 1, v.size() * 95 / 100)]};
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::max(10, std::atoi(argv[1])) : 300;
  int width = 1280, height = 720;
  if (argc > 2 &&
      (std::sscanf(argv[2], "%dx%d", &width, &height) != 2 || width <= 0 || height <= 0)) {
    std::fprintf(stderr, "usage: bench_render_frame [FRAMES] [WxH]\n");
    return 2;
  }
  std::string error;
  auto backend = mocap::viewer::make_offscreen_backend(width, height, error);
  if (!backend) {
    std::fprintf(stderr, "bench_render_frame: %s\n", error.c_str());
    return 1;
  }

  mocap::viewer::Scene scene;
  scene.avatars.emplace_back();
  mocap::viewer::Avatar& avatar = scene.avatars.back();
  mocap::Clip clip;
  const auto boxing =
      std::filesystem::path(MOCAP_SHARED_DATA_DIR) / "bvh" / "pn-354-boxing-176f.bvh";
  std::string source;
  if (std::filesystem::exists(boxing)) {
    clip = mocap::read_bvh_file(boxing);
    source = "pn-354-boxing-176f.bvh (" + std::to_string(clip.frame_count) + " frames, looped)";
  } else {
    // No shared data: the Neuron 354-value skeleton with every angle swinging.
    clip.skeleton =
        mocap::neuron_skeleton(mocap::StreamLayout{mocap::NeuronVariant::AxisNeuron, true});
    clip.frame_count = 120;
    clip.values.resize(clip.frame_count * clip.skeleton.values_per_frame);
    for (std::size_t f = 0; f < clip.frame_count; ++f) {
      auto v = clip.frame(f);
      for (std::size_t j = 0; j < clip.skeleton.joints.size(); ++j) {
        const auto& joint = clip.skeleton.joints[j];
        for (std::size_t k = 0; k < joint.channels.size(); ++k)
          v[joint.first_value + k] =
              mocap::is_rotation(joint.channels[k])
                  ? 20.0f * std::sin(0.05f * static_cast<float>(f) + static_cast<float>(j + k))
                  : joint.offset[static_cast<int>(mocap::axis_of(joint.channels[k]))];
      }
    }
    source = "T-pose skeleton with synthetic angles (../shared/data absent)";
  }
  avatar.name = "bench";
  avatar.set_skeleton(clip.skeleton);
  avatar.set_values(clip.frame(0));
  scene.source = "bench";
  scene.frame_count = clip.frame_count;
  scene.playing = true;

  mocap::viewer::ViewerSettings settings;
  settings.panels = {true, true, true, true, true};
  settings.overlay = mocap::viewer::OverlayMode::Sensor;
  mocap::viewer::Viewer view(*backend, settings);
  if (!view.init(error)) {
    std::fprintf(stderr, "bench_render_frame: %s\n", error.c_str());
    return 1;
  }
  scene.selected_joint = avatar.skeleton.find("RightForeArm");
  mocap::viewer::ConnectionView connection;
  connection.bad_frames = {{"bad value count", 3}, {"not a number", 1}};
  connection.avatars = {"Avatar00"};
  connection.format = "text";
  connection.layout = "354 values: displacement, no reference";

  std::printf("bench_render_frame: %dx%d, %s\n", width, height, backend->description().c_str());
  std::printf("  clip: %s; all panels, sensor labels, %zu joints\n", source.c_str(),
              avatar.skeleton.joints.size());

  // Warm-up: shader compile, JIT, font atlas, table layout.
  for (int i = 0; i < 10; ++i) view.frame(scene, connection, 1.0f / 60.0f);

  std::vector<double> empty_ms;
  for (int i = 0; i < frames; ++i) {
    const auto t0 = Clock::now();
    view.empty_frame();
    empty_ms.push_back(ms(t0, Clock::now()));
  }

  std::vector<double> frame_ms, own_ms, fk_ms, scene_ms, ui_ms, gl_ms, present_ms;
  frame_ms.reserve(frames);
  std::uint64_t allocations = 0;
  auto measure = [&](bool record_allocations) {
    frame_ms.clear();
    own_ms.clear();
    fk_ms.clear();
    scene_ms.clear();
    ui_ms.clear();
    gl_ms.clear();
    present_ms.clear();
    for (auto* v : {&frame_ms, &own_ms, &fk_ms, &scene_ms, &ui_ms, &gl_ms, &present_ms})
      v->reserve(static_cast<std::size_t>(frames));
    allocations = 0;
    for (int i = 0; i < frames; ++i) {
      const std::size_t f = static_cast<std::size_t>(i) % clip.frame_count;
      const std::uint64_t before = mocap::test::allocations();
      const auto t0 = Clock::now();
      avatar.set_values(clip.frame(f));  // FK
      scene.frame_index = f;
      const auto t1 = Clock::now();
      view.frame(scene, connection, 1.0f / 60.0f);
      const auto t2 = Clock::now();
      if (record_allocations) allocations += mocap::test::allocations() - before;
      const auto& t = view.timings();
      frame_ms.push_back(ms(t0, t2));
      fk_ms.push_back(ms(t0, t1));
      scene_ms.push_back(t.scene_ms);
      ui_ms.push_back(t.ui_ms);
      gl_ms.push_back(t.gl_ms);
      present_ms.push_back(t.present_ms);
      own_ms.push_back(ms(t0, t1) + t.own_cpu_ms());
    }
  };
  auto report = [&](const char* title) {
    const Stats e = stats(empty_ms), fr = stats(frame_ms), own = stats(own_ms);
    std::printf("\n  %s\n", title);
    std::printf("    frame (FK .. glFinish)     median %7.3f ms  p95 %7.3f ms\n", fr.median,
                fr.p95);
    std::printf(
        "    baseline clear + glFinish  median %7.3f ms  p95 %7.3f ms  (frame / baseline = "
        "%.1fx)\n",
        e.median, e.p95, fr.median / std::max(e.median, 1e-6));
    std::printf(
        "    own CPU outside GL         median %7.3f ms  p95 %7.3f ms  (target < 1 ms: %s)\n",
        own.median, own.p95, own.median < 1.0 ? "met" : "NOT met");
    std::printf(
        "      FK %.3f | instances+camera %.3f | ImGui NewFrame..Render %.3f ms (medians)\n",
        stats(fk_ms).median, stats(scene_ms).median, stats(ui_ms).median);
    std::printf("    GL submission              median %7.3f ms\n", stats(gl_ms).median);
    std::printf("    glFinish wait (llvmpipe)   median %7.3f ms\n", stats(present_ms).median);
    std::printf("    operator new per frame     %.2f (%llu over %d frames)\n",
                static_cast<double>(allocations) / frames,
                static_cast<unsigned long long>(allocations), frames);
  };

  // Where llvmpipe's time goes: each pass of the 3D view ended by glFinish.
  {
    view.renderer().set_profile_passes(true);
    double pass[5] = {0, 0, 0, 0, 0};
    const int n = std::min(frames, 60);
    for (int i = 0; i < n; ++i) {
      view.frame(scene, connection, 1.0f / 60.0f);
      for (int k = 0; k < 5; ++k) pass[k] += view.renderer().stats().pass_ms[k] / n;
    }
    view.renderer().set_profile_passes(false);
    std::printf(
        "\n  3D passes, each ended by glFinish (mean of %d frames): clear %.2f | grid %.2f | "
        "shadow %.2f | bones+joints %.2f | MSAA resolve %.2f ms; %d draw calls\n",
        n, pass[0], pass[1], pass[2], pass[3], pass[4], view.renderer().stats().draw_calls);
  }

  measure(false);  // one pass to grow every buffer (instance lists, table rows, labels)
  measure(true);
  report("all panels + sensor labels");

  view.settings().panels = {};
  view.settings().overlay = mocap::viewer::OverlayMode::None;
  for (int i = 0; i < 5; ++i) view.frame(scene, connection, 1.0f / 60.0f);
  measure(true);
  report("3D view only (no panels, no labels), 4x MSAA");

  // The same without multisampling: what the MSAA target and its resolve cost on llvmpipe.
  {
    mocap::viewer::ViewerSettings plain;
    plain.msaa_samples = 0;
    mocap::viewer::Viewer view_plain(*backend, plain);
    if (!view_plain.init(error)) return 1;
    for (int i = 0; i < 10; ++i) view_plain.frame(scene, connection, 1.0f / 60.0f);
    frame_ms.clear();
    std::vector<double> plain_ms;
    for (int i = 0; i < frames; ++i) {
      const std::size_t f = static_cast<std::size_t>(i) % clip.frame_count;
      const auto t0 = Clock::now();
      avatar.set_values(clip.frame(f));
      view_plain.frame(scene, connection, 1.0f / 60.0f);
      plain_ms.push_back(ms(t0, Clock::now()));
    }
    const Stats p = stats(plain_ms);
    std::printf(
        "\n  3D view only, no MSAA\n    frame (FK .. glFinish)     median %7.3f ms  p95 %7.3f ms\n",
        p.median, p.p95);
  }
  return 0;
}
