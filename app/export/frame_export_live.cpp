// --video of the live stream (--connect / --demo, headless, --duration S): every time a new
// frame arrives the view renders it and the pixels are queued to the encoder thread; the
// loop never waits for the codec (a full queue drops the frame and says so at the end). The
// clip runs at the stream's rate: each picture is placed at its frame's receive time.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "app/export/frame_export.h"
#include "app/export/progress_bar.h"
#include "app/export/video_encode_thread.h"
#include "app/session/live_source.h"
#include "stream/platform/interrupt.h"
#include "viewer/viewer.h"

namespace mocap::app {
namespace {

// The stream's rate in whole frames per second: from the median time between frames (the
// steadiest figure), else the count over the last second; snapped to a usual rate, since a
// loaded machine's jitter is no reason for an odd clip rate.
int stream_rate(const ClientStatus& status) {
  double rate = status.median_inter_arrival_ms > 0 ? 1000.0 / status.median_inter_arrival_ms
                                                   : status.frames_per_s;
  if (rate > 0) rate = 1.0 / snap_frame_time(1.0 / rate);
  return std::clamp(static_cast<int>(std::lround(rate)), 1, 1000);
}

}  // namespace

int export_live_video(const ViewerOptions& o, FrameExportSession& s) {
  if (!(o.duration > 0)) {
    std::fprintf(stderr, "mocap-viewer: --video from a live stream needs --duration S\n");
    return 2;
  }
  LiveSource& live = *s.live;
  platform::catch_interrupts();
  // A second of the stream first: its rate decides the clip's.
  if (!live.wait_for_frames(s.scene, s.view.settings(), s.connection, 1.0, 6.0)) {
    const ClientStatus& st = live.client().status();
    std::fprintf(stderr, "mocap-viewer: no live frames from %s within 6 s (%s%s%s)\n",
                 live.source_text().c_str(), std::string(to_string(st.state)).c_str(),
                 st.reason[0] ? ": " : "", st.reason.data());
    return 1;
  }
  VideoSettings settings;
  settings.width = o.width;
  settings.height = o.height;
  settings.rate = {
      o.fps > 0 ? static_cast<int>(std::lround(o.fps)) : stream_rate(live.client().status()), 1};
  if (const auto format = video_format_for(o.video); format && o.fps <= 0)
    settings.rate = playable_rate(*format, settings.rate);
  VideoEncodeThread encoder(32);
  std::string error;
  if (!encoder.open(o.video, settings, error)) {
    std::fprintf(stderr, "mocap-viewer: %s\n", error.c_str());
    return 1;
  }
  for (int i = 0; i < 2; ++i) s.view.frame(s.scene, s.connection, 1.0f / 60.0f);

  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const std::int64_t t0_ns = steady_now_ns();
  const long long expected = std::llround(o.duration * settings.rate.value());
  ProgressBar progress(o.video, expected);
  std::vector<unsigned char> rgba;
  glm::ivec2 size;
  std::int64_t last_index = -1;
  for (;;) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    if (elapsed >= o.duration || platform::interrupted()) break;
    if (live.update(s.scene, s.view.settings(), s.connection) == 0) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    s.scene.record_live_samples(static_cast<double>(steady_now_ns()) * 1e-9);
    s.view.frame(s.scene, s.connection, 1.0f / static_cast<float>(settings.rate.value()));
    s.view.read_pixels(rgba, size);
    const std::int64_t received = live.client().frame(0).receive_time_ns;
    const double at_s = static_cast<double>(std::max(received, t0_ns) - t0_ns) * 1e-9;
    const std::int64_t index = std::max(
        last_index + 1, static_cast<std::int64_t>(std::llround(at_s * settings.rate.value())));
    if (encoder.push(rgba.data(), index, false)) last_index = index;
    progress.update(std::llround(elapsed * settings.rate.value()));
  }
  progress.update(expected);
  progress.finish();
  if (const int code = finish_clip(encoder, o.video)) return code;
  std::printf(
      "wrote %s (%s, %dx%d, %llu pictures of %s at %d frames/s; %llu dropped by a full queue, "
      "peak queue %zu)\n",
      o.video.c_str(), to_string(*video_format_for(o.video)), settings.width, settings.height,
      static_cast<unsigned long long>(encoder.encoded()), live.source_text().c_str(),
      settings.rate.num, static_cast<unsigned long long>(encoder.dropped()), encoder.peak_queued());
  return 0;
}

}  // namespace mocap::app
