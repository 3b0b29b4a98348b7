// The BVH writer: hierarchy from the depth-first joint list, motion through std::to_chars.
#include "stream/bvh/bvh_writer.h"

#include <charconv>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "stream/platform/file_io.h"

namespace mocap {
namespace {

void indent(std::string& out, std::size_t depth) {
  out.append(depth, '\t');
}

void append_offset(const glm::vec3& v, std::string& out) {
  out += "OFFSET";
  for (int k = 0; k < 3; ++k) {
    out += '\t';
    append_float(v[k], out);
  }
  out += '\n';
}

}  // namespace

void append_float(float value, std::string& out) {
  char buffer[32];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, ec == std::errc() ? end : buffer);
}

void append_double(double value, std::string& out) {
  char buffer[40];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, ec == std::errc() ? end : buffer);
}

void append_motion_line(std::span<const float> values, std::string& out) {
  // Reserve the worst case once so that the loop appends without checks that grow.
  const std::size_t start = out.size();
  out.resize(start + values.size() * 16 + 1);
  char* p = out.data() + start;
  char* const limit = out.data() + out.size();
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) *p++ = ' ';
    p = std::to_chars(p, limit, values[i]).ptr;  // at most 15 chars for a float
  }
  *p++ = '\n';
  out.resize(static_cast<std::size_t>(p - out.data()));
}

std::string bvh_header_text(const Skeleton& s) {
  std::vector<std::vector<std::size_t>> end_sites_of(s.joints.size());
  for (std::size_t e = 0; e < s.end_sites.size(); ++e) {
    const int parent = s.end_sites[e].parent;
    if (parent < 0 || static_cast<std::size_t>(parent) >= s.joints.size())
      throw std::invalid_argument("bvh_header_text: end site " + std::to_string(e) +
                                  " has no valid parent");
    end_sites_of[static_cast<std::size_t>(parent)].push_back(e);
  }
  std::string out = "HIERARCHY\n";
  std::vector<std::size_t> open;  // the chain of open joints
  auto close = [&]() {
    const std::size_t j = open.back();
    for (std::size_t e : end_sites_of[j]) {
      indent(out, open.size());
      out += "End Site\n";
      indent(out, open.size());
      out += "{\n";
      indent(out, open.size() + 1);
      append_offset(s.end_sites[e].offset, out);
      indent(out, open.size());
      out += "}\n";
    }
    open.pop_back();
    indent(out, open.size());
    out += "}\n";
  };
  std::size_t next_value = 0;
  for (std::size_t j = 0; j < s.joints.size(); ++j) {
    const Joint& joint = s.joints[j];
    const int parent = joint.parent;
    while (!open.empty() && static_cast<int>(open.back()) != parent) close();
    if (parent >= 0 && open.empty())
      throw std::invalid_argument("bvh_header_text: joints are not depth-first (joint '" +
                                  joint.name + "' does not follow its parent's subtree)");
    if (joint.first_value != next_value)
      throw std::invalid_argument("bvh_header_text: joint '" + joint.name +
                                  "' values are not in channel order");
    next_value += joint.channels.size();
    indent(out, open.size());
    out += parent < 0 ? "ROOT " : "JOINT ";
    out += joint.name;
    out += '\n';
    indent(out, open.size());
    out += "{\n";
    open.push_back(j);
    indent(out, open.size());
    append_offset(joint.offset, out);
    indent(out, open.size());
    out += "CHANNELS ";
    out += std::to_string(joint.channels.size());
    for (Channel c : joint.channels) {
      out += ' ';
      out += to_string(c);
    }
    out += '\n';
  }
  while (!open.empty()) close();
  out += "MOTION\n";
  return out;
}

void write_bvh(const Clip& clip, std::ostream& out) {
  const std::size_t n = clip.skeleton.values_per_frame;
  if (clip.values.size() != clip.frame_count * n)
    throw std::invalid_argument("write_bvh: the clip has " + std::to_string(clip.values.size()) +
                                " values, not frame_count * values_per_frame");
  std::string text = bvh_header_text(clip.skeleton);
  text += "Frames: " + std::to_string(clip.frame_count) + "\nFrame Time: ";
  append_double(clip.frame_time, text);
  text += '\n';
  // Write in chunks of about 1 MB: no copy of the whole file in memory.
  for (std::size_t f = 0; f < clip.frame_count; ++f) {
    append_motion_line(clip.frame(f), text);
    if (text.size() >= (1u << 20)) {
      out.write(text.data(), static_cast<std::streamsize>(text.size()));
      text.clear();
    }
  }
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

void write_bvh_file(const Clip& clip, const std::filesystem::path& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error(platform::utf8_string(path) + ": cannot open for writing");
  write_bvh(clip, out);
  out.flush();
  if (!out) throw std::runtime_error(platform::utf8_string(path) + ": write failed");
}

}  // namespace mocap
