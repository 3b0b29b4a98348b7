// File -> wire -> take, end to end: a real mocap-stream-sim serves a .bvh over loopback TCP
// to a real mocap-viewer --headless --record. In text format every motion line of the take
// is the file's own line (its tokens as written, one space apart); in binary formats the
// take holds the file's floats bit for bit. Every frame is sent once (no --loop) and
// received from the first: the sim holds frame 0 until the viewer is connected (--wait).
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

#include "child_process.h"
#include "generated_takes.h"
#include "stream/bvh/bvh_reader.h"
#include "stream/bvh/motion_line.h"
#include "test_support.h"

using namespace mocap;
namespace fs = std::filesystem;

namespace {

std::string program(const char* name) {
  const fs::path app = mocap::test::output_dir().parent_path().parent_path() / "app";
  return mocap::test::program_path(app, name).string();
}

bool have_programs() {
  if (fs::exists(program("mocap-stream-sim")) && fs::exists(program("mocap-viewer"))) return true;
  MESSAGE("SKIPPED: mocap-stream-sim / mocap-viewer not built");
  return false;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The motion lines of a .bvh text (after the "Frame Time:" line, which may hold tabs) as they are
// (a CR of CRLF kept), blank lines left out.
std::vector<std::string> motion_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t at = text.find('\n', text.find("Time:", text.find("MOTION")));
  while (at != std::string::npos && at + 1 < text.size()) {
    const std::size_t end = text.find('\n', at + 1);
    std::string line = text.substr(at + 1, end == std::string::npos ? end : end - at - 1);
    bool blank = true;
    for (char c : line) blank = blank && is_motion_separator(c);
    if (!blank) lines.push_back(std::move(line));
    at = end;
  }
  return lines;
}

// A line's tokens one space apart: how a recorder writes a text frame whatever the
// sender's separators (tabs, CRLF) were.
std::string tokens_of(const std::string& line) {
  std::string out;
  for (std::size_t i = 0; i < line.size();) {
    while (i < line.size() && is_motion_separator(line[i])) ++i;
    const std::size_t begin = i;
    while (i < line.size() && !is_motion_separator(line[i])) ++i;
    if (i == begin) continue;
    if (!out.empty()) out += ' ';
    out.append(line, begin, i - begin);
  }
  return out;
}

// `text` with every motion value written as Axis Neuron writes it, six decimals
// ("-20.000000"), which is not the shortest form of the float it reads as.
std::string six_decimals(const std::string& text) {
  const std::size_t motion = text.find('\n', text.find("Time:", text.find("MOTION"))) + 1;
  std::string out = text.substr(0, motion);
  for (const std::string& line : motion_lines(text)) {
    std::string tokens = tokens_of(line), written;
    for (std::size_t i = 0; i < tokens.size();) {
      const std::size_t end = std::min(tokens.find(' ', i), tokens.size());
      char value[64];
      std::snprintf(value, sizeof value, "%.6f", std::stod(tokens.substr(i, end - i)));
      if (!written.empty()) written += ' ';
      written += value;
      i = end + 1;
    }
    out += written + "\n";
  }
  return out;
}

// Serves `file` once in `format` at 2000 frames/s to the viewer's headless record into
// `take`; the viewer's output. Fails the test when either program reports a problem.
std::string serve_and_record(const fs::path& file, const char* format, std::size_t frames,
                             const fs::path& take) {
  fs::remove(take);
  FILE* sim = mocap::test::open_command(program("mocap-stream-sim") + " " + file.string() +
                                        " --port 0 --rate 2000 --wait --format " + format);
  REQUIRE(sim != nullptr);
  unsigned port = 0;
  char line[512];
  while (port == 0 && std::fgets(line, sizeof line, sim))
    if (std::sscanf(line, "port %u", &port) == 1) break;
  REQUIRE(port != 0);
  const double seconds = 1.5 + static_cast<double>(frames) / 2000.0;
  int code = -1;
  const std::string out = mocap::test::run_command(
      program("mocap-viewer") + " --headless --connect 127.0.0.1:" + std::to_string(port) +
          " --record " + take.string() + " --duration " + std::to_string(seconds) + " 2>&1",
      code);
  std::string sim_log;
  while (std::fgets(line, sizeof line, sim)) sim_log += line;
  CAPTURE(out);
  CAPTURE(sim_log);
  CHECK(mocap::test::close_command(sim) == 0);  // it exits by itself once every frame is sent
  CHECK(code == 0);
  CHECK(out.find("recorded " + std::to_string(frames) + " frames") != std::string::npos);
  CHECK(out.find("bad frames: 0") != std::string::npos);
  return out;
}

// Text: the take's motion lines are the file's, token for token; where the file writes
// neither tabs nor CRLF, byte for byte up to the line end. Binary: the same floats.
void check_file_to_take(const fs::path& file, const std::string& name) {
  CAPTURE(file.string());
  const std::string text = read_text(file);
  const std::vector<std::string> file_lines = motion_lines(text);
  const Clip clip = read_bvh_file(file);
  REQUIRE(file_lines.size() == clip.frame_count);
  const fs::path dir = mocap::test::output_dir() / "net" / "file-tokens";
  fs::create_directories(dir);
  const fs::path take = dir / (name + ".take.bvh");

  serve_and_record(file, "text", clip.frame_count, take);
  const std::vector<std::string> take_lines = motion_lines(read_text(take));
  REQUIRE(take_lines.size() == file_lines.size());
  std::size_t same_tokens = 0, same_bytes = 0;
  for (std::size_t f = 0; f < file_lines.size(); ++f) {
    same_tokens += take_lines[f] == tokens_of(file_lines[f]) ? 1 : 0;
    // A recorder ends each line with '\n' alone (the real files end theirs with " \n").
    std::string_view line = file_lines[f];
    while (!line.empty() && is_motion_separator(line.back())) line.remove_suffix(1);
    same_bytes += take_lines[f] == line ? 1 : 0;
  }
  CHECK(same_tokens == file_lines.size());
  if (text.find('\r') == std::string::npos && text.find('\t') == std::string::npos)
    CHECK(same_bytes == file_lines.size());
  if (same_tokens != file_lines.size())
    for (std::size_t f = 0; f < file_lines.size(); ++f)
      if (take_lines[f] != tokens_of(file_lines[f])) {
        CAPTURE(take_lines[f].substr(0, 200));
        CAPTURE(file_lines[f].substr(0, 200));
        FAIL_CHECK("frame " << f << " differs");
        break;
      }

  for (const char* format : {"binary", "binary-old"}) {
    CAPTURE(format);
    serve_and_record(file, format, clip.frame_count, take);
    const Clip back = read_bvh_file(take);
    REQUIRE(back.values.size() == clip.values.size());
    CHECK(std::memcmp(back.values.data(), clip.values.data(), clip.values.size() * 4) == 0);
  }
}

}  // namespace

TEST_CASE("mocap-stream-sim serves a generated take's own tokens: file -> wire -> take") {
  if (!have_programs()) return;
  const fs::path dir = mocap::test::output_dir() / "net" / "file-tokens";
  fs::create_directories(dir);
  // As generated: shortest floats; CRLF (neuron-180), tabs (neuron-360).
  for (const std::string name : {"neuron-354", "neuron-180", "neuron-360"}) {
    CAPTURE(name);
    check_file_to_take(mocap::test::generated_take(name).path, name);
  }
  // Axis Neuron's six decimals, which shortest floats would lose ("-20" for "-20.000000").
  for (const std::string name : {"neuron-354", "studio-186"}) {
    CAPTURE(name);
    const fs::path file = dir / (name + "-6-decimals.bvh");
    std::ofstream(file, std::ios::binary)
        << six_decimals(read_text(mocap::test::generated_take(name).path));
    check_file_to_take(file, name + "-6-decimals");
  }
}

TEST_CASE("mocap-stream-sim serves a real recording's own tokens: file -> wire -> take") {
  if (!have_programs() || !mocap::test::have_shared_data()) return;
  for (const char* name :
       {"pn-354-209f", "pn-354-boxing-176f", "pn-354-tpose-1f", "pn-180-crlf-2156f"}) {
    const fs::path file = mocap::test::shared_data_dir() / "bvh" / (std::string(name) + ".bvh");
    if (!fs::exists(file)) {
      MESSAGE("not in ../shared/data: " << file.string());
      continue;
    }
    check_file_to_take(file, name);
  }
}
