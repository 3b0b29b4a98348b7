// mocap-make-demo-clip: writes the procedural demo clip (stream/demo_clip.h) as a .bvh file.
// Its output is checked in as assets/demo.bvh, which mocap-viewer --demo streams.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <string>

#include "stream/bvh/bvh_writer.h"
#include "stream/model/demo_clip.h"
#include "stream/platform/file_io.h"
#include "stream/platform/process.h"

int main(int argc, char** argv) {
  mocap::platform::prepare_process(argc, argv);
  std::string out = "demo.bvh";
  double seconds = 8.0, fps = 60.0;
  CLI::App cli{"mocap-make-demo-clip: write the procedural demo clip as a .bvh file"};
  cli.allow_windows_style_options(false);  // "/work/take.bvh" is a path, not an option
  cli.add_option("out", out, "output .bvh file (default demo.bvh)");
  cli.add_option("--seconds", seconds, "length of the loop in seconds (default 8)")
      ->check(CLI::Range(0.1, 600.0));
  cli.add_option("--fps", fps, "frames per second (default 60)")->check(CLI::Range(1.0, 1000.0));
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e);
  }
  try {
    const mocap::Clip clip = mocap::make_demo_clip(seconds, fps);
    mocap::write_bvh_file(clip, mocap::platform::utf8_path(out));
    std::printf("%s: %zu frames at %.6g s, %zu values a frame\n", out.c_str(), clip.frame_count,
                clip.frame_time, clip.skeleton.values_per_frame);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mocap-make-demo-clip: %s\n", e.what());
    return 1;
  }
  return 0;
}
