// The bad-file corpus (tests/corpus/bad_bvh/, written by tests/corpus/make_bad_bvh.py) and
// a few huge inputs made at run time: each must fail with a file:line:col BvhError, within
// a bounded time and a bounded growth of peak memory. Each read runs in a forked child, so
// a crash or a hang is reported as such and VmHWM measures that one read alone. Windows has
// no fork: there each read runs on a thread of the test with the same time limit, and the
// growth of the process's peak working set stands for VmHWM (a crash ends the whole run).
#include <doctest/doctest.h>
#ifdef _WIN32
#include <windows.h>
// (psapi.h needs windows.h first)
#include <psapi.h>

#include <future>
#include <memory>
#include <thread>
#else
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#endif

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "stream/bvh/bvh_reader.h"
#include "support/proc_status.h"
#include "test_support.h"

using namespace mocap;

namespace {

#ifdef MOCAP_SANITIZED
constexpr double kSlowdown = 5.0;  // sanitizers make every byte slower
// The sanitizer's own memory (shadow, redzones, the freed-memory quarantine, its
// allocator's chunk reservations) lands in VmHWM too: the peak-memory bound is widened by
// this factor plus a fixed allowance; the error and time checks stay as they are.
constexpr long kMemoryScale = 4;
constexpr long kMemoryAllowanceKb = 64 * 1024;
#else
constexpr double kSlowdown = 1.0;
constexpr long kMemoryScale = 1;
constexpr long kMemoryAllowanceKb = 0;
#endif

#ifndef _WIN32
// CPU time, not wall time: the machine is shared, and a bound must not fail because other
// processes ran (a real hang is caught by the wall-clock kill in read_in_child).
double process_cpu_seconds() {
  timespec ts{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

#endif

struct Outcome {
  enum Kind { BvhErrorThrown, NoError, OtherException, Crashed, Hung } kind = Crashed;
  std::string what;
  double seconds = 0;  // CPU seconds of the read
  long peak_growth_kb = 0;
};

// Reads `path` and says how it went: the one read both read_in_child variants run.
Outcome::Kind read_classified(const std::filesystem::path& path, std::string& what) {
  try {
    read_bvh_file(path);
    return Outcome::NoError;
  } catch (const BvhError& e) {
    what = e.what();
    return Outcome::BvhErrorThrown;
  } catch (const std::exception& e) {
    what = e.what();
    return Outcome::OtherException;
  }
}

struct ChildReport {
  int kind;
  double seconds;
  long peak_growth_kb;
  char what[2048];
};

#ifdef _WIN32
double process_cpu_seconds() {
  FILETIME created, exited, kernel, user;
  ::GetProcessTimes(::GetCurrentProcess(), &created, &exited, &kernel, &user);
  const auto ticks = [](const FILETIME& t) {
    return static_cast<double>((std::uint64_t{t.dwHighDateTime} << 32) | t.dwLowDateTime);
  };
  return (ticks(kernel) + ticks(user)) * 1e-7;  // 100 ns ticks
}

long peak_working_set_kb() {
  PROCESS_MEMORY_COUNTERS c{};
  c.cb = sizeof c;
  ::GetProcessMemoryInfo(::GetCurrentProcess(), &c, sizeof c);
  return static_cast<long>(c.PeakWorkingSetSize / 1024);
}

// Reads `path` on a thread of its own; gives up on it (Hung) after `timeout_s`.
Outcome read_in_child(const std::filesystem::path& path, double timeout_s) {
  auto result = std::make_shared<std::promise<Outcome>>();
  std::future<Outcome> done = result->get_future();
  std::thread([path, result] {
    Outcome r;
    const long before = peak_working_set_kb();
    const double t0 = process_cpu_seconds();
    r.kind = read_classified(path, r.what);
    r.seconds = process_cpu_seconds() - t0;
    r.peak_growth_kb = peak_working_set_kb() - before;
    result->set_value(std::move(r));
  }).detach();
  if (done.wait_for(std::chrono::duration<double>(timeout_s)) != std::future_status::ready) {
    Outcome hung;
    hung.kind = Outcome::Hung;
    return hung;
  }
  return done.get();
}
#else
// Reads `path` in a forked child; kills it after `timeout_s`.
Outcome read_in_child(const std::filesystem::path& path, double timeout_s) {
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::close(fds[0]);
    ChildReport r{};
    const long before = mocap::test::proc_status_kb("VmHWM:");
    const double t0 = process_cpu_seconds();
    std::string what;
    r.kind = read_classified(path, what);
    std::snprintf(r.what, sizeof r.what, "%s", what.c_str());
    r.seconds = process_cpu_seconds() - t0;
    r.peak_growth_kb = mocap::test::proc_status_kb("VmHWM:") - before;
    const ssize_t written = ::write(fds[1], &r, sizeof r);
    ::_exit(written == static_cast<ssize_t>(sizeof r) ? 0 : 1);
  }
  ::close(fds[1]);
  Outcome out;
  ChildReport r{};
  std::size_t got = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  bool hung = false;
  while (got < sizeof r) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                          deadline - std::chrono::steady_clock::now())
                          .count();
    pollfd p{fds[0], POLLIN, 0};
    if (left <= 0 || ::poll(&p, 1, static_cast<int>(std::max<long long>(left, 1))) == 0) {
      hung = true;
      break;
    }
    const ssize_t n = ::read(fds[0], reinterpret_cast<char*>(&r) + got, sizeof r - got);
    if (n <= 0) break;
    got += static_cast<std::size_t>(n);
  }
  ::close(fds[0]);
  if (hung) ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (hung) {
    out.kind = Outcome::Hung;
  } else if (got == sizeof r && WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    out.kind = static_cast<Outcome::Kind>(r.kind);
    out.what = r.what;
    out.seconds = r.seconds;
    out.peak_growth_kb = r.peak_growth_kb;
  } else {
    out.kind = Outcome::Crashed;
    out.what = WIFSIGNALED(status) ? "signal " + std::to_string(WTERMSIG(status)) : "exit";
  }
  return out;
}
#endif

// "<path>:<line>:<column>: <message>" with line and column from 1 and a message.
bool names_file_line_column(const std::string& what, const std::string& path) {
  if (what.compare(0, path.size(), path) != 0) return false;
  std::size_t i = path.size();
  for (int field = 0; field < 2; ++field) {
    if (i >= what.size() || what[i] != ':') return false;
    const std::size_t start = ++i;
    while (i < what.size() && std::isdigit(static_cast<unsigned char>(what[i]))) ++i;
    if (i == start || what[start] == '0') return false;
  }
  return what.compare(i, 2, ": ") == 0 && i + 2 < what.size() && what[i + 2] != ' ';
}

// The checks every bad file must pass; returns the outcome for the figures.
Outcome check_rejected(const std::filesystem::path& path, double max_seconds, long max_growth_kb) {
  CAPTURE(path.string());
  const Outcome o = read_in_child(path, 20.0 * kSlowdown);
  CAPTURE(o.what);
  CHECK(o.kind == Outcome::BvhErrorThrown);
  CHECK(names_file_line_column(o.what, path.string()));
  CHECK(o.seconds < max_seconds * kSlowdown);
  CHECK(o.peak_growth_kb <= max_growth_kb * kMemoryScale + kMemoryAllowanceKb);
  return o;
}

void write_repeated(std::ofstream& out, std::string_view piece, std::size_t bytes) {
  std::string chunk;
  while (chunk.size() < (1u << 20)) chunk += piece;
  for (std::size_t done = 0; done < bytes; done += chunk.size())
    out.write(chunk.data(), static_cast<std::streamsize>(std::min(chunk.size(), bytes - done)));
}

}  // namespace

TEST_CASE("every file of the bad-BVH corpus fails cleanly, fast, in bounded memory") {
  const auto dir = test::source_dir() / "tests" / "corpus" / "bad_bvh";
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".bvh") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  CHECK(files.size() >= 50);
  double slowest = 0;
  long most_kb = 0;
  std::string slowest_name, most_name;
  for (const auto& f : files) {
    CHECK(std::filesystem::file_size(f) < 20000);
    const Outcome o = check_rejected(f, 2.0, 16 * 1024);
    if (o.seconds > slowest) slowest = o.seconds, slowest_name = f.filename().string();
    if (o.peak_growth_kb > most_kb) most_kb = o.peak_growth_kb, most_name = f.filename().string();
  }
  MESSAGE(files.size() << " bad files rejected; slowest " << slowest * 1e3 << " ms ("
                       << slowest_name << "), largest peak RSS growth " << most_kb << " kB ("
                       << most_name << ")");
}

TEST_CASE("huge bad inputs made at run time: 10 000 levels, 100 MB single lines") {
  const auto dir = test::output_dir();
  const std::size_t kBig = 100u << 20;
  const std::string small_header =
      "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 3 Xrotation Yrotation Zrotation\n}\n"
      "MOTION\nFrames: 1\nFrame Time: 0.1\n";
  struct Big {
    const char* name;
    std::string prefix, piece;
    std::size_t bytes;
    const char* message;
  };
  std::string deep = "HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\nCHANNELS 1 Xrotation\n";
  for (int i = 1; i < 10000; ++i)
    deep += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\nCHANNELS 1 Xrotation\n";
  const Big cases[] = {
      {"nesting-10000.bvh", deep, "", 0, ":1026:1: nesting deeper than 256 levels"},
      {"line-100mb-values.bvh", small_header, "1 ", kBig, ":10:7: frame 1: more than 3 values"},
      {"line-100mb-digits.bvh", small_header, "1", kBig, ":10:1: frame 1: value '1111"},
      {"line-100mb-name.bvh", "HIERARCHY\nROOT ", "x", kBig, ":2:6: joint name longer than"},
      {"line-100mb-token.bvh", "", "~", kBig, ":1:1: expected HIERARCHY, found '~~~~"},
  };
  for (const Big& b : cases) {
    const auto path = dir / b.name;
    {
      std::ofstream out(path, std::ios::binary | std::ios::trunc);
      out << b.prefix;
      if (b.bytes) write_repeated(out, b.piece, b.bytes);
    }
    const std::size_t size = std::filesystem::file_size(path);
    // Memory: at most the file's own pages (it is mapped; AddressSanitizer adds an eighth
    // for their shadow) plus a little.
    const Outcome o = check_rejected(path, 2.0, static_cast<long>(size / 1024 * 5 / 4) + 16 * 1024);
    CHECK(o.what.find(b.message) != std::string::npos);
    MESSAGE(std::string(b.name) << " (" << size / 1024 << " kB): " << o.seconds * 1e3
                                << " ms, peak RSS +" << o.peak_growth_kb << " kB");
    std::filesystem::remove(path);
  }
}
