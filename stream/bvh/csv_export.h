// CSV tables of a clip: world positions of every joint and end site (FK), and the angle
// table (every channel value exactly as in the file). Used by the command line and the UI.
#pragma once
#include <cstddef>
#include <ostream>
#include <span>
#include <string>

#include "stream/model/pose.h"
#include "stream/model/skeleton.h"

namespace mocap {

// Positions: "frame,time,<joint>.x,<joint>.y,<joint>.z,..." for every joint in skeleton
// order, then every end site (named by Skeleton::end_site_name, "<parent>.end"). Values in
// the skeleton's units (the file's), shortest round-trip floats. Frames count from 0;
// time = frame * frame_time.
void write_positions_csv_header(const Skeleton& skeleton, std::ostream& out);
// One row; `pose` must be sized for `skeleton` (it is filled by evaluate_pose).
void write_positions_csv_row(const Skeleton& skeleton, std::size_t frame, double time,
                             std::span<const float> values, Pose& pose, std::ostream& out);
void write_positions_csv(const Clip& clip, std::ostream& out);  // header + every frame

// Angles: "frame,time,<joint>.<Channel>,..." (e.g. "Hips.Xposition", "Hips.Yrotation") in
// file order, one column per value of a frame.
void write_angles_csv_header(const Skeleton& skeleton, std::ostream& out);
void write_angles_csv_row(std::size_t frame, double time, std::span<const float> values,
                          std::ostream& out);
void write_angles_csv(const Clip& clip, std::ostream& out);  // header + every frame

// The current frame only (the UI's "export this frame"): header + one row.
void write_positions_csv_frame(const Skeleton& skeleton, std::size_t frame, double time,
                               std::span<const float> values, std::ostream& out);
void write_angles_csv_frame(const Skeleton& skeleton, std::size_t frame, double time,
                            std::span<const float> values, std::ostream& out);

// A CSV field: quoted (quotes doubled) when it holds a comma, a quote or a line break.
std::string csv_field(std::string_view text);

}  // namespace mocap
