// Placeholder for mocap-viewer's run_viewer (to be written).
#include <cstdio>

#include "app/viewer_options.h"

namespace mocap::app {
int run_viewer(const ViewerOptions&) {
  std::fputs("mocap-viewer: run_viewer is not implemented yet\n", stderr);
  return 2;
}
}  // namespace mocap::app
