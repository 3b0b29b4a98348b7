// fuzz_bvh_reader: any bytes through read_bvh (strict and recover mode). Only BvhError may
// escape the reader; a clip it accepts must survive writer -> reader bit for bit; and the
// same bytes read in pieces (read_bvh_file's buffer, here a few bytes) must give the same
// clip or the same error.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <string_view>

#include "stream/bvh/bvh_pieces.h"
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

bool same_clip(const mocap::Clip& a, const mocap::Clip& b) {
  return a.frame_count == b.frame_count && a.values.size() == b.values.size() &&
         (a.values.empty() ||
          std::memcmp(a.values.data(), b.values.data(), a.values.size() * sizeof(float)) == 0) &&
         a.warnings == b.warnings && a.skeleton.joints.size() == b.skeleton.joints.size() &&
         std::memcmp(&a.frame_time, &b.frame_time, sizeof a.frame_time) == 0;
}

// The pieces reader on the same bytes, through a buffer of 1 to 16 bytes (chosen by the
// input's size): the clip `whole` or the error `whole_error` again, or abort.
void check_pieces(std::string_view text, const mocap::BvhReadOptions& options,
                  const mocap::Clip* whole, const std::string& whole_error) {
  mocap::bvh_detail::MemorySource source(text);
  try {
    const mocap::Clip clip =
        mocap::bvh_detail::read_bvh_pieces(source, "fuzz.bvh", options, 1 + text.size() % 16);
    if (!whole || !same_clip(clip, *whole)) std::abort();
  } catch (const mocap::BvhError& e) {
    if (whole || e.what() != whole_error) std::abort();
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
      check_pieces(text, options, &clip, "");
    } catch (const mocap::BvhError& e) {
      check_pieces(text, options, nullptr, e.what());
    }
  }
  return 0;
}
