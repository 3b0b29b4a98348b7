// Median-cut palette of one frame (see gif_palette.h).
#include "app/export/gif_palette.h"

#include <algorithm>

namespace mocap::app {
namespace {

int bin_of(const unsigned char* p) {
  return ((p[0] >> 3) << 10) | ((p[1] >> 3) << 5) | (p[2] >> 3);
}
int channel_of(int bin, int axis) {
  return (bin >> (10 - 5 * axis)) & 31;
}

}  // namespace

void GifPalette::measure(Box& box) const {
  double n = 0, s[3] = {0, 0, 0}, s2[3] = {0, 0, 0};
  int lo[3] = {31, 31, 31}, hi[3] = {0, 0, 0};
  for (int i = box.begin; i < box.end; ++i) {
    const int bin = bins_[static_cast<std::size_t>(i)];
    const double c = count_[static_cast<std::size_t>(bin)];
    n += c;
    for (int a = 0; a < 3; ++a) {
      const double v = sum_[static_cast<std::size_t>(bin) * 3 + static_cast<std::size_t>(a)] / c;
      s[a] += v * c;
      s2[a] += v * v * c;
      lo[a] = std::min(lo[a], channel_of(bin, a));
      hi[a] = std::max(hi[a], channel_of(bin, a));
    }
  }
  box.error = 0;
  box.axis = 0;
  double widest = -1;
  for (int a = 0; a < 3; ++a) {
    const double variance = s2[a] - s[a] * s[a] / n;
    box.error += variance;
    if (hi[a] > lo[a] && variance > widest) {
      widest = variance;
      box.axis = a;
    }
  }
  if (box.end - box.begin < 2) box.error = 0;  // one bin: nothing to split
}

// Splits at the pixel-weighted median of the box's widest channel; `box` keeps the low half.
GifPalette::Box GifPalette::split(Box& box) {
  const int axis = box.axis;
  auto first = bins_.begin() + box.begin, last = bins_.begin() + box.end;
  std::sort(first, last, [axis](int a, int b) {
    const int ca = channel_of(a, axis), cb = channel_of(b, axis);
    return ca != cb ? ca < cb : a < b;
  });
  std::uint64_t total = 0;
  for (auto it = first; it != last; ++it) total += count_[static_cast<std::size_t>(*it)];
  std::uint64_t running = 0;
  int cut = box.begin + 1;
  for (int i = box.begin; i < box.end - 1; ++i) {
    running += count_[static_cast<std::size_t>(bins_[static_cast<std::size_t>(i)])];
    cut = i + 1;
    if (running * 2 >= total) break;
  }
  Box high{cut, box.end, 0, 0};
  box.end = cut;
  measure(box);
  measure(high);
  return high;
}

int GifPalette::build(const unsigned char* rgba, int width, int height) {
  count_.assign(kBins, 0);
  sum_.assign(static_cast<std::size_t>(kBins) * 3, 0);
  lookup_.assign(kBins, -1);
  far_.assign(kBins, 0);
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  for (std::size_t i = 0; i < pixels; ++i) {
    const unsigned char* p = rgba + i * 4;
    const auto bin = static_cast<std::size_t>(bin_of(p));
    ++count_[bin];
    for (std::size_t a = 0; a < 3; ++a) sum_[bin * 3 + a] += p[a];
  }
  bins_.clear();
  for (int bin = 0; bin < kBins; ++bin)
    if (count_[static_cast<std::size_t>(bin)]) bins_.push_back(bin);
  boxes_.clear();
  if (!bins_.empty()) {
    boxes_.push_back(Box{0, static_cast<int>(bins_.size()), 0, 0});
    measure(boxes_[0]);
  }
  while (boxes_.size() < 256) {
    auto worst = std::max_element(boxes_.begin(), boxes_.end(),
                                  [](const Box& a, const Box& b) { return a.error < b.error; });
    if (worst == boxes_.end() || worst->error <= 0) break;
    const Box high = split(*worst);
    boxes_.push_back(high);
  }
  colours_.fill(0xff000000u);
  for (std::size_t k = 0; k < boxes_.size(); ++k) {
    std::uint64_t n = 0, s[3] = {0, 0, 0};
    for (int i = boxes_[k].begin; i < boxes_[k].end; ++i) {
      const auto bin = static_cast<std::size_t>(bins_[static_cast<std::size_t>(i)]);
      n += count_[bin];
      for (std::size_t a = 0; a < 3; ++a) s[a] += sum_[bin * 3 + a];
      lookup_[bin] = static_cast<std::int16_t>(k);
    }
    const auto mean = [&](int a) { return static_cast<std::uint32_t>((s[a] + n / 2) / n); };
    colours_[k] = 0xff000000u | (mean(0) << 16) | (mean(1) << 8) | mean(2);
  }
  used_ = static_cast<int>(boxes_.size());
  return used_;
}

// The entry closest to the bin's centre (squared RGB distance).
std::uint8_t GifPalette::nearest(int bin, bool& far) const {
  int best = 0;
  long best_distance = -1;
  for (int k = 0; k < std::max(used_, 1); ++k) {
    long d = 0;
    for (int a = 0; a < 3; ++a) {
      const int entry =
          static_cast<int>((colours_[static_cast<std::size_t>(k)] >> (16 - 8 * a)) & 255);
      const int centre = channel_of(bin, a) * 8 + 4;
      d += static_cast<long>(entry - centre) * (entry - centre);
    }
    if (best_distance < 0 || d < best_distance) {
      best_distance = d;
      best = k;
    }
  }
  far = best_distance > 3L * kFarDistance * kFarDistance;
  return static_cast<std::uint8_t>(best);
}

std::size_t GifPalette::map(const unsigned char* rgba, int width, int height,
                            unsigned char* indices, int index_stride) {
  if (lookup_.size() != static_cast<std::size_t>(kBins)) {
    lookup_.assign(kBins, -1);
    far_.assign(kBins, 0);
  }
  std::size_t far_pixels = 0;
  for (int y = 0; y < height; ++y) {
    const unsigned char* row = rgba + static_cast<std::size_t>(y) * width * 4;
    unsigned char* out = indices + static_cast<std::size_t>(y) * index_stride;
    for (int x = 0; x < width; ++x) {
      const int bin = bin_of(row + static_cast<std::size_t>(x) * 4);
      std::int16_t& entry = lookup_[static_cast<std::size_t>(bin)];
      if (entry < 0) {
        bool far = false;
        entry = nearest(bin, far);
        far_[static_cast<std::size_t>(bin)] = far;
      }
      far_pixels += far_[static_cast<std::size_t>(bin)];
      out[x] = static_cast<unsigned char>(entry);
    }
  }
  return far_pixels;
}

}  // namespace mocap::app
