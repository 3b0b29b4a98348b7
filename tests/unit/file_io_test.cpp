// The platform file layer on real files: FileReader (bounds, non-regular files, a file
// that shrinks while it is read) and take files (exclusive create, patch, sync, close).
#include <doctest/doctest.h>
#ifndef _WIN32
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#endif

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "child_process.h"
#include "stream/bvh/bvh_reader.h"
#include "stream/bvh/bvh_writer.h"
#include "stream/model/neuron_skeleton.h"
#include "stream/platform/file_io.h"
#include "test_support.h"

using namespace mocap;
namespace fs = std::filesystem;

namespace {

fs::path fresh(const std::string& name) {
  const fs::path p = test::output_dir() / name;
  fs::remove_all(p);
  return p;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void spit(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

// The whole of a file through platform::FileReader, as the BVH reader opens and reads it.
bool read_through_reader(const fs::path& path, std::uint64_t max_bytes, std::string& out,
                         std::string& error) {
  out.clear();
  platform::FileReader reader;
  if (!reader.open(path, max_bytes, error)) return false;
  out.resize(static_cast<std::size_t>(reader.size()));
  std::size_t got = 0;
  if (!reader.read(out.data(), out.size(), got, error)) {
    out.clear();
    return false;
  }
  out.resize(got);
  return true;
}

}  // namespace

TEST_CASE("FileReader: a regular file whole, the size bound, a missing file") {
  const fs::path p = fresh("file_io_plain.txt");
  spit(p, "hello\nworld\n");
  std::string bytes;
  std::string error;
  REQUIRE(read_through_reader(p, 1024, bytes, error));
  CHECK(bytes == "hello\nworld\n");
  CHECK_FALSE(read_through_reader(p, 5, bytes, error));
  CHECK(error.find("larger than the 5-byte limit (12 bytes)") != std::string::npos);
  CHECK_FALSE(read_through_reader(p.string() + ".absent", 1024, bytes, error));
  CHECK(error.find("cannot open: No such file") == 0);
}

#ifdef _WIN32
TEST_CASE("FileReader refuses the NUL device and a directory before reading (Windows)") {
  std::string bytes;
  std::string error;
  CHECK_FALSE(read_through_reader("NUL", platform::kDefaultMaxFileBytes, bytes, error));
  CHECK(error == "is not a regular file (a character device)");
  CHECK(bytes.empty());
  CHECK_FALSE(read_through_reader(test::output_dir(), 1 << 20, bytes, error));
  CHECK(error == "is a directory");
  try {
    read_bvh_file("NUL");
    FAIL("no error for NUL");
  } catch (const BvhError& e) {
    CHECK(std::string(e.what()) == "NUL: is not a regular file (a character device)");
  }
}

TEST_CASE("TakeFile and FileReader take UTF-8 names (Windows: the wide API)") {
  const fs::path p = test::output_dir() / fs::path(u8"take-\u00e9t\u00e9-\u65e5\u672c.bvh");
  fs::remove(p);
  platform::TakeFile take;
  REQUIRE(take.create(p, platform::CreateMode::Exclusive));
  CHECK(take.write("abc", 3));
  CHECK(take.close());
  std::string bytes;
  std::string error;
  REQUIRE(read_through_reader(p, 16, bytes, error));
  CHECK(bytes == "abc");
  CHECK(fs::exists(p));
  CHECK_FALSE(take.create(p, platform::CreateMode::Exclusive));
  CHECK(take.error().find(reinterpret_cast<const char*>(u8"\u65e5\u672c.bvh: File exists")) !=
        std::string::npos);
  fs::remove(p);
}
#endif

TEST_CASE("FileReader refuses /dev/zero, a pipe and a directory before reading") {
#ifdef _WIN32
  MOCAP_POSIX_ONLY("/dev/zero and mkfifo; the NUL device and a directory are tested above");
#else
  std::string bytes;
  std::string error;
  CHECK_FALSE(read_through_reader("/dev/zero", platform::kDefaultMaxFileBytes, bytes, error));
  CHECK(error == "is not a regular file (a character device)");
  CHECK(bytes.empty());
  const fs::path fifo = fresh("file_io_fifo");
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  CHECK_FALSE(read_through_reader(fifo, 1 << 20, bytes, error));  // no writer: no hang
  CHECK(error == "is not a regular file (a pipe)");
  CHECK_FALSE(read_through_reader(test::output_dir(), 1 << 20, bytes, error));
  CHECK(error == "is a directory");
  // Through the BVH reader: a BvhError naming the file, no memory growth, no hang.
  try {
    read_bvh_file("/dev/zero");
    FAIL("no error for /dev/zero");
  } catch (const BvhError& e) {
    CHECK(std::string(e.what()) == "/dev/zero: is not a regular file (a character device)");
  }
#endif
}

TEST_CASE("a BVH file truncated and rewritten while it is read: errors or clips, never a signal") {
#ifdef _WIN32
  MOCAP_POSIX_ONLY("fork, truncate and signals: the read maps nothing on either system");
#else
  const Skeleton s = neuron_skeleton({NeuronVariant::AxisNeuron, false, false, EulerOrder::YXZ});
  std::string text = bvh_header_text(s) + "Frames: 2000\nFrame Time: 0.008333\n";
  std::vector<float> values(s.values_per_frame, 1.25f);
  for (int f = 0; f < 2000; ++f) append_motion_line(values, text);
  const fs::path p = fresh("file_io_shrinking.bvh");
  spit(p, text);
  // In a child, so that a SIGBUS (what a mapped reader gets) is reported as such.
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    std::atomic<bool> stop{false};
    std::thread shrinker([&] {
      for (int i = 0; !stop; ++i) {
        ::truncate(p.c_str(), static_cast<off_t>(i % 2 ? 700 : 20000));  // inside the header
        spit(p, text);
      }
    });
    int clips = 0, errors = 0;
    for (int i = 0; i < 300; ++i) {
      try {
        BvhReadOptions o;
        o.recover = true;
        read_bvh_file(p, o);
        ++clips;
      } catch (const BvhError&) {
        ++errors;
      }
    }
    stop = true;
    shrinker.join();
    ::_exit(clips + errors == 300 ? 0 : 3);
  }
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  CHECK_FALSE(WIFSIGNALED(status));
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
#endif
}

TEST_CASE("TakeFile: exclusive create refuses an existing path and leaves it untouched") {
  const fs::path p = fresh("file_io_take.bvh");
  spit(p, "an earlier take\n");
  platform::TakeFile take;
  CHECK_FALSE(take.create(p, platform::CreateMode::Exclusive));
  CHECK(take.error().find("cannot create " + p.string() + ": File exists") == 0);
  CHECK(slurp(p) == "an earlier take\n");
  CHECK_FALSE(take.is_open());
  CHECK_FALSE(take.write("x", 1));

  REQUIRE(take.create(p, platform::CreateMode::Overwrite));
  CHECK(take.write("Frames: 0    \nabc\n", 18));
  CHECK(take.patch(8, "12", 2));
  CHECK_FALSE(take.patch(17, "xy", 2));  // past the end: refused, and the file is closed
  CHECK(take.error().find("offset past the written end") != std::string::npos);
  CHECK_FALSE(take.close());
  CHECK(slurp(p) == "Frames: 12   \nabc\n");
}

TEST_CASE("TakeFile: write, patch, sync, close, and a missing folder says why") {
  const fs::path p = fresh("file_io_take2.bvh");
  platform::TakeFile take;
  REQUIRE(take.create(p, platform::CreateMode::Exclusive));
  CHECK(take.write("0123456789", 10));
  CHECK(take.size() == 10);
  CHECK(take.patch(2, "ab", 2));
  CHECK(take.sync());
  CHECK(take.close());
  CHECK(slurp(p) == "01ab456789");

  platform::TakeFile nowhere;
  CHECK_FALSE(nowhere.create(test::output_dir() / "no-such-folder" / "t.bvh",
                             platform::CreateMode::Exclusive));
  CHECK(nowhere.error().find("No such file or directory") != std::string::npos);

  if (fs::exists("/dev/full")) {
    platform::TakeFile full;
    REQUIRE(full.create("/dev/full", platform::CreateMode::Overwrite) == false);
    CHECK(full.error().find("is no take file") != std::string::npos);
  }
}
