// Placeholder for mocap-viewer's run_info (to be written).
#include <cstdio>

#include "app/viewer_options.h"

namespace mocap::app {
int run_info(const ViewerOptions&) {
  std::fputs("mocap-viewer: run_info is not implemented yet\n", stderr);
  return 2;
}
}  // namespace mocap::app
