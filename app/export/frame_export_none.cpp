// --video in a build without FFmpeg (MOCAP_BUILD_VIDEO=OFF, as the Windows cross-build):
// one line says so; contact sheets and screenshots need no encoder and stay.
#include <cstdio>

#include "app/export/frame_export.h"

namespace mocap::app {
namespace {

int no_clips() {
  std::fputs(
      "mocap-viewer: this build has no clips (--video): it was built without FFmpeg; "
      "--screenshot and --contact-sheet work\n",
      stderr);
  return 2;
}

}  // namespace

bool clips_available() {
  return false;
}
int export_file_video(const ViewerOptions&, FrameExportSession&) {
  return no_clips();
}
int export_live_video(const ViewerOptions&, FrameExportSession&) {
  return no_clips();
}

}  // namespace mocap::app
