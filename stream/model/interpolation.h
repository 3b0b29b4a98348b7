// A frame between two clip frames: nearest, or linear with slerped joint rotations, and the
// "root in place" view. Used by playback at speeds where a display frame falls between two
// recorded frames. Allocation-free per call: the caller owns every buffer.
#pragma once
#include <glm/gtc/quaternion.hpp>
#include <optional>
#include <span>
#include <string_view>

#include "stream/model/playback_clock.h"
#include "stream/model/pose.h"
#include "stream/model/skeleton.h"

namespace mocap {

enum class InterpolationMode : unsigned char { Nearest, Linear };
std::string_view to_string(InterpolationMode mode);  // "nearest" / "linear"
std::optional<InterpolationMode> parse_interpolation_mode(std::string_view text);

// Writes into `out` (skeleton.values_per_frame values) the frame at fraction t in [0, 1]
// between frames `a` and `b`. Nearest: a for t < 0.5, else b. Linear: positions are lerped;
// a joint with three distinct rotation channels has its rotation slerped (shortest arc) and
// written back as Euler angles in its own order, choosing among the equivalent angle
// triples the one nearest to the lerped input angles (so curves do not jump by 360).
// Joints with other rotation channel sets get their angles lerped. `out` may alias neither.
void interpolate_frame(const Skeleton& skeleton, std::span<const float> a, std::span<const float> b,
                       float t, InterpolationMode mode, std::span<float> out);

// Zeroes the horizontal (X, Z) position channels of every root joint, keeping its height:
// the figure walks in place.
void make_root_in_place(const Skeleton& skeleton, std::span<float> values);

// interpolate_frame, optionally root in place, then FK into `pose`. `scratch` must hold
// skeleton.values_per_frame floats.
void interpolate_pose(const Skeleton& skeleton, std::span<const float> a, std::span<const float> b,
                      float t, InterpolationMode mode, bool root_in_place, std::span<float> scratch,
                      Pose& pose);

// The pose of `clip` at the clock's position: frame() blended toward next_frame() by
// fraction() (the render loop's one call for playback). The clock must be set to this clip.
void clip_pose_at(const Clip& clip, const PlaybackClock& clock, InterpolationMode mode,
                  bool root_in_place, std::span<float> scratch, Pose& pose);

}  // namespace mocap
