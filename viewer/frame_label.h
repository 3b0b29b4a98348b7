// The one frame-count convention of the viewer: frames are numbered from 0, as --frame,
// --range, the in/out fields and the CSV exports number them, and always shown with the
// clip's frame count, "frame 60 of 501" (the last frame of 501 is frame 500). The timeline,
// the status line and the Help panel all say it this way.
#pragma once
#include <cstddef>
#include <cstdio>

namespace mocap::viewer {

inline constexpr const char* kFrameConvention =
    "frames count from 0: \"frame 60 of 501\" is the 61st, the last is 500";

// "frame 60 of 501" into `out`; returns the length written (snprintf's).
inline int format_frame_label(char* out, std::size_t size, std::size_t frame, std::size_t count) {
  return std::snprintf(out, size, "frame %zu of %zu", frame, count);
}

}  // namespace mocap::viewer
