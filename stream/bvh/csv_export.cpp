// CSV writers: rows are built in a string and written in large chunks.
#include "stream/bvh/csv_export.h"

#include <stdexcept>

#include "stream/bvh/bvh_writer.h"

namespace mocap {
namespace {

void append_row_start(std::size_t frame, double time, std::string& row) {
  row += std::to_string(frame);
  row += ',';
  append_double(time, row);
}

void flush(std::string& buffer, std::ostream& out, std::size_t threshold) {
  if (buffer.size() < threshold) return;
  out.write(buffer.data(), static_cast<std::streamsize>(buffer.size()));
  buffer.clear();
}

void append_positions(const Skeleton& s, std::size_t frame, double time,
                      std::span<const float> values, Pose& pose, std::string& row) {
  if (values.size() != s.values_per_frame)
    throw std::invalid_argument("positions CSV: a frame of " + std::to_string(values.size()) +
                                " values for a skeleton of " + std::to_string(s.values_per_frame));
  evaluate_pose(s, values, pose);
  append_row_start(frame, time, row);
  auto add = [&](const glm::vec3& p) {
    for (int k = 0; k < 3; ++k) {
      row += ',';
      append_float(p[k], row);
    }
  };
  for (std::size_t j = 0; j < s.joints.size(); ++j) add(pose.joint_position(j));
  for (std::size_t e = 0; e < s.end_sites.size(); ++e) add(pose.end_site_position[e]);
  row += '\n';
}

void append_angles(std::size_t frame, double time, std::span<const float> values,
                   std::string& row) {
  append_row_start(frame, time, row);
  for (float v : values) {
    row += ',';
    append_float(v, row);
  }
  row += '\n';
}

constexpr std::size_t kChunk = 1 << 20;

}  // namespace

std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string s = "\"";
  for (char c : text) {
    if (c == '"') s += '"';
    s += c;
  }
  return s + "\"";
}

void write_positions_csv_header(const Skeleton& s, std::ostream& out) {
  std::string row = "frame,time";
  auto add = [&](const std::string& name) {
    for (const char* axis : {".x", ".y", ".z"}) {
      row += ',';
      row += csv_field(name + axis);
    }
  };
  for (const Joint& j : s.joints) add(j.name);
  for (std::size_t e = 0; e < s.end_sites.size(); ++e) add(s.end_site_name(e));
  row += '\n';
  out << row;
}

void write_positions_csv_row(const Skeleton& s, std::size_t frame, double time,
                             std::span<const float> values, Pose& pose, std::ostream& out) {
  std::string row;
  append_positions(s, frame, time, values, pose, row);
  out << row;
}

void write_positions_csv(const Clip& clip, std::ostream& out) {
  write_positions_csv_header(clip.skeleton, out);
  Pose pose(clip.skeleton);
  std::string buffer;
  for (std::size_t f = 0; f < clip.frame_count; ++f) {
    append_positions(clip.skeleton, f, static_cast<double>(f) * clip.frame_time, clip.frame(f),
                     pose, buffer);
    flush(buffer, out, kChunk);
  }
  flush(buffer, out, 0);
}

void write_angles_csv_header(const Skeleton& s, std::ostream& out) {
  std::string row = "frame,time";
  for (const Joint& j : s.joints)
    for (Channel c : j.channels) {
      row += ',';
      row += csv_field(j.name + "." + std::string(to_string(c)));
    }
  row += '\n';
  out << row;
}

void write_angles_csv_row(std::size_t frame, double time, std::span<const float> values,
                          std::ostream& out) {
  std::string row;
  append_angles(frame, time, values, row);
  out << row;
}

void write_angles_csv(const Clip& clip, std::ostream& out) {
  write_angles_csv_header(clip.skeleton, out);
  std::string buffer;
  for (std::size_t f = 0; f < clip.frame_count; ++f) {
    append_angles(f, static_cast<double>(f) * clip.frame_time, clip.frame(f), buffer);
    flush(buffer, out, kChunk);
  }
  flush(buffer, out, 0);
}

void write_positions_csv_frame(const Skeleton& s, std::size_t frame, double time,
                               std::span<const float> values, std::ostream& out) {
  write_positions_csv_header(s, out);
  Pose pose(s);
  write_positions_csv_row(s, frame, time, values, pose, out);
}

void write_angles_csv_frame(const Skeleton& s, std::size_t frame, double time,
                            std::span<const float> values, std::ostream& out) {
  if (values.size() != s.values_per_frame)
    throw std::invalid_argument("angles CSV: a frame of " + std::to_string(values.size()) +
                                " values for a skeleton of " + std::to_string(s.values_per_frame));
  write_angles_csv_header(s, out);
  write_angles_csv_row(frame, time, values, out);
}

}  // namespace mocap
