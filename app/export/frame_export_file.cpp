// --video of a file: the playback clock is placed at each output frame (the take's own
// frames, or --fps N resampled through the playback interpolation, at --speed), the view
// renders it offscreen and the pixels go to the encoder thread. Every view option of a
// screenshot applies, so a clip is one command line.
#include <cmath>
#include <cstdio>

#include "app/cli/exit_codes.h"
#include "app/export/frame_export.h"
#include "app/export/progress_bar.h"
#include "app/export/video_encode_thread.h"
#include "app/session/playback_source.h"
#include "stream/platform/interrupt.h"
#include "viewer/viewer.h"

extern "C" {
#include <libavutil/rational.h>
}

namespace mocap::app {
namespace {

FrameRate rate_of(double fps) {
  const AVRational q = av_d2q(fps, 1001);
  return {q.num, q.den};
}

}  // namespace

bool clips_available() {
  return true;
}

int export_file_video(const ViewerOptions& o, FrameExportSession& s) {
  PlaybackClock& clock = s.playback.clock();
  clock.pause();
  const double frame_time = clock.frame_time();
  const FrameRate take_rate = frame_rate_of(frame_time);
  VideoSettings settings;
  settings.rate = o.fps > 0 ? rate_of(o.fps) : take_rate;
  if (const auto format = video_format_for(o.video); format && o.fps <= 0) {
    int nth = 1;
    settings.rate = playable_rate(*format, take_rate, &nth);
    if (nth > 1)
      std::fprintf(stderr,
                   "mocap-viewer: a GIF plays at most 50 frames/s: every %s frame, %.3f frames/s "
                   "(--fps N to choose)\n",
                   nth == 2 ? "second" : (std::to_string(nth) + "th").c_str(),
                   settings.rate.value());
  }
  settings.width = o.width;
  settings.height = o.height;
  // Output frame i shows clip position in + i * step frames.
  const double step = clock.speed() / (settings.rate.value() * frame_time);
  const auto in = static_cast<double>(clock.in_frame()),
             out = static_cast<double>(clock.out_frame());
  const long long frames = static_cast<long long>(std::floor((out - in) / step + 1e-6)) + 1;

  VideoEncodeThread encoder(8);
  std::string error;
  if (!encoder.open(o.video, settings, error)) {
    std::fprintf(stderr, "mocap-viewer: %s\n", error.c_str());
    return 1;
  }
  platform::catch_interrupts();
  viewer::ConnectionView& connection = s.connection;
  // ImGui's tables settle on their second frame: two frames at the start before the first.
  show_position(s, in, true);
  for (int i = 0; i < 2; ++i) s.view.frame(s.scene, connection, 1.0f / 60.0f);
  std::vector<unsigned char> rgba;
  glm::ivec2 size;
  ProgressBar progress(o.video, frames);
  for (long long i = 0; i < frames; ++i) {
    if (platform::interrupted()) break;
    if (i) show_position(s, in + static_cast<double>(i) * step, false);
    s.view.frame(s.scene, connection, static_cast<float>(1.0 / settings.rate.value()));
    s.view.read_pixels(rgba, size);
    if (!encoder.push(rgba.data(), i, true)) break;
    progress.update(i + 1);
  }
  progress.finish();
  if (const int code = finish_clip(encoder, o.video)) return code;
  std::printf("wrote %s (%s, %dx%d, %lld frames at %.3f frames/s, frames %zu..%zu)\n",
              o.video.c_str(), to_string(*video_format_for(o.video)), settings.width,
              settings.height, frames, settings.rate.value(), clock.in_frame(), clock.out_frame());
  return 0;
}

int finish_clip(VideoEncodeThread& encoder, const std::string& path) {
  if (platform::interrupted()) {
    encoder.abort();
    std::fprintf(stderr, "mocap-viewer: interrupted; %s not written\n", path.c_str());
    return kExitInterrupted;
  }
  std::string error;
  if (!encoder.finish(error)) {
    std::fprintf(stderr, "mocap-viewer: %s: %s\n", path.c_str(), error.c_str());
    return 1;
  }
  return 0;
}

}  // namespace mocap::app
