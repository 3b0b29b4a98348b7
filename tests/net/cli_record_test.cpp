// The two programs end to end: mocap-stream-sim serves a file, mocap-viewer --headless
// --record records it; the recording is read back and compared with the file. Exit codes
// are read from the program's own table (--print-exit-codes), never typed here.
#include <doctest/doctest.h>
#ifndef _WIN32
#include <sys/stat.h>
#endif

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "child_process.h"
#include "net_test_support.h"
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

// The exit code of `name` ("done", "failed", ...) in the program's table; -1 if absent.
int exit_code(const std::string& name) {
  static const std::map<std::string, int> codes = [] {
    std::map<std::string, int> table;
    int rc = -1;
    std::istringstream lines(
        mocap::test::run_command(program("mocap-viewer") + " --print-exit-codes", rc));
    int code = 0;
    for (std::string word; lines >> code >> word;) table[word] = code;
    return table;
  }();
  const auto it = codes.find(name);
  return it == codes.end() ? -1 : it->second;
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
    CHECK(code == exit_code("done"));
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

TEST_CASE("mocap-viewer --headless with nobody sending keeps trying, then fails in one line") {
  if (!have_programs()) return;
  REQUIRE(exit_code("done") == 0);  // the table is there, and 0 is success as a shell sees it
  REQUIRE(exit_code("failed") > 0);
  int code = -1;
  const std::string command = program("mocap-viewer") + " --headless --connect 127.0.0.1:1";
  const std::string out = mocap::test::run_command(command + " --duration 0.6 2>&1", code);
  CAPTURE(out);
  CHECK(code == exit_code("failed"));
  CHECK(out.find("retrying") != std::string::npos);
  CHECK(out.find("received 0 frames") != std::string::npos);
  // The last line, on stderr after the summary on stdout, says why in one line.
  REQUIRE(out.size() > 1);
  const std::size_t last = out.rfind('\n', out.size() - 2);
  CHECK(out.substr(last + 1) == "mocap-viewer: no frame arrived from 127.0.0.1:1\n");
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
  CHECK(code == exit_code("done"));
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
  CHECK(code == exit_code("failed"));
  CHECK(out.find("exists; a take is never overwritten") != std::string::npos);
  CHECK(read_bvh_file(take).frame_count > 10);
  CHECK(head_of_take() == before);
  // With --overwrite it records again; exit 0.
  out = mocap::test::run_command(
      viewer + " --headless --demo --overwrite --record " + take.string() + " --duration 0.5 2>&1",
      code);
  CHECK(code == exit_code("done"));

  // A folder that does not exist: exit 1, said why.
  out = mocap::test::run_command(viewer + " --headless --demo --record " +
                                     (dir / "nope" / "t.bvh").string() + " --duration 0.3 2>&1",
                                 code);
  CHECK(code == exit_code("failed"));
  CHECK(out.find("does not exist") != std::string::npos);

  // Nobody sends: no valid frame, no file, no "recorded" line; exit 1.
  const fs::path none = dir / "none.bvh";
  out = mocap::test::run_command(viewer + " --headless --connect 127.0.0.1:1 --record " +
                                     none.string() + " --duration 0.5 2>&1",
                                 code);
  CHECK(code == exit_code("failed"));
  CHECK(out.find("no valid frame arrived; no file written") != std::string::npos);
  CHECK(out.find("recorded ") == std::string::npos);
  CHECK_FALSE(fs::exists(none));
}

TEST_CASE("mocap-viewer --record onto a FIFO with --overwrite: refused in one line, no hang") {
  MOCAP_POSIX_ONLY("mkfifo");
#ifndef _WIN32
  if (!have_programs()) return;
  const fs::path dir = mocap::test::output_dir() / "net" / "cli_fifo";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path fifo = dir / "take.bvh";
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  // timeout(1), KILL after TERM: a writer blocked in open() would otherwise hang the test
  // (TERM asks for a clean stop, which waits for that writer).
  int code = -1;
  const std::string out = mocap::test::run_command("timeout -k 5 20 " + program("mocap-viewer") +
                                                       " --headless --demo --overwrite --record " +
                                                       fifo.string() + " --duration 0.5 2>&1",
                                                   code);
  CAPTURE(out);
  CHECK(code == 1);
  CHECK(out == "mocap-viewer: recorder: cannot record to " + fifo.string() +
                   ": it is a FIFO, not a regular file\n");
#endif
}

TEST_CASE("mocap-viewer --headless --record: a stream that came in one write says its rate was not measured") {
  if (!have_programs()) return;
  const fs::path dir = mocap::test::output_dir() / "net";
  fs::create_directories(dir);
  const fs::path out_path = dir / "cli_one_write.bvh";
  fs::remove(out_path);
  const Clip clip = make_synthetic_clip(180, 200, 1.0 / 120.0);
  std::vector<std::uint8_t> all;
  for (std::size_t i = 0; i < clip.frame_count; ++i) {
    const std::vector<std::uint8_t> one = mocap::test::encoded(clip.frame(i), WireFormat::Text);
    all.insert(all.end(), one.begin(), one.end());
  }
  // 200 frames in one write, then the connection stays open until the recorder is done.
  mocap::test::RawServer server([&](asio::ip::tcp::socket& s, int) {
    mocap::test::write_bytes(s, all);
    asio::error_code ec;
    char byte;
    s.read_some(asio::buffer(&byte, 1), ec);  // returns when the viewer closes its side
  });
  int code = -1;
  const std::string out = mocap::test::run_command(
      program("mocap-viewer") + " --connect 127.0.0.1:" + std::to_string(server.port()) +
          " --headless --duration 2 --assumed-rate 100 --record " + out_path.string(),
      code);
  CAPTURE(out);
  CHECK(code == exit_code("done"));
  CHECK(out.find("recorded 200 frames") != std::string::npos);
  CHECK(out.find("rate not measured: written as 100 Hz") != std::string::npos);
  const Clip back = read_bvh_file(out_path);
  CHECK(back.frame_count == 200);
  CHECK(back.frame_time == doctest::Approx(0.01).epsilon(1e-6));
}
