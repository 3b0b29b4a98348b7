// bench_bvh_reader: read_bvh_file on a generated Neuron clip (354 values a frame) against a
// same-run baseline that only std::from_chars-parses the same motion text into a
// preallocated float array; and the reader's peak memory against the float data.
//
// Memory is measured in a fresh child process (this program re-executed with --measure):
// VmHWM (peak resident set, which counts the file's mapped pages as well as the heap)
// before and after read_bvh_file, growth divided by frames * values * sizeof(float).
//
// Times are CPU time of the reading thread, best of 3.
//
// Usage: bench_bvh_reader [FRAMES]  (default 100000; the file goes to the temp dir)
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "stream/bvh/bvh_reader.h"
#include "stream/bvh/bvh_writer.h"
#include "stream/bvh/motion_line.h"
#include "stream/model/neuron_skeleton.h"
#include "support/proc_status.h"

using namespace mocap;

namespace {

// A deterministic motion: positions around their offsets, rotations in +-180 degrees, with
// 2 to 6 decimals (real exports use 2 or 6).
void generate(const std::filesystem::path& path, std::size_t frames) {
  const Skeleton s = neuron_skeleton({NeuronVariant::AxisNeuron, true, false, EulerOrder::YXZ});
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  std::string text = bvh_header_text(s);
  text += "Frames: " + std::to_string(frames) + "\nFrame Time: 0.016667\n";
  std::vector<float> values(s.values_per_frame);
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  auto next = [&]() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) * (1.0 / 9007199254740992.0);  // [0, 1)
  };
  static constexpr double kScale[] = {1e2, 1e3, 1e4, 1e5, 1e6};
  for (std::size_t f = 0; f < frames; ++f) {
    for (std::size_t i = 0; i < values.size(); ++i) {
      const bool position = i % 6 < 3;
      const double raw =
          position ? (f % 7 == 0 && i < 3 ? 100.0 : 20.0) * (next() - 0.5) : 360.0 * (next() - 0.5);
      const double scale = kScale[(i + f) % 5];
      values[i] = static_cast<float>(std::round(raw * scale) / scale);
    }
    append_motion_line(values, text);
    if (text.size() > (1u << 20)) {
      out.write(text.data(), static_cast<std::streamsize>(text.size()));
      text.clear();
    }
  }
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::string s(std::filesystem::file_size(path), '\0');
  in.read(s.data(), static_cast<std::streamsize>(s.size()));
  return s;
}

// The baseline: nothing but skipping separators and std::from_chars.
std::size_t baseline_parse(std::string_view motion, std::vector<float>& out) {
  const char* p = motion.data();
  const char* const end = p + motion.size();
  float* dst = out.data();
  float* const dst_end = dst + out.size();
  while (p != end && dst != dst_end) {
    while (p != end && (*p == ' ' || *p == '\n' || *p == '\r' || *p == '\t')) ++p;
    if (p == end) break;
    p = std::from_chars(p, end, *dst++).ptr;
  }
  return static_cast<std::size_t>(dst - out.data());
}

// Best of `runs` in CPU seconds of this thread (user + system, so page faults count):
// other processes on a shared machine then do not skew the ratio the way wall time would.
double thread_cpu_seconds() {
  timespec ts{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

// The shared motion-line parser alone (line split + parse_motion_line), same array: the
// part of the reader's cost that the live text decoder shares.
std::size_t motion_line_parse(std::string_view motion, std::vector<float>& out) {
  const char* p = motion.data();
  const char* const end = p + motion.size();
  std::size_t frames = 0;
  while (p < end && (frames + 1) * 354 <= out.size()) {
    const char* nl =
        static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(end - p)));
    if (!nl) nl = end;
    const MotionLineResult r =
        parse_motion_line(std::string_view(p, static_cast<std::size_t>(nl - p)),
                          std::span<float>(out.data() + frames * 354, 354));
    frames += r.ok() && r.count == 354;
    p = nl + 1;
  }
  return frames;
}

template <class F>
double best_seconds(int runs, F&& f) {
  double best = 1e30;
  for (int r = 0; r < runs; ++r) {
    const double t0 = thread_cpu_seconds();
    f();
    best = std::min(best, thread_cpu_seconds() - t0);
  }
  return best;
}

int measure_child(const char* path) {
  const long before = mocap::test::proc_status_kb("VmHWM:");
  const Clip clip = read_bvh_file(path);
  const long after = mocap::test::proc_status_kb("VmHWM:");
  std::printf("%ld %zu\n", after - before, clip.values.size() * sizeof(float));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 3 && std::strcmp(argv[1], "--measure") == 0) return measure_child(argv[2]);
  const std::size_t frames = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 100000;
  const auto path = std::filesystem::temp_directory_path() /
                    ("bench_bvh_reader_" + std::to_string(::getpid()) + ".bvh");
  generate(path, frames);
  const double mb = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
  std::printf("file: %zu frames x 354 values, %.1f MB\n", frames, mb);

  // Baseline over the motion text held in memory (the most favourable case for it).
  std::size_t parsed = 0;
  double baseline_s = 0, memory_s = 0;
  {
    const std::string text = slurp(path);
    const std::size_t motion_start = text.find('\n', text.find("Frame Time:")) + 1;
    const std::string_view motion = std::string_view(text).substr(motion_start);
    std::vector<float> floats(frames * 354);
    baseline_s = best_seconds(3, [&] { parsed = baseline_parse(motion, floats); });
    if (parsed != floats.size()) std::printf("baseline parsed %zu values?\n", parsed);
    const double motion_mb = static_cast<double>(motion.size()) / 1e6;
    std::printf("baseline from_chars loop: %.0f MB/s (motion text %.1f MB, in memory)\n",
                motion_mb / baseline_s, motion_mb);
    std::size_t lines = 0;
    const double line_s = best_seconds(3, [&] { lines = motion_line_parse(motion, floats); });
    if (lines != frames) std::printf("parse_motion_line parsed %zu frames?\n", lines);
    std::printf("parse_motion_line alone: %.0f MB/s   ratio to baseline %.2f\n", motion_mb / line_s,
                baseline_s / line_s);
    baseline_s *= mb / motion_mb;  // same bytes as the whole file, for the ratios below
    std::size_t count = 0;
    memory_s = best_seconds(3, [&] { count = read_bvh(text).frame_count; });
    if (count != frames) std::printf("read_bvh read %zu frames?\n", count);
  }
  std::size_t count = 0;
  const double file_s = best_seconds(3, [&] { count = read_bvh_file(path).frame_count; });
  if (count != frames) std::printf("read_bvh_file read %zu frames?\n", count);
  const double baseline_rate = mb / baseline_s;
  std::printf("read_bvh_file: %.0f MB/s   ratio to baseline %.2f (target >= 0.6)\n", mb / file_s,
              (mb / file_s) / baseline_rate);
  std::printf("read_bvh (text in memory): %.0f MB/s   ratio to baseline %.2f\n", mb / memory_s,
              (mb / memory_s) / baseline_rate);

  // Peak memory of one read in a fresh process.
  char self[4096];
  const ssize_t n = ::readlink("/proc/self/exe", self, sizeof self - 1);
  if (n > 0) {
    self[n] = '\0';
    const std::string command = "'" + std::string(self) + "' --measure '" + path.string() + "'";
    if (FILE* child = ::popen(command.c_str(), "r")) {
      long growth_kb = 0;
      std::size_t float_bytes = 0;
      if (std::fscanf(child, "%ld %zu", &growth_kb, &float_bytes) == 2 && float_bytes > 0)
        std::printf(
            "peak memory of read_bvh_file: +%.1f MB VmHWM for %.1f MB of floats = %.2fx "
            "(target <= 1.3x)\n",
            static_cast<double>(growth_kb) / 1024.0, static_cast<double>(float_bytes) / 1048576.0,
            static_cast<double>(growth_kb) * 1024.0 / static_cast<double>(float_bytes));
      ::pclose(child);
    }
  }
  std::filesystem::remove(path);
  return 0;
}
