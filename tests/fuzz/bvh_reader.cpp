// fuzz_bvh_reader: any bytes through read_bvh (strict and recover mode). Only BvhError may
// escape the reader; a clip it accepts must survive writer -> reader bit for bit.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string_view>

#include "stream/bvh/bvh_reader.h"
#include "stream/bvh/bvh_writer.h"

namespace {

void check_round_trip(const mocap::Clip& clip) {
  std::ostringstream out;
  mocap::write_bvh(clip, out);
  const mocap::Clip back = mocap::read_bvh(out.str(), "round-trip");  // must not throw
  if (back.frame_count != clip.frame_count || back.values.size() != clip.values.size() ||
      (!clip.values.empty() && std::memcmp(back.values.data(), clip.values.data(),
                                           clip.values.size() * sizeof(float)) != 0) ||
      back.skeleton.joints.size() != clip.skeleton.joints.size() ||
      back.skeleton.end_sites.size() != clip.skeleton.end_sites.size() ||
      back.frame_time != clip.frame_time)
    std::abort();
  for (std::size_t j = 0; j < clip.skeleton.joints.size(); ++j) {
    const mocap::Joint &a = clip.skeleton.joints[j], &b = back.skeleton.joints[j];
    if (a.name != b.name || a.parent != b.parent || a.channels != b.channels ||
        std::memcmp(&a.offset, &b.offset, sizeof a.offset) != 0)
      std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (bool recover : {false, true}) {
    mocap::BvhReadOptions options;
    options.recover = recover;
    try {
      const mocap::Clip clip = mocap::read_bvh(text, "fuzz.bvh", options);
      if (clip.values.size() != clip.frame_count * clip.skeleton.values_per_frame) std::abort();
      check_round_trip(clip);
    } catch (const mocap::BvhError&) {
    }
  }
  return 0;
}
