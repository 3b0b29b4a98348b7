// The motion model: a joint hierarchy with BVH channels, and a clip of flat float frames.
#pragma once
#include <cstddef>
#include <cstdint>
#include <glm/vec3.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "stream/model/euler.h"

namespace mocap {

// Channel, is_rotation and axis_of are in euler.h, beside the composition that reads them.
std::string_view to_string(Channel c);
// Case-insensitive ("xrotation" too); nullopt for an unknown name.
std::optional<Channel> parse_channel(std::string_view text);

struct Joint {
  std::string name;
  int parent = -1;                // index into Skeleton::joints; -1 for a ROOT
  glm::vec3 offset{0.0f};         // OFFSET: rest translation relative to the parent
  std::vector<Channel> channels;  // in file order
  std::size_t first_value = 0;    // index of channels[0] in a frame's values
};

// An End Site: a leaf point with no channels, drawn as the tip of its parent's bone.
struct EndSite {
  int parent = -1;
  glm::vec3 offset{0.0f};
};

struct Skeleton {
  std::vector<Joint> joints;  // depth-first, parents before children
  std::vector<EndSite> end_sites;
  std::size_t values_per_frame = 0;

  // Index of the joint named `name`, or -1.
  int find(std::string_view name) const;
  // Appends a joint with `channels`, assigning first_value; returns its index.
  int add_joint(std::string name, int parent, glm::vec3 offset, std::vector<Channel> channels);
  // "<parent>.end" when the parent has one end site, "<parent>.end<k>" from the second one on.
  std::string end_site_name(std::size_t end_site) const;
  // The rotation order a joint's rotation channels give, if it has exactly three distinct ones.
  std::optional<EulerOrder> rotation_order(std::size_t joint) const;
  // Every distinct rotation order used, in first-use order.
  std::vector<EulerOrder> rotation_orders() const;
};

struct Clip {
  Skeleton skeleton;
  double frame_time = 0.0;  // seconds, as declared by "Frame Time:"
  std::size_t frame_count = 0;
  std::vector<float> values;  // frame_count * skeleton.values_per_frame, frame-major
  // What a lenient read (BvhReadOptions::recover) had to forgive, one sentence each.
  std::vector<std::string> warnings;
  // The motion lines' own text, kept only when the reader is asked to
  // (BvhReadOptions::keep_motion_text), so a sender can serve a file's values as written:
  // each frame's value tokens one space apart, frames back to back, frame i ending at
  // motion_line_end[i]. Empty otherwise.
  std::string motion_text;
  std::vector<std::size_t> motion_line_end;

  bool has_motion_text() const { return motion_line_end.size() == frame_count && frame_count > 0; }
  // Frame i's value tokens as the file wrote them (has_motion_text() only).
  std::string_view motion_line(std::size_t i) const {
    const std::size_t begin = i == 0 ? 0 : motion_line_end[i - 1];
    return std::string_view(motion_text).substr(begin, motion_line_end[i] - begin);
  }

  std::span<const float> frame(std::size_t i) const {
    const std::size_t n = skeleton.values_per_frame;
    return {values.data() + i * n, n};
  }
  std::span<float> frame(std::size_t i) {
    const std::size_t n = skeleton.values_per_frame;
    return {values.data() + i * n, n};
  }
};

}  // namespace mocap
