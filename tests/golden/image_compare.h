// Golden-image helpers: compare a rendered PNG with a checked-in baseline, with a tolerance
// tight enough that a finger 2 degrees off or a unit in the table fails (GoldenTolerance).
// Baselines live in tests/golden/baselines/<name>.png (rendered by OSMesa llvmpipe).
// On a mismatch <name>.actual.png and <name>.diff.png go to the test output dir; a missing
// baseline fails and leaves <name>.candidate.png there. To accept a candidate (after LOOKING
// at it): cp build/.../tests/output/<name>.candidate.png tests/golden/baselines/<name>.png
#pragma once
#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.h"

namespace mocap::test {

struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;
  bool empty() const { return rgba.empty(); }
  const unsigned char* at(int x, int y) const {
    return rgba.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                          static_cast<std::size_t>(x)) *
                             4;
  }
};

inline Image load_png(const std::filesystem::path& path) {
  Image img;
  int channels = 0;
  unsigned char* data = stbi_load(path.string().c_str(), &img.width, &img.height, &channels, 4);
  if (!data) return img;
  img.rgba.assign(data, data + static_cast<std::size_t>(img.width) * img.height * 4);
  stbi_image_free(data);
  return img;
}

inline bool save_png(const std::filesystem::path& path, const Image& img) {
  return stbi_write_png(path.string().c_str(), img.width, img.height, 4, img.rgba.data(),
                        img.width * 4) != 0;
}

struct CompareResult {
  bool same_size = false;
  std::size_t differing = 0, total = 0;
  int max_difference = 0;
  // The most differing pixels in one kTile x kTile square: a change that is small overall
  // but in one place (a finger, a word of the table) is dense there; noise is not.
  static constexpr int kTile = 16;
  std::size_t worst_tile = 0;
  int worst_tile_x = 0, worst_tile_y = 0;
  double fraction() const { return total ? static_cast<double>(differing) / total : 1.0; }
};

// What passes: on the pinned Mesa (llvmpipe 22.3.6) output is byte-identical, so these
// bounds only leave room for rounding noise: scattered pixels, never a shape. A 2 degree
// change of one finger joint in a hand close-up moves hundreds of pixels; "m" for "cm" in
// the bone table changes dozens, all inside a few tiles.
struct GoldenTolerance {
  int channel = 16;              // a pixel differs when a channel moves by more than this
  double max_fraction = 1e-4;    // of all pixels
  std::size_t max_per_tile = 6;  // in any 16 x 16 tile
};

// A pixel differs when any channel differs by more than `channel_tolerance` counts.
inline CompareResult compare_images(const Image& a, const Image& b, int channel_tolerance,
                                    Image* diff = nullptr) {
  CompareResult r;
  r.same_size = a.width == b.width && a.height == b.height && !a.empty();
  if (!r.same_size) return r;
  r.total = static_cast<std::size_t>(a.width) * a.height;
  if (diff) {
    diff->width = a.width;
    diff->height = a.height;
    diff->rgba.assign(r.total * 4, 255);
  }
  const int tiles_x = (a.width + CompareResult::kTile - 1) / CompareResult::kTile;
  const int tiles_y = (a.height + CompareResult::kTile - 1) / CompareResult::kTile;
  std::vector<std::size_t> per_tile(static_cast<std::size_t>(tiles_x) * tiles_y, 0);
  for (std::size_t i = 0; i < r.total; ++i) {
    int worst = 0;
    for (int c = 0; c < 3; ++c)
      worst = std::max(worst, std::abs(int(a.rgba[i * 4 + c]) - int(b.rgba[i * 4 + c])));
    r.max_difference = std::max(r.max_difference, worst);
    const bool differs = worst > channel_tolerance;
    r.differing += differs;
    if (differs) {
      const int x = static_cast<int>(i % static_cast<std::size_t>(a.width));
      const int y = static_cast<int>(i / static_cast<std::size_t>(a.width));
      const std::size_t t = static_cast<std::size_t>(y / CompareResult::kTile) * tiles_x +
                            static_cast<std::size_t>(x / CompareResult::kTile);
      if (++per_tile[t] > r.worst_tile) {
        r.worst_tile = per_tile[t];
        r.worst_tile_x = x / CompareResult::kTile * CompareResult::kTile;
        r.worst_tile_y = y / CompareResult::kTile * CompareResult::kTile;
      }
    }
    if (diff) {
      // Differences in red over a dimmed copy of the baseline.
      unsigned char* d = diff->rgba.data() + i * 4;
      const int grey = (a.rgba[i * 4] + a.rgba[i * 4 + 1] + a.rgba[i * 4 + 2]) / 9;
      d[0] = differs ? 255 : static_cast<unsigned char>(grey);
      d[1] = differs ? 0 : static_cast<unsigned char>(grey);
      d[2] = differs ? 0 : static_cast<unsigned char>(grey);
    }
  }
  return r;
}

inline bool passes(const CompareResult& r, const GoldenTolerance& t) {
  return r.same_size && r.fraction() < t.max_fraction && r.worst_tile <= t.max_per_tile;
}

// Checks `actual_path` against baselines/<name>.png within `tolerance` (see GoldenTolerance).
inline void check_golden(const std::string& name, const std::filesystem::path& actual_path,
                         const GoldenTolerance& tolerance = {}) {
  const int channel_tolerance = tolerance.channel;
  const std::filesystem::path baseline_path =
      source_dir() / "tests" / "golden" / "baselines" / (name + ".png");
  const Image actual = load_png(actual_path);
  REQUIRE_MESSAGE(!actual.empty(), "cannot read the rendered image " << actual_path.string());
  if (!std::filesystem::exists(baseline_path)) {
    const auto candidate = output_dir() / (name + ".candidate.png");
    std::filesystem::copy_file(actual_path, candidate,
                               std::filesystem::copy_options::overwrite_existing);
    FAIL("no baseline " << baseline_path.string() << "; the candidate is " << candidate.string()
                        << " - look at it, then accept it with: cp " << candidate.string() << " "
                        << baseline_path.string());
    return;
  }
  const Image baseline = load_png(baseline_path);
  REQUIRE_MESSAGE(!baseline.empty(), "cannot read the baseline " << baseline_path.string());
  Image diff;
  const CompareResult r = compare_images(baseline, actual, channel_tolerance, &diff);
  const bool pass = passes(r, tolerance);
  MESSAGE(name << ": " << r.differing << " of " << r.total << " pixels differ by more than "
               << channel_tolerance << " counts, at most " << r.worst_tile << " in one 16x16 tile");
  if (!pass) {
    const auto actual_out = output_dir() / (name + ".actual.png");
    const auto diff_out = output_dir() / (name + ".diff.png");
    save_png(actual_out, actual);
    if (r.same_size) save_png(diff_out, diff);
    std::ostringstream text;  // built apart: doctest's stream prints a ternary's char* as a pointer
    text << name << ": " << (r.same_size ? "" : "size differs; ") << r.differing << " of "
         << r.total << " pixels differ by more than " << channel_tolerance << " counts (max "
         << r.max_difference << "), " << r.worst_tile << " of them in the tile at ("
         << r.worst_tile_x << ", " << r.worst_tile_y << "); allowed: fewer than "
         << tolerance.max_fraction * 100 << " % and at most " << tolerance.max_per_tile
         << " a tile; actual: " << actual_out.string();
    if (r.same_size) text << ", diff: " << diff_out.string();
    MESSAGE(text.str());
  }
  CHECK_MESSAGE(pass, name << " differs from its baseline " << baseline_path.string());
}

}  // namespace mocap::test
