// Placeholder for mocap-viewer's run_headless_record (to be written).
#include <cstdio>

#include "app/viewer_options.h"

namespace mocap::app {
int run_headless_record(const ViewerOptions&) {
  std::fputs("mocap-viewer: run_headless_record is not implemented yet\n", stderr);
  return 2;
}
}  // namespace mocap::app
