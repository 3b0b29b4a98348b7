// The two programs end to end: mocap-stream-sim serves a file, mocap-viewer --headless
// --record records it; the recording is read back and compared with the file.
#include <doctest/doctest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "child_process.h"
#include "stream/bvh/bvh_reader.h"
#include "stream/bvh/bvh_writer.h"
#include "stream/net/stream_server.h"
#include "test_support.h"

using namespace mocap;
namespace fs = std::filesystem;

namespace {

fs::path app_dir() {
  return mocap::test::output_dir().parent_path().parent_path() / "app";
}

std::string program(const char* name) {
  return mocap::test::program_path(app_dir(), name).string();
}

bool have_programs() {
  if (fs::exists(program("mocap-stream-sim")) && fs::exists(program("mocap-viewer"))) return true;
  MESSAGE("SKIPPED: mocap-stream-sim / mocap-viewer not built in " << app_dir().string());
  return false;
}

}  // namespace

TEST_CASE("mocap-stream-sim -> mocap-viewer --headless --record: every frame of the file") {
  if (!have_programs()) return;
  const fs::path dir = mocap::test::output_dir() / "net";
  fs::create_directories(dir);
  const fs::path clip_path = dir / "cli_clip.bvh", out_path = dir / "cli_record.bvh";
  const Clip clip = make_synthetic_clip(354, 400, 1.0 / 120.0);
  write_bvh_file(clip, clip_path);

  for (const char* format : {"binary", "text", "binary-old"}) {
    CAPTURE(format);
    fs::remove(out_path);
    const std::string sim = program("mocap-stream-sim") + " " + clip_path.string() +
                            " --port 0 --rate 1000 --wait --format " + format;
    FILE* sim_out = mocap::test::open_command(sim);
    REQUIRE(sim_out != nullptr);
    unsigned port = 0;
    char line[512];
    while (port == 0 && std::fgets(line, sizeof line, sim_out))
      if (std::sscanf(line, "port %u", &port) == 1) break;
    REQUIRE(port != 0);

    int code = -1;
    const std::string out = mocap::test::run_command(
        program("mocap-viewer") + " --headless --connect 127.0.0.1:" + std::to_string(port) +
            " --record " + out_path.string() + " --duration " +
            (mocap::test::kSanitized ? "6" : "1.5") + " 2>&1",  // a sanitized viewer reads slower
        code);
    CAPTURE(out);
    CHECK(code == 0);
    CHECK(out.find("recorded 400 frames") != std::string::npos);
    CHECK(out.find("bad frames: 0") != std::string::npos);
    std::string sim_log;
    while (std::fgets(line, sizeof line, sim_out)) sim_log += line;
    // The sim exits by itself once every frame is sent.
    CHECK(mocap::test::close_command(sim_out) == 0);
    CAPTURE(sim_log);
    CHECK(sim_log.find("connected (1 connected)") != std::string::npos);
    CHECK(sim_log.find("sent 400 frames") != std::string::npos);

    const Clip back = read_bvh_file(out_path);
    REQUIRE(back.frame_count == 400);
    REQUIRE(back.values.size() == clip.values.size());
    CHECK(std::memcmp(back.values.data(), clip.values.data(), clip.values.size() * sizeof(float)) ==
          0);
  }
}

TEST_CASE("mocap-viewer --headless with nobody sending keeps trying and exits 0") {
  if (!have_programs()) return;
  int code = -1;
  const std::string out = mocap::test::run_command(
      program("mocap-viewer") + " --headless --connect 127.0.0.1:1 --duration 0.6 2>&1", code);
  CAPTURE(out);
  CHECK(code == 0);
  CHECK(out.find("retrying") != std::string::npos);
  CHECK(out.find("received 0 frames") != std::string::npos);
}

TEST_CASE("mocap-viewer --headless --record: honest exit codes and one line per take") {
  if (!have_programs()) return;
  const fs::path dir = mocap::test::output_dir() / "net" / "cli_exit";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string viewer = program("mocap-viewer");
  int code = -1;

  // Three avatars: three takes, each named in the summary; exit 0.
  const fs::path take = dir / "take.bvh";
  std::string out =
      mocap::test::run_command(viewer + " --headless --demo --demo-avatars 3 --record " +
                                   take.string() + " --duration 1.5 2>&1",
                               code);
  CAPTURE(out);
  CHECK(code == 0);
  std::size_t recorded = 0;
  for (const char* name : {"take.bvh", "take.avatar1.bvh", "take.avatar2.bvh"}) {
    CAPTURE(name);
    CHECK(out.find(std::string(" frames to ") + (dir / name).string()) != std::string::npos);
    recorded += read_bvh_file(dir / name).frame_count;
    CHECK(read_bvh_file(dir / name).frame_count > 10);
  }
  // "received" counts the frames of the take: none after it stopped (the demo sender goes
  // on sending while the writer closes the takes).
  unsigned long long received = 0;
  const auto at = out.find("received ");
  REQUIRE(at != std::string::npos);
  REQUIRE(std::sscanf(out.c_str() + at, "received %llu frames", &received) == 1);
  CHECK(received == recorded);
  const auto head_of_take = [&] {
    std::ifstream in(take, std::ios::binary);
    std::string s(4096, '\0');
    in.read(s.data(), static_cast<std::streamsize>(s.size()));
    s.resize(static_cast<std::size_t>(in.gcount()));
    return s;
  };
  const std::string before = head_of_take();

  // The same name again: refused before connecting, the take untouched; exit 1.
  out = mocap::test::run_command(
      viewer + " --headless --demo --record " + take.string() + " --duration 0.5 2>&1", code);
  CHECK(code == 1);
  CHECK(out.find("exists; a take is never overwritten") != std::string::npos);
  CHECK(read_bvh_file(take).frame_count > 10);
  CHECK(head_of_take() == before);
  // With --overwrite it records again; exit 0.
  out = mocap::test::run_command(
      viewer + " --headless --demo --overwrite --record " + take.string() + " --duration 0.5 2>&1",
      code);
  CHECK(code == 0);

  // A folder that does not exist: exit 1, said why.
  out = mocap::test::run_command(viewer + " --headless --demo --record " +
                                     (dir / "nope" / "t.bvh").string() + " --duration 0.3 2>&1",
                                 code);
  CHECK(code == 1);
  CHECK(out.find("does not exist") != std::string::npos);

  // Nobody sends: no valid frame, no file, no "recorded" line; exit 1.
  const fs::path none = dir / "none.bvh";
  out = mocap::test::run_command(viewer + " --headless --connect 127.0.0.1:1 --record " +
                                     none.string() + " --duration 0.5 2>&1",
                                 code);
  CHECK(code == 1);
  CHECK(out.find("no valid frame arrived; no file written") != std::string::npos);
  CHECK(out.find("recorded ") == std::string::npos);
  CHECK_FALSE(fs::exists(none));
}
