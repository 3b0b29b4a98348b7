// mocap-viewer --export-positions / --export-angles OUT.csv FILE.bvh: the CSV tables of
// stream/csv_export.h for every frame of a file.
#include <cstdio>
#include <fstream>
#include <string>

#include "app/programs/command_clip.h"
#include "app/cli/viewer_options.h"
#include "stream/bvh/bvh_reader.h"
#include "stream/bvh/csv_export.h"
#include "stream/platform/file_io.h"

namespace mocap::app {
namespace {

using Writer = void (*)(const Clip&, std::ostream&);

int export_csv(const ViewerOptions& options, const std::string& out_path, const char* flag,
               Writer write) {
  Clip clip;
  if (const int code = load_command_clip(options, flag, clip)) return code;
  std::ofstream out(platform::utf8_path(out_path), std::ios::binary | std::ios::trunc);
  if (!out) {
    std::fprintf(stderr, "%s: cannot open for writing\n", out_path.c_str());
    return 1;
  }
  write(clip, out);
  out.flush();
  if (!out) {
    std::fprintf(stderr, "%s: write failed\n", out_path.c_str());
    return 1;
  }
  std::printf("wrote %zu frames to %s\n", clip.frame_count, out_path.c_str());
  return 0;
}

}  // namespace

int run_export_positions(const ViewerOptions& options) {
  return export_csv(options, options.export_positions, "--export-positions", &write_positions_csv);
}

int run_export_angles(const ViewerOptions& options) {
  return export_csv(options, options.export_angles, "--export-angles", &write_angles_csv);
}

}  // namespace mocap::app
