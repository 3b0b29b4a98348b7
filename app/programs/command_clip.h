// The one-shot commands' shared first step: load FILE.bvh or say why not.
#pragma once
#include <cstdio>

#include "app/cli/viewer_options.h"
#include "stream/bvh/bvh_reader.h"
#include "stream/platform/file_io.h"

namespace mocap::app {

// 0 and `clip` filled; otherwise the command's exit code (2: no FILE, 1: a bad file, with
// its file:line:col message on stderr).
inline int load_command_clip(const ViewerOptions& options, const char* flag, Clip& clip) {
  if (options.file.empty()) {
    std::fprintf(stderr, "mocap-viewer: %s needs a FILE.bvh\n", flag);
    return 2;
  }
  try {
    clip = read_bvh_file(platform::utf8_path(options.file));
  } catch (const BvhError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace mocap::app
