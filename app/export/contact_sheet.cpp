// Contact sheet layout and captions (see contact_sheet.h).
#include "app/export/contact_sheet.h"

#include <stb/stb_easy_font.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace mocap::app {
namespace {

constexpr unsigned char kBackground[4] = {28, 30, 34, 255};
constexpr unsigned char kText[4] = {230, 232, 236, 255};

}  // namespace

std::vector<std::size_t> contact_sheet_frames(std::size_t first, std::size_t last, int every,
                                              int count) {
  std::vector<std::size_t> frames;
  if (last < first) return frames;
  if (every > 0) {
    for (std::size_t f = first; f <= last; f += static_cast<std::size_t>(every))
      frames.push_back(f);
    return frames;
  }
  if (count <= 0) return frames;
  const std::size_t span = last - first;
  const std::size_t k = std::min<std::size_t>(static_cast<std::size_t>(count), span + 1);
  for (std::size_t i = 0; i < k; ++i)
    frames.push_back(first + (k == 1 ? 0 : (span * i + (k - 1) / 2) / (k - 1)));
  return frames;
}

std::string contact_sheet_caption(std::size_t frame, double seconds) {
  char text[64];
  std::snprintf(text, sizeof text, "frame %zu  %.3f s", frame, seconds);
  return text;
}

ContactSheet::ContactSheet(int tiles, int tile_width, int tile_height)
    : tile_w_(tile_width), tile_h_(tile_height) {
  tiles = std::max(tiles, 1);
  columns_ = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(tiles))));
  rows_ = (tiles + columns_ - 1) / columns_;
  width_ = kGap + columns_ * (tile_w_ + kGap);
  height_ = kGap + rows_ * (tile_h_ + kCaptionHeight + kGap);
  rgba_.resize(static_cast<std::size_t>(width_) * height_ * 4);
  for (std::size_t i = 0; i < rgba_.size(); i += 4) std::memcpy(&rgba_[i], kBackground, 4);
}

void ContactSheet::place(int k, const unsigned char* rgba, const std::string& caption) {
  if (k < 0 || k >= columns_ * rows_) return;
  const int x0 = kGap + (k % columns_) * (tile_w_ + kGap);
  const int y0 = kGap + (k / columns_) * (tile_h_ + kCaptionHeight + kGap);
  const std::size_t row_bytes = static_cast<std::size_t>(tile_w_) * 4;
  for (int y = 0; y < tile_h_; ++y)
    std::memcpy(&rgba_[(static_cast<std::size_t>(y0 + y) * width_ + x0) * 4],
                rgba + static_cast<std::size_t>(y) * row_bytes, row_bytes);
  draw_text(x0 + 4, y0 + tile_h_ + 4, tile_w_ - 8, caption);
}

// stb_easy_font gives axis-aligned quads (4 vertices of x, y, z floats + 4 colour bytes);
// each is filled twice its size (14 px glyphs) where the caption fits, else at its own,
// clipped to `max_width`.
void ContactSheet::draw_text(int x, int y, int max_width, const std::string& text) {
  std::vector<char> chars(text.begin(), text.end());
  chars.push_back('\0');
  const int scale = stb_easy_font_width(chars.data()) * 2 <= max_width ? 2 : 1;
  const int right = std::min(x + max_width, width_);
  static thread_local std::vector<char> vertices(64 * 1024);
  const int quads = stb_easy_font_print(0, 0, chars.data(), nullptr, vertices.data(),
                                        static_cast<int>(vertices.size()));
  for (int q = 0; q < quads; ++q) {
    float v[4][4];
    std::memcpy(v, vertices.data() + static_cast<std::size_t>(q) * sizeof v, sizeof v);
    const int qx0 = x + static_cast<int>(v[0][0] * scale);
    const int qy0 = y + static_cast<int>(v[0][1] * scale) + (scale == 1 ? 4 : 0);
    const int qx1 = x + static_cast<int>(v[2][0] * scale);
    const int qy1 = y + static_cast<int>(v[2][1] * scale) + (scale == 1 ? 4 : 0);
    for (int py = std::max(qy0, 0); py < std::min(qy1, height_); ++py)
      for (int px = std::max(qx0, 0); px < std::min(qx1, right); ++px)
        std::memcpy(&rgba_[(static_cast<std::size_t>(py) * width_ + px) * 4], kText, 4);
  }
}

}  // namespace mocap::app
