// Compares a PNG the Windows build rendered under Wine with a Linux golden baseline, by the
// golden tests' own rule (image_compare.h, GoldenTolerance): exit 0 same within tolerance,
// 1 different (a diff image written), 2 unreadable.
//   mocap_golden_compare BASELINE.png ACTUAL.png DIFF.png
#define DOCTEST_CONFIG_IMPLEMENT
#include <cstdio>

#include "image_compare.h"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fputs("usage: mocap_golden_compare BASELINE.png ACTUAL.png DIFF.png\n", stderr);
    return 2;
  }
  const mocap::test::Image baseline = mocap::test::load_png(argv[1]);
  const mocap::test::Image actual = mocap::test::load_png(argv[2]);
  if (baseline.empty() || actual.empty()) {
    std::fprintf(stderr, "cannot read %s\n", baseline.empty() ? argv[1] : argv[2]);
    return 2;
  }
  const mocap::test::GoldenTolerance tolerance;
  mocap::test::Image diff;
  const mocap::test::CompareResult r =
      mocap::test::compare_images(baseline, actual, tolerance.channel, &diff);
  if (!r.same_size) {
    std::printf("size %dx%d, baseline %dx%d\n", actual.width, actual.height, baseline.width,
                baseline.height);
    return 1;
  }
  std::printf(
      "%zu of %zu pixels differ (%.5f %%), max channel difference %d, worst tile %zu at "
      "%d,%d\n",
      r.differing, r.total, 100.0 * r.fraction(), r.max_difference, r.worst_tile, r.worst_tile_x,
      r.worst_tile_y);
  if (mocap::test::passes(r, tolerance)) return 0;
  mocap::test::save_png(argv[3], diff);
  return 1;
}
