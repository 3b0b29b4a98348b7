// The headless outputs that render many frames, beside --screenshot: --video of a file's
// frames (app/export/frame_export_file.cpp), --video of the live stream for --duration S
// (app/export/frame_export_live.cpp) and --contact-sheet (app/export/frame_export_sheet.cpp).
// run_viewer builds the view and the scene as for a screenshot and hands them over here.
#pragma once
#include <string>
#include <vector>

#include "app/cli/viewer_options.h"

namespace mocap::viewer {
class Viewer;
struct Scene;
struct ConnectionView;
}  // namespace mocap::viewer

namespace mocap::app {

class PlaybackSource;
class LiveSource;

struct FrameExportSession {
  viewer::Viewer& view;
  viewer::Scene& scene;
  PlaybackSource& playback;
  LiveSource* live;  // --connect / --demo, else nullptr
  viewer::ConnectionView& connection;
};

inline bool wants_frame_export(const ViewerOptions& o) {
  return !o.video.empty() || !o.contact_sheet.empty();
}
// Option defaults of these outputs, before the view is built: a contact sheet's tile size
// (kContactSheetTileWidth) unless --size says otherwise.
void apply_frame_export_defaults(ViewerOptions& o);
// Runs the export; returns the exit code (app/cli/exit_codes.h; interrupted: then no output
// file is left).
int run_frame_export(const ViewerOptions& o, FrameExportSession session);

// Whether this build encodes clips (--video): false without FFmpeg, where a contact sheet
// and a screenshot are the frame exports there are.
bool clips_available();
// Places the clock at `position` frames (exact frames by number) and shows it.
void show_position(FrameExportSession& s, double position, bool prime_trail);

// The pieces, one file each.
int export_file_video(const ViewerOptions& o, FrameExportSession& s);
int export_live_video(const ViewerOptions& o, FrameExportSession& s);
int export_contact_sheet(const ViewerOptions& o, FrameExportSession& s);

class VideoEncodeThread;
// The end of a clip, the same for a file and a live stream: an interrupt drops it, an
// encoder error is said; the exit code (done when the clip is written).
int finish_clip(VideoEncodeThread& encoder, const std::string& path);

}  // namespace mocap::app
