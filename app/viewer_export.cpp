// Placeholder for mocap-viewer's run_export_positions (to be written).
#include <cstdio>

#include "app/viewer_options.h"

namespace mocap::app {
int run_export_positions(const ViewerOptions&) {
  std::fputs("mocap-viewer: run_export_positions is not implemented yet\n", stderr);
  return 2;
}
}  // namespace mocap::app
