// bench_render_video_encode: what --video costs beside rendering, at 1280x720.
//   - rendering alone: the viewer's frame through OSMesa (llvmpipe) + read_pixels, a real
//     clip playing (pn-354-boxing-176f.bvh, or the demo clip when ../shared/data is absent);
//   - encoding alone, per format (H.264 MP4, GIF, VP9 WebM): VideoEncoder::write on frames
//     rendered beforehand (the encoder's own rate);
//   - the --video pipeline: render + queue to the encoder thread, MP4, until the file is done.
// Every figure is in frames per second with its ratio to the same-run rendering rate.
// Usage: bench_render_video_encode [FRAMES] [WxH]  (defaults 120, 1280x720)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "app/export/video_encode_thread.h"
#include "app/export/video_encoder.h"
#include "assets/embedded_assets.h"
#include "stream/bvh/bvh_reader.h"
#include "viewer/render/render_backend.h"
#include "viewer/viewer.h"

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

struct Bench {
  mocap::viewer::Scene scene;
  mocap::Clip clip;
  std::unique_ptr<mocap::viewer::RenderBackend> backend;
  std::unique_ptr<mocap::viewer::Viewer> view;
  mocap::viewer::ConnectionView connection;
  std::vector<unsigned char> rgba;

  // Renders clip frame `f` and reads it back (what --video does per frame).
  void render(std::size_t f) {
    scene.avatars[0].set_values(clip.frame(f % clip.frame_count));
    scene.frame_index = f % clip.frame_count;
    view->frame(scene, connection, 1.0f / 60.0f);
    glm::ivec2 size;
    view->read_pixels(rgba, size);
  }
};

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::max(10, std::atoi(argv[1])) : 120;
  int width = 1280, height = 720;
  if (argc > 2 && (std::sscanf(argv[2], "%dx%d", &width, &height) != 2 || width <= 0)) {
    std::fprintf(stderr, "usage: bench_render_video_encode [FRAMES] [WxH]\n");
    return 2;
  }
  Bench b;
  std::string error, source;
  b.backend = mocap::viewer::make_offscreen_backend(width, height, error);
  if (!b.backend) {
    std::fprintf(stderr, "bench_render_video_encode: %s\n", error.c_str());
    return 1;
  }
  const auto boxing =
      std::filesystem::path(MOCAP_SHARED_DATA_DIR) / "bvh" / "pn-354-boxing-176f.bvh";
  if (std::filesystem::exists(boxing)) {
    b.clip = mocap::read_bvh_file(boxing);
    source = "pn-354-boxing-176f.bvh";
  } else {
    b.clip = mocap::read_bvh(mocap::assets::source("demo.bvh"), "demo.bvh");
    source = "assets/demo.bvh (../shared/data absent)";
  }
  b.scene.avatars.emplace_back();
  b.scene.avatars[0].name = "bench";
  b.scene.avatars[0].set_skeleton(b.clip.skeleton);
  b.scene.frame_count = b.clip.frame_count;
  mocap::viewer::ViewerSettings settings;
  settings.deterministic = true;
  b.view = std::make_unique<mocap::viewer::Viewer>(*b.backend, settings);
  if (!b.view->init(error)) {
    std::fprintf(stderr, "bench_render_video_encode: %s\n", error.c_str());
    return 1;
  }
  for (int i = 0; i < 5; ++i) b.render(0);  // shader compile, JIT

  // Rendering alone; the last 30 pictures are kept for the encoders.
  std::vector<std::vector<unsigned char>> pictures;
  auto t = Clock::now();
  for (int i = 0; i < frames; ++i) {
    b.render(static_cast<std::size_t>(i));
    if (i >= frames - 30) pictures.push_back(b.rgba);
  }
  const double render_fps = frames / seconds_since(t);
  std::printf("bench_render_video_encode: %dx%d, %d frames of %s, %s\n", width, height, frames,
              source.c_str(), b.backend->description().c_str());
  std::printf("%-44s %9.1f frames/s  (baseline)\n", "render + read_pixels alone", render_fps);

  const auto dir = std::filesystem::temp_directory_path();
  mocap::app::VideoSettings vs;
  vs.width = width;
  vs.height = height;
  vs.rate = {60, 1};
  for (const char* name : {"bench.mp4", "bench.gif", "bench.webm"}) {
    mocap::app::VideoEncoder encoder;
    const auto path = dir / name;
    if (!encoder.open(path, vs, error)) {
      std::printf("%s: %s\n", name, error.c_str());
      continue;
    }
    t = Clock::now();
    for (int i = 0; i < frames; ++i)
      if (!encoder.write(pictures[static_cast<std::size_t>(i) % pictures.size()].data(), error))
        break;
    const bool ok = encoder.finish(error);
    const double fps = frames / seconds_since(t);
    const auto bytes = ok ? std::filesystem::file_size(path) : 0;
    std::printf(
        "%-44s %9.1f frames/s  ratio to rendering %.2f  (%.0f kB)\n",
        (std::string("encode alone, ") + mocap::app::to_string(*mocap::app::video_format_for(name)))
            .c_str(),
        fps, fps / render_fps, static_cast<double>(bytes) / 1024.0);
    std::filesystem::remove(path);
  }

  // The --video pipeline: render and queue (waiting when full), the encoder thread behind.
  mocap::app::VideoEncodeThread queue(8);
  const auto path = dir / "bench-pipeline.mp4";
  if (!queue.open(path, vs, error)) {
    std::printf("pipeline: %s\n", error.c_str());
    return 1;
  }
  t = Clock::now();
  for (int i = 0; i < frames; ++i) {
    b.render(static_cast<std::size_t>(i));
    queue.push(b.rgba.data(), i, true);
  }
  if (!queue.finish(error)) std::printf("pipeline: %s\n", error.c_str());
  const double pipeline_fps = frames / seconds_since(t);
  std::printf("%-44s %9.1f frames/s  ratio to rendering %.2f  (peak queue %zu)\n",
              "--video pipeline (render + encoder thread)", pipeline_fps, pipeline_fps / render_fps,
              queue.peak_queued());
  std::filesystem::remove(path);
  return 0;
}
