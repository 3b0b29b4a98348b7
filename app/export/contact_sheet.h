// A contact sheet: K frames of a take laid out in a grid, each tile with a caption strip
// below it ("frame 120  2.000 s"), drawn in RGBA memory with stb_easy_font (no GL). The
// frames are chosen evenly over the range (every N frames, or K of them first to last).
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace mocap::app {

// The frames of [first, last] a sheet shows: every `every` frames from `first` when every > 0,
// else `count` frames spread evenly from `first` to `last` (both ends included; fewer when
// the range is shorter). Empty for count <= 0 and every <= 0.
std::vector<std::size_t> contact_sheet_frames(std::size_t first, std::size_t last, int every,
                                              int count);

class ContactSheet {
 public:
  static constexpr int kCaptionHeight = 22;  // pixels below every tile
  static constexpr int kGap = 4;             // between tiles and around the sheet

  // `tiles` tiles of tile_width x tile_height in ceil(sqrt(tiles)) columns.
  ContactSheet(int tiles, int tile_width, int tile_height);
  int columns() const { return columns_; }
  int rows() const { return rows_; }
  int width() const { return width_; }
  int height() const { return height_; }

  // Copies tile `k` (RGBA, tile_width x tile_height, top row first) and writes its caption.
  void place(int k, const unsigned char* rgba, const std::string& caption);
  const std::vector<unsigned char>& rgba() const { return rgba_; }

 private:
  void draw_text(int x, int y, int max_width, const std::string& text);

  int tile_w_, tile_h_, columns_, rows_, width_, height_;
  std::vector<unsigned char> rgba_;
};

// "frame 120  2.000 s"
std::string contact_sheet_caption(std::size_t frame, double seconds);

}  // namespace mocap::app
