// The contract the Recorder relies on: bvh_header_text, a "Frames:" count patched in place
// (padded or zero-filled), "Frame Time:", append_motion_line lines; killed at any byte, the
// file reads back with recover = true and gives every complete frame bit for bit.
#include <doctest/doctest.h>

#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "stream/bvh/bvh_reader.h"
#include "stream/bvh/bvh_writer.h"
#include "stream/model/neuron_skeleton.h"
#include "test_support.h"

using namespace mocap;

TEST_CASE("a recording killed at any byte reads back with recover mode") {
  const Skeleton skeleton =
      neuron_skeleton({NeuronVariant::AxisNeuron, false, false, EulerOrder::YXZ});
  const std::size_t n = skeleton.values_per_frame;
  const std::size_t frames = 12;
  std::vector<float> values(frames * n);
  for (std::size_t i = 0; i < values.size(); ++i)
    values[i] = static_cast<float>(static_cast<double>(i % 977) * 0.37 - 150.0);

  // As the Recorder writes it: the count is patched after frame 5 only ("once a second").
  std::string text = bvh_header_text(skeleton);
  const std::size_t count_at = text.size() + std::strlen("Frames: ");
  text += "Frames: 0000000000\nFrame Time: 0.008333\n";
  const std::size_t motion_at = text.size();
  std::vector<std::size_t> line_end;  // offset after each frame's '\n'
  for (std::size_t f = 0; f < frames; ++f) {
    append_motion_line(std::span<const float>(values).subspan(f * n, n), text);
    line_end.push_back(text.size());
    if (f == 4) text.replace(count_at, 10, "5         ");  // padded with spaces
  }

  for (std::size_t cut = motion_at; cut <= text.size(); cut += 97) {
    CAPTURE(cut);
    BvhReadOptions options;
    options.recover = true;
    const Clip clip = read_bvh(std::string_view(text).substr(0, cut), "rec.bvh", options);
    // Complete frames: those whose line end lies before the cut; an unterminated but complete
    // last line counts only within the declared count (the patch was written after it).
    std::size_t complete = 0;
    while (complete < frames && line_end[complete] <= cut) ++complete;
    if (complete < 5 && complete < frames && line_end[complete] - 1 == cut) ++complete;
    CHECK(clip.frame_count == complete);
    CHECK((complete == 0 ||
           std::memcmp(clip.values.data(), values.data(), complete * n * sizeof(float)) == 0));
  }
  // Written to completion and patched with the final count (leading zeros this time).
  text.replace(count_at, 10, "0000000012");
  const Clip full = read_bvh(text, "rec.bvh");
  CHECK(full.frame_count == frames);
  CHECK(full.values == values);
  CHECK(full.frame_time == 0.008333);
  CHECK(recognize_neuron(full.skeleton)->layout.value_count() == 180);
}
