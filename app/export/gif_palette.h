// A palette of at most 256 colours built from one RGBA frame (median cut over a 5-bit-a-
// channel histogram, splitting the box with the largest squared error, so the skeleton's
// few small colours get entries beside the large background), and frames mapped onto it.
// A clip keeps the palette of its first frame: the viewer's colours hardly change, and an
// unchanged background then keeps its indices, which the GIF encoder stores as transparent
// (a fraction of the size of a palette per frame). A colour the palette was not built from
// maps to its nearest entry. No dithering: flat colours and thin lines stay clean.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace mocap::app {

class GifPalette {
 public:
  static constexpr int kBins = 1 << 15;  // 5 bits of red, green, blue

  // Builds the palette of `rgba` (width*height pixels, rows `width` pixels apart). Entries
  // are 0xAARRGGBB with alpha 255, the layout of FFmpeg's PAL8; unused entries are black.
  // Returns the number of colours used.
  int build(const unsigned char* rgba, int width, int height);
  // One palette index per pixel of `rgba` into `indices` (rows `index_stride` bytes apart).
  // Returns how many pixels had no entry within kFarDistance of their colour (a colour the
  // palette was not built from: time for a new palette). Allocation-free.
  std::size_t map(const unsigned char* rgba, int width, int height, unsigned char* indices,
                  int index_stride);
  static constexpr int kFarDistance = 20;  // per channel, RGB distance
  bool built() const { return used_ > 0; }
  const std::array<std::uint32_t, 256>& colours() const { return colours_; }

 private:
  struct Box {
    int begin, end;  // range of bins_
    double error;    // sum of count * squared distance to the mean
    int axis;        // channel of the largest spread (0 r, 1 g, 2 b)
  };
  void measure(Box& box) const;
  Box split(Box& box);
  std::uint8_t nearest(int bin, bool& far) const;

  std::vector<std::uint32_t> count_;  // per bin
  std::vector<std::uint64_t> sum_;    // per bin: r, g, b sums (exact colours)
  std::vector<std::int32_t> bins_;    // the non-empty bins, grouped by box
  std::vector<std::int16_t> lookup_;  // bin -> palette index, -1: not yet known
  std::vector<std::uint8_t> far_;     // bin -> no entry near its colour
  std::vector<Box> boxes_;
  std::array<std::uint32_t, 256> colours_{};
  int used_ = 0;
};

}  // namespace mocap::app
