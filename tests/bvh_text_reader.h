// A test-side reader of BVH text, independent of stream/bvh: joint names and channel counts
// from the header's ROOT/JOINT and CHANNELS lines, Frames and Frame Time, and every motion
// row parsed with strtof. Tests take their expected values from here, not from the parser
// under test. Deliberately small and naive (whitespace-separated tokens, any line ending).
#pragma once
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace mocap::test {

struct BvhText {
  std::vector<std::string> joints;  // ROOT and JOINT names, in file order
  std::vector<int> channels;        // CHANNELS count of each joint
  std::vector<std::vector<std::string>> channel_names;
  std::size_t frames = 0;                // the Frames: line
  double frame_time = 0.0;               // the Frame Time: line
  std::vector<std::vector<float>> rows;  // the motion rows as written
  std::vector<std::string> row_text;     // each motion row's text, line end stripped
  std::size_t values_per_frame() const {
    std::size_t n = 0;
    for (int c : channels) n += static_cast<std::size_t>(c);
    return n;
  }
};

inline std::vector<float> floats_of(const std::string& line) {
  std::vector<float> v;
  const char* p = line.c_str();
  for (;;) {
    char* end = nullptr;
    const float f = std::strtof(p, &end);
    if (end == p) break;
    v.push_back(f);
    p = end;
  }
  return v;
}

inline BvhText read_bvh_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  BvhText t;
  std::string line;
  bool motion = false, rows = false;
  while (std::getline(in, line)) {
    while (!line.empty() && (line.back() == '\r' || line.back() == '\n')) line.pop_back();
    std::istringstream words(line);
    std::string first;
    words >> first;
    if (rows) {
      if (first.empty()) continue;
      t.row_text.push_back(line);
      t.rows.push_back(floats_of(line));
    } else if (!motion && (first == "ROOT" || first == "JOINT")) {
      std::string name;
      words >> name;
      t.joints.push_back(name);
    } else if (!motion && first == "CHANNELS") {
      int n = 0;
      words >> n;
      t.channels.push_back(n);
      std::vector<std::string> names(static_cast<std::size_t>(n));
      for (auto& c : names) words >> c;
      t.channel_names.push_back(names);
    } else if (first == "MOTION") {
      motion = true;
    } else if (motion && first == "Frames:") {
      words >> t.frames;
    } else if (motion && first == "Frame") {
      std::string time;
      words >> time >> t.frame_time;  // "Frame Time: 0.008333"
      rows = true;
    }
  }
  return t;
}

}  // namespace mocap::test
