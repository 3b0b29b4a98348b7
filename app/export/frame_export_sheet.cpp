// --contact-sheet of a file and what every frame export shares: the options' defaults, the
// choice of export and placing the clock at a frame. Needs no FFmpeg (the sheet is a PNG).
#include <cmath>
#include <cstdio>

#include "app/cli/exit_codes.h"
#include "app/export/contact_sheet.h"
#include "app/export/frame_export.h"
#include "app/export/progress_bar.h"
#include "app/session/live_source.h"
#include "app/session/playback_source.h"
#include "stream/platform/interrupt.h"
#include "viewer/viewer.h"

namespace mocap::app {

// Places the clock at `position` frames (exact frames by number, so frame k is the file's
// frame k) and shows it: avatar 0, the timeline, the curves' and trail's samples.
void show_position(FrameExportSession& s, double position, bool prime_trail) {
  PlaybackClock& clock = s.playback.clock();
  const double nearest = std::round(position);
  if (std::abs(position - nearest) < 1e-6)
    clock.seek_frame(static_cast<std::size_t>(nearest));
  else
    clock.seek_time(position * clock.frame_time());
  s.playback.update_avatar(s.scene.avatars[0]);
  s.playback.describe(s.scene);
  if (prime_trail && s.scene.trail.joint >= 0) s.playback.prime_trail(s.scene);
  s.scene.record_live_samples(clock.time());
}

void apply_frame_export_defaults(ViewerOptions& o) {
  if (!o.contact_sheet.empty() && !o.was_given("size")) {
    o.width = kContactSheetTileWidth;
    o.height = kContactSheetTileHeight;
  }
}

int run_frame_export(const ViewerOptions& o, FrameExportSession session) {
  if (!o.video.empty() && !o.contact_sheet.empty()) {
    std::fprintf(stderr, "mocap-viewer: --video and --contact-sheet are two runs\n");
    return 2;
  }
  if (!o.video.empty() && session.live) return export_live_video(o, session);
  if (!session.playback.has_clip()) {
    std::fprintf(stderr, "mocap-viewer: %s needs a FILE.bvh (or --connect/--demo for --video)\n",
                 o.video.empty() ? "--contact-sheet" : "--video");
    return 2;
  }
  return o.video.empty() ? export_contact_sheet(o, session) : export_file_video(o, session);
}

int export_contact_sheet(const ViewerOptions& o, FrameExportSession& s) {
  PlaybackClock& clock = s.playback.clock();
  clock.pause();
  const std::vector<std::size_t> frames =
      contact_sheet_frames(clock.in_frame(), clock.out_frame(), o.every, o.every > 0 ? 0 : o.count);
  ContactSheet sheet(static_cast<int>(frames.size()), o.width, o.height);
  std::vector<unsigned char> rgba;
  glm::ivec2 size;
  platform::catch_interrupts();
  ProgressBar progress(o.contact_sheet, static_cast<long long>(frames.size()));
  for (std::size_t k = 0; k < frames.size(); ++k) {
    if (platform::interrupted()) {
      progress.finish();
      std::fprintf(stderr, "mocap-viewer: interrupted; %s not written\n", o.contact_sheet.c_str());
      return kExitInterrupted;
    }
    show_position(s, static_cast<double>(frames[k]), true);
    // As a screenshot: three frames, the third read (ImGui settles on the second).
    for (int i = 0; i < 3; ++i) s.view.frame(s.scene, s.connection, 1.0f / 60.0f);
    s.view.read_pixels(rgba, size);
    sheet.place(static_cast<int>(k), rgba.data(), contact_sheet_caption(frames[k], clock.time()));
    progress.update(static_cast<long long>(k + 1));
  }
  progress.finish();
  std::string error;
  if (!viewer::write_png(o.contact_sheet, sheet.rgba(), {sheet.width(), sheet.height()}, error)) {
    std::fprintf(stderr, "mocap-viewer: %s\n", error.c_str());
    return 1;
  }
  std::printf("wrote %s (%dx%d, %zu frames in %d columns)\n", o.contact_sheet.c_str(),
              sheet.width(), sheet.height(), frames.size(), sheet.columns());
  return 0;
}

}  // namespace mocap::app
