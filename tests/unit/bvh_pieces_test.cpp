// The BVH reader over a text in pieces (read_bvh_file's bounded buffer): the same clip,
// warnings, errors and progress calls as read_bvh wherever the pieces are cut, a file that
// shrinks or grows while it is read, and peak memory near the float data alone.
#include <doctest/doctest.h>
#ifndef _WIN32
#include <sys/wait.h>
#include <unistd.h>
#endif
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "child_process.h"
#include "generated_takes.h"
#include "stream/bvh/bvh_pieces.h"
#include "stream/bvh/bvh_reader.h"
#include "support/proc_status.h"
#include "test_support.h"

using namespace mocap;
namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// What one read gave: the error, or the clip, and the progress fractions on the way.
struct Outcome {
  std::string error;
  Clip clip;
  std::vector<double> progress;
};

// buffer == 0: read_bvh of the text in memory; otherwise read_bvh_pieces through a
// buffer of that many bytes. `cancel_at`: the progress call that returns false (0: none).
Outcome read_with(std::string_view text, bool recover, std::size_t buffer,
                  std::size_t cancel_at = 0) {
  Outcome o;
  BvhReadOptions options;
  options.recover = recover;
  options.progress = [&](double f) {
    o.progress.push_back(f);
    return o.progress.size() != cancel_at;
  };
  try {
    if (buffer == 0) {
      o.clip = read_bvh(text, "t.bvh", options);
    } else {
      bvh_detail::MemorySource source(text);
      o.clip = bvh_detail::read_bvh_pieces(source, "t.bvh", options, buffer);
    }
  } catch (const BvhError& e) {
    o.error = e.what();
  }
  return o;
}

// Equal down to the bits of every value and the words of every warning.
void check_same(const Outcome& a, const Outcome& b) {
  CHECK(a.error == b.error);
  CHECK(a.progress == b.progress);
  CHECK(a.clip.frame_count == b.clip.frame_count);
  CHECK(a.clip.frame_time == b.clip.frame_time);
  CHECK(a.clip.warnings == b.clip.warnings);
  REQUIRE(a.clip.values.size() == b.clip.values.size());
  // memcmp must not get the null data() of an empty vector.
  CHECK((a.clip.values.empty() || std::memcmp(a.clip.values.data(), b.clip.values.data(),
                                              a.clip.values.size() * sizeof(float)) == 0));
  REQUIRE(a.clip.skeleton.joints.size() == b.clip.skeleton.joints.size());
  for (std::size_t j = 0; j < a.clip.skeleton.joints.size(); ++j) {
    CHECK(a.clip.skeleton.joints[j].name == b.clip.skeleton.joints[j].name);
    CHECK(a.clip.skeleton.joints[j].channels == b.clip.skeleton.joints[j].channels);
  }
  CHECK(a.clip.skeleton.end_sites.size() == b.clip.skeleton.end_sites.size());
}

// Small texts that exercise each path: a BOM, CRLF and tabs, blank lines, a line too short,
// too long or cut, an unterminated last line, a count that is too small or absurd.
std::vector<std::string> small_texts() {
  const std::string head =
      "HIERARCHY\r\nROOT Hips\r\n{\r\n\tOFFSET 0 0 0\r\n\tCHANNELS 3 Xposition Yrotation "
      "Zrotation\r\n\tEnd Site\r\n\t{\r\n\t\tOFFSET 0 1 0\r\n\t}\r\n}\r\nMOTION\r\n";
  const std::string lines = "1 2 3\r\n\r\n4.5 -5e-3 6\r\n  7\t8 9  \r\n";
  std::vector<std::string> texts = {
      head + "Frames: 3\r\nFrame Time: 0.01\r\n" + lines,
      "\xEF\xBB\xBF" + head + "Frames: 3\nFrame Time: 0.01\n" + lines + "\n\n",
      head + "Frames: 4\nFrame Time: 0.01\n" + lines + "1 2 3",   // unterminated last line
      head + "Frames: 3\nFrame Time: 0.01\n" + lines + "1 2 3",   // ... beyond the count
      head + "Frames: 4\nFrame Time: 0.01\n" + lines + "1 2 3.",  // ... cut in a value
      head + "Frames: 4\nFrame Time: 0.01\n" + lines + "1 2",     // ... short
      head + "Frames: 2\nFrame Time: 0.01\n" + lines,             // more than declared
      head + "Frames: 9\nFrame Time: 0.01\n" + lines,             // fewer than declared
      head + "Frames: 999999999\nFrame Time: 0.01\n" + lines,     // absurd count
      head + "Frames: 3\nFrame Time: 0.01\n1 2 3\n4 5\n6 7 8\n",  // a short frame
      head + "Frames: 3\nFrame Time: 0.01\n1 2 3\n4 5 6 7\n",     // a long frame
      head + "Frames: 3\nFrame Time: 0.01\n1 2 3\n4 x 6\n",       // a bad value
      head + "Frames: 3\nFrame Time: 0.01 junk\n1 2 3\n",         // junk after the time
      head + "Frames: 0\nFrame Time: 0.01",                       // ends in the header
      head + "Frames:",
      head,
      "HIERARCHY\nROOT",
      "",
      "\xEF\xBB",
      "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 2 Xrotation\n}\nMOTION\n",
  };
  return texts;
}

}  // namespace

TEST_CASE("read_bvh_pieces: each small text cut at every byte reads as read_bvh reads it") {
  // Buffers of 1 to 80 bytes put a piece's end on every byte of these texts at least once
  // (in the header too, which is parsed again from a larger buffer).
  for (const std::string& text : small_texts())
    for (bool recover : {false, true}) {
      const Outcome whole = read_with(text, recover, 0);
      for (std::size_t buffer = 1; buffer <= 80; ++buffer) {
        CAPTURE(text);
        CAPTURE(recover);
        CAPTURE(buffer);
        check_same(read_with(text, recover, buffer), whole);
      }
    }
}

TEST_CASE("read_bvh_pieces: the corpus of bad and valid files reads as read_bvh reads it") {
  std::vector<fs::path> files;
  for (const auto* dir : {"tests/corpus/bad_bvh", "tests/fuzz/corpus/bvh_reader"})
    for (const auto& e : fs::directory_iterator(test::source_dir() / dir))
      files.push_back(e.path());
  REQUIRE(files.size() > 50);
  for (const fs::path& file : files) {
    const std::string text = slurp(file);
    for (bool recover : {false, true}) {
      const Outcome whole = read_with(text, recover, 0);
      for (std::size_t buffer : {1, 2, 3, 5, 17, 64, 251, 4093}) {
        CAPTURE(file.filename().string());
        CAPTURE(recover);
        CAPTURE(buffer);
        check_same(read_with(text, recover, buffer), whole);
      }
    }
  }
}

TEST_CASE("read_bvh_pieces: the 8 MB take through buffers smaller than a line and odd sizes") {
  // About 2 KB a line: a 1-byte buffer grows to hold one line, 4093 holds one or two, the
  // others cut lines at places that move from buffer to buffer. Progress calls and a cancel
  // land on the same lines as in memory.
  const std::string text = slurp(test::generated_take("neuron-354-big").path);
  REQUIRE(text.size() > 8000000);
  for (bool recover : {false, true}) {
    const Outcome whole = read_with(text, recover, 0);
    REQUIRE(whole.error.empty());
    CHECK(whole.clip.frame_count == 4000);
    CHECK(whole.progress.size() > 8);
    for (std::size_t buffer : {std::size_t{1}, std::size_t{4093}, std::size_t{65521},
                               std::size_t{1000003}, bvh_detail::kReadBufferBytes}) {
      CAPTURE(buffer);
      check_same(read_with(text, recover, buffer), whole);
    }
  }
  const Outcome cancelled = read_with(text, false, 0, 3);
  CHECK(cancelled.error.find(": cancelled") != std::string::npos);
  check_same(read_with(text, false, 65521, 3), cancelled);
}

TEST_CASE("read_bvh_file: the generated takes read as read_bvh reads their bytes") {
  for (const auto& take : test::generated_takes()) {
    CAPTURE(take.name);
    const std::string text = slurp(take.path);
    const Clip file = read_bvh_file(take.path);
    const Clip memory = read_bvh(text, take.path.string());
    CHECK(file.frame_count == memory.frame_count);
    CHECK(file.values == memory.values);
    CHECK(file.warnings == memory.warnings);
  }
}

TEST_CASE("read_bvh_file: a file that grows while it is read gives the bytes it had at open") {
  const fs::path big = test::generated_take("neuron-354-big").path;
  const std::uintmax_t size = fs::file_size(big);
  const fs::path p = test::output_dir() / "pieces_growing.bvh";
  fs::copy_file(big, p, fs::copy_options::overwrite_existing);
  // Appended at the first progress call (after 1 MB of motion, with more still unread).
  BvhReadOptions grow;
  bool appended = false;
  grow.progress = [&](double) {
    if (!appended) std::ofstream(p, std::ios::binary | std::ios::app) << "1 2 3\n";
    appended = true;
    return true;
  };
  const Clip grown = read_bvh_file(p, grow);
  CHECK(appended);
  CHECK(fs::file_size(p) == size + 6);
  CHECK(grown.frame_count == 4000);
  CHECK(grown.warnings.empty());
  fs::remove(p);
}

TEST_CASE("read_bvh_file: a file that shrinks while it is read is an error naming the bytes") {
#ifdef _WIN32
  MOCAP_POSIX_ONLY("truncating a file that another handle is reading");
#else
  const fs::path big = test::generated_take("neuron-354-big").path;
  const std::uintmax_t size = fs::file_size(big);
  const fs::path p = test::output_dir() / "pieces_shrinking.bvh";
  fs::copy_file(big, p, fs::copy_options::overwrite_existing);
  // Cut to 5 MB at the first progress call, when about 2 MB have been read.
  BvhReadOptions shrink;
  shrink.progress = [&](double) {
    if (fs::file_size(p) == size) fs::resize_file(p, 5000000);
    return true;
  };
  try {
    read_bvh_file(p, shrink);
    FAIL("no error for a file that shrank");
  } catch (const BvhError& e) {
    CHECK(e.line == 0);
    CHECK(e.message == "the file became shorter while it was read (5000000 of " +
                           std::to_string(size) + " bytes)");
  }
  fs::remove(p);
#endif
}

TEST_CASE("read_bvh_file: peak memory grows by the float data and the buffer, not the file") {
#ifndef __linux__
  MESSAGE("SKIPPED: VmHWM is read from Linux's /proc/self/status");
#else
  if (test::kSanitized) {
    MESSAGE("SKIPPED: a sanitizer's shadow memory is no measure of the reader's");
    return;
  }
  const test::GeneratedTake& take = test::generated_take("neuron-354-big");
  const std::uintmax_t file_bytes = fs::file_size(take.path);
  // In a child: the heap that earlier tests freed is given back to the system (or the
  // clip would reuse resident pages unseen), then the peak, inherited from this process,
  // is reset to the resident set by writing 5 to /proc/self/clear_refs.
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
#ifdef __GLIBC__
    ::malloc_trim(0);
#endif
    const bool reset = static_cast<bool>(std::ofstream("/proc/self/clear_refs") << "5");
    const long before = reset ? test::proc_status_kb("VmHWM:") : -1;
    const Clip clip = read_bvh_file(take.path);
    const long growth = before < 0 ? -1 : test::proc_status_kb("VmHWM:") - before;
    const long floats = static_cast<long>(clip.values.size() * sizeof(float) / 1024);
    const long both[2] = {growth, floats};
    const bool written = ::write(fds[1], both, sizeof both) == sizeof both;
    ::_exit(written ? 0 : 1);
  }
  ::close(fds[1]);
  long both[2] = {0, 0};
  const bool got = ::read(fds[0], both, sizeof both) == sizeof both;
  ::close(fds[0]);
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  REQUIRE(got);
  const long growth_kb = both[0], float_kb = both[1];
  if (growth_kb < 0) {
    MESSAGE("SKIPPED: /proc/self/clear_refs cannot reset the peak here");
    return;
  }
  MESSAGE("peak growth " << growth_kb << " kB for " << float_kb << " kB of floats, file "
                         << file_bytes / 1024 << " kB");
  CHECK(float_kb > 5000);
  CHECK(growth_kb >= float_kb);  // the measure sees the floats
  // The buffer (1 MB) and some slack (7.2 MB measured here for 5.5 MB of floats); the
  // whole file in memory would add its 8.4 MB.
  CHECK(growth_kb <= float_kb + 3072);
  CHECK(static_cast<double>(growth_kb) <= 1.5 * static_cast<double>(float_kb));
#endif
}
