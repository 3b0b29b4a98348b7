// --video and --contact-sheet in a build without FFmpeg (MOCAP_BUILD_VIDEO=OFF).
#include <cstdio>

#include "app/export/frame_export.h"

namespace mocap::app {

void apply_frame_export_defaults(ViewerOptions&) {}

int run_frame_export(const ViewerOptions&, FrameExportSession) {
  std::fputs("mocap-viewer: built without video export (MOCAP_BUILD_VIDEO=OFF)\n", stderr);
  return 2;
}

}  // namespace mocap::app
