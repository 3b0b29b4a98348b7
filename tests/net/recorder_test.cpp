// The Recorder and its writer thread: every avatar its own take, exact values (binary
// bit-exact, text with the sender's decimals), never an overwrite, a layout change as a
// new part, a slow disk that stalls nothing, a killed process that leaves takes at the
// stream's rate; all through real loopback sockets and real files.
#include <doctest/doctest.h>
#ifndef _WIN32
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#endif

#include <asio.hpp>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <future>
#include <sstream>
#include <thread>

#include "child_process.h"
#include "net_test_support.h"
#include "stream/bvh/bvh_reader.h"
#include "stream/bvh/bvh_writer.h"
#include "stream/model/neuron_skeleton.h"
#include "stream/net/recorder.h"
#include "stream/net/stream_server.h"
#include "test_support.h"

using namespace mocap;
using namespace mocap::test;
namespace fs = std::filesystem;

namespace {

bool same_bits(std::span<const float> a, std::span<const float> b) {
  // memcmp must not get the null data() of an empty span.
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0);
}

// A fresh folder of its own for each test: no earlier take is in the way.
fs::path out_dir(const std::string& name) {
  const fs::path d = output_dir() / "net" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The motion lines of a take, as text.
std::vector<std::string> motion_lines(const fs::path& p) {
  std::istringstream in(slurp(p));
  std::vector<std::string> lines;
  std::string line;
  bool motion = false;
  while (std::getline(in, line)) {
    if (motion) lines.push_back(line);
    if (line.rfind("Frame Time:", 0) == 0) motion = true;
  }
  return lines;
}

bool wait_closed(StreamClient& client, double seconds = 30.0) {
  return wait_status(
      client,
      [](const ClientStatus& s) {
        return !s.recorder.recording && !s.recorder.finishing && s.recorder.take_count > 0;
      },
      seconds);
}

}  // namespace

TEST_CASE("take_path names avatars and parts after the first take") {
  CHECK(take_path("d/take.bvh", 0, 1) == "d/take.bvh");
  CHECK(take_path("d/take.bvh", 3, 1) == "d/take.avatar3.bvh");
  CHECK(take_path("d/take.bvh", 0, 2) == "d/take.part2.bvh");
  CHECK(take_path("d/take.bvh", 1, 3) == "d/take.avatar1.part3.bvh");
  CHECK(take_path("take", 2, 1) == "take.avatar2.bvh");
}

TEST_CASE("several avatars, binary and text: each its own take, exact frame for frame") {
  for (WireFormat format : {WireFormat::BinaryCurrent, WireFormat::Text}) {
    CAPTURE(to_string(format));
    const fs::path dir = out_dir(std::string("avatars_") + std::string(to_string(format)));
    const Clip clip = make_synthetic_clip(180, 600, 1.0 / 120.0);
    ServerOptions so;
    so.port = 0;
    so.format = format;
    so.unpaced = true;
    so.wait_for_client = true;
    so.avatars = 3;
    StreamServer server(clip, so);
    server.start();
    StreamClient::Options o = client_options(server.port());
    o.connect_on_start = false;  // recording before the first frame
    StreamClient client(o);
    RecordRequest r;
    r.path = (dir / "take.bvh").string();
    client.start_recording(r);
    REQUIRE(
        wait_status(client, [](const ClientStatus& s) { return s.recorder.waiting_for_layout; }));
    client.connect(o.config);
    REQUIRE(server.wait_done(30.0));
    REQUIRE(wait_status(
        client, [](const ClientStatus& s) { return s.recorder.frames_written == 1800; }, 30.0));
    client.stop_recording();
    REQUIRE(wait_closed(client));
    const RecorderStatus rs = client.status().recorder;
    REQUIRE(rs.take_count == 3);
    for (std::uint32_t a = 0; a < 3; ++a) {
      CAPTURE(a);
      const TakeStatus& t = rs.takes[a];
      CHECK(t.ok());
      CHECK(t.frames_on_disk == 600);
      const Clip back = read_bvh_file(take_path(r.path, a, 1));
      REQUIRE(back.frame_count == 600);
      const std::size_t shift = 600 * a / 3;
      std::size_t bad = 0;
      for (std::size_t i = 0; i < 600; ++i)
        if (!same_bits(back.frame(i), clip.frame((i + shift) % 600))) ++bad;
      CHECK(bad == 0);
    }
  }
}

TEST_CASE("text values are recorded with the sender's own decimals") {
  const fs::path dir = out_dir("decimals");
  asio::io_context io;
  asio::ip::tcp::acceptor acceptor(io, {asio::ip::make_address("127.0.0.1"), 0});
  StreamClient client(client_options(acceptor.local_endpoint().port()));
  RecordRequest r;
  r.path = (dir / "take.bvh").string();
  client.start_recording(r);
  asio::ip::tcp::socket sender(io);
  acceptor.accept(sender);
  // 6-decimal values that float32 cannot hold (66.801407 -> 66.80141 as a float).
  std::vector<std::string> sent;
  for (int f = 0; f < 50; ++f) {
    std::string values;
    for (int i = 0; i < 180; ++i) {
      char v[32];
      std::snprintf(v, sizeof v, "%.6f", 66.801407 + f * 0.000013 - i * 1.000001);
      if (i) values += ' ';
      values += v;
    }
    sent.push_back(values);
    write_text(sender, "0 Avatar00 " + values + " ||\n");
  }
  REQUIRE(
      wait_status(client, [](const ClientStatus& s) { return s.recorder.frames_written == 50; }));
  client.stop_recording();
  REQUIRE(wait_closed(client));
  const std::vector<std::string> lines = motion_lines(r.path);
  REQUIRE(lines.size() == 50);
  for (std::size_t f = 0; f < 50; ++f) CHECK(lines[f] == sent[f]);
  CHECK(lines[0].rfind("66.801407 65.801406 ", 0) == 0);
}

TEST_CASE("an existing take is never overwritten without overwrite") {
  const fs::path dir = out_dir("overwrite");
  const fs::path path = dir / "take.bvh";
  { std::ofstream(path, std::ios::binary) << "the first take\n"; }
  RecordRequest r;
  r.path = path.string();
  Recorder rec;
  CHECK_FALSE(rec.start(r));
  CHECK(rec.error().find("exists; a take is never overwritten") != std::string::npos);
  CHECK(slurp(path) == "the first take\n");
  RecordRequest nowhere;
  nowhere.path = (dir / "no-such-folder" / "t.bvh").string();
  CHECK_FALSE(rec.start(nowhere));
  CHECK(rec.error().find("does not exist") != std::string::npos);

  // An avatar's file in the way is refused before anything is received or created.
  { std::ofstream(dir / "other.avatar1.bvh", std::ios::binary) << "keep me\n"; }
  RecordRequest o;
  o.path = (dir / "other.bvh").string();
  CHECK_FALSE(rec.start(o));
  CHECK(rec.error().find("other.avatar1.bvh exists") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "other.bvh"));
  CHECK(slurp(dir / "other.avatar1.bvh") == "keep me\n");
  const std::vector<float> v(180, 1.0f);

  r.overwrite = true;
  REQUIRE(rec.start(r));
  rec.append(0, v, 1'000'000'000);
  rec.stop();
  rec.wait();
  CHECK(rec.take_status(0).ok());
  CHECK(read_bvh_file(path).frame_count == 1);
}

TEST_CASE("a FIFO in a take's place is refused at once, even with overwrite") {
  MOCAP_POSIX_ONLY("mkfifo");
#ifndef _WIN32
  const fs::path dir = out_dir("fifo");
  const fs::path fifo = dir / "take.bvh";
  REQUIRE(mkfifo(fifo.c_str(), 0600) == 0);
  const std::string want =
      "recorder: cannot record to " + fifo.string() + ": it is a FIFO, not a regular file";
  RecordRequest r;
  r.path = fifo.string();
  r.overwrite = true;
  Recorder rec;
  CHECK_FALSE(rec.start(r));
  CHECK(rec.error() == want);
  r.overwrite = false;
  CHECK(Recorder::refusal(r) == want);
  RecordRequest folder;
  folder.path = dir.string();
  folder.overwrite = true;
  CHECK(Recorder::refusal(folder).find(": it is a folder, not a regular file") !=
        std::string::npos);

  // An avatar's file that is a FIFO is refused when that avatar's first frame comes; the
  // other avatar's take is written, and stopping returns (no writer waits in open()).
  const fs::path avatar_fifo = dir / "other.avatar1.bvh";
  REQUIRE(mkfifo(avatar_fifo.c_str(), 0600) == 0);
  RecordRequest o;
  o.path = (dir / "other.bvh").string();
  o.overwrite = true;
  REQUIRE(rec.start(o));
  const std::vector<float> v(180, 1.0f);
  rec.append(0, v, 1'000'000'000);
  rec.append(1, v, 1'000'000'000);
  auto stopped = std::async(std::launch::async, [&] {
    rec.stop();
    rec.wait();
  });
  const bool returned = stopped.wait_for(std::chrono::seconds(10)) == std::future_status::ready;
  CHECK_MESSAGE(returned, "the writer thread is blocked in open() on the FIFO");
  if (!returned) {  // a reader lets that open() return, so the test ends (failed)
    const int reader = ::open(avatar_fifo.c_str(), O_RDONLY | O_NONBLOCK);
    stopped.wait();
    if (reader >= 0) ::close(reader);
  }
  CHECK(rec.take_count() == 1);
  CHECK(rec.error() == "recorder: cannot record to " + (dir / "other.avatar1.bvh").string() +
                           ": it is a FIFO, not a regular file");
  CHECK(read_bvh_file(dir / "other.bvh").frame_count == 1);
#endif
}

TEST_CASE("a layout change mid-take closes the take and opens take.part2.bvh") {
  const fs::path dir = out_dir("layout");
  RecordRequest r;
  r.path = (dir / "take.bvh").string();
  Recorder rec;
  REQUIRE(rec.start(r));
  const Clip a = make_synthetic_clip(180, 30, 1.0 / 120.0);
  const Clip b = make_synthetic_clip(354, 20, 1.0 / 120.0);
  std::int64_t t = 1'000'000'000;
  for (std::size_t i = 0; i < 30; ++i) rec.append(0, a.frame(i), t += 8'333'333);
  for (std::size_t i = 0; i < 20; ++i) rec.append(0, b.frame(i), t += 8'333'333);
  rec.append(0, std::vector<float>(100, 0.0f), t += 8'333'333);  // no header: rejected
  rec.stop();
  rec.wait();
  CHECK(rec.rejected() == 1);
  CHECK(rec.error().find("no BVH header for 100 values") != std::string::npos);
  REQUIRE(rec.take_count() == 2);
  CHECK(rec.take_status(0).ok());
  CHECK(rec.take_status(1).ok());
  CHECK(rec.take_status(1).part == 2);
  const Clip back_a = read_bvh_file(r.path);
  const Clip back_b = read_bvh_file(dir / "take.part2.bvh");
  CHECK(same_bits(back_a.values, a.values));
  CHECK(same_bits(back_b.values, b.values));
  CHECK(back_b.skeleton.values_per_frame == 354);
  CHECK(back_a.frame_time == doctest::Approx(1.0 / 120.0));
}

TEST_CASE("a slow disk stalls neither socket reads nor the render hand-off, nothing is lost") {
  const fs::path dir = out_dir("slow_writer");
  const Clip clip = make_synthetic_clip(354, 240, 1.0 / 120.0);
  ServerOptions so;
  so.port = 0;
  so.format = WireFormat::BinaryCurrent;
  so.rate_hz = 120;
  so.wait_for_client = true;
  so.avatars = 2;
  so.frames = 360;  // 3 s
  so.loop = true;
  StreamServer server(clip, so);
  server.start();
  StreamClient::Options o = client_options(server.port());
  o.recorder.flush_interval_s = 0.1;
  o.recorder.writer.block_bytes = 8192;        // a block every 2 frames
  o.recorder.writer.delay_per_block_s = 0.05;  // and 50 ms a block: far slower than 120 Hz
  o.connect_on_start = false;                  // recording before the first frame
  StreamClient client(o);
  RecordRequest r;
  r.path = (dir / "take.bvh").string();
  client.start_recording(r);
  REQUIRE(wait_status(client, [](const ClientStatus& s) { return s.recorder.waiting_for_layout; }));
  client.connect(o.config);
  // The render thread's view: new frames keep coming at the stream's pace.
  std::size_t taken = 0;
  const auto start = std::chrono::steady_clock::now();
  std::uint64_t max_queued = 0;
  while (std::chrono::steady_clock::now() - start < std::chrono::seconds(6) &&
         client.status().total_frames < 720) {
    taken += client.take_frame(0);
    max_queued = std::max(max_queued, client.status().recorder.queued_bytes);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  const ClientStatus during = client.status();
  CHECK(during.total_frames == 720);  // every frame read off the socket on time
  CHECK(taken > 100);                 // and handed to the renderer (polled every 2 ms)
  CHECK(max_queued > 100000);         // while the writer fell behind
  CHECK(during.recorder.frames_flushed < during.recorder.frames_written);
  MESSAGE("frames taken " << taken << ", most queued " << max_queued << " bytes, on disk "
                          << during.recorder.frames_flushed << " of "
                          << during.recorder.frames_written);
  client.stop_recording();
  REQUIRE(wait_closed(client, 120.0));
  const RecorderStatus rs = client.status().recorder;
  REQUIRE(rs.take_count == 2);
  CHECK(rs.takes[0].ok());
  CHECK(rs.takes[1].ok());
  CHECK(read_bvh_file(r.path).frame_count == 360);
}

TEST_CASE("a full write queue refuses frames and counts them") {
  const fs::path dir = out_dir("overflow");
  Recorder::Options ro;
  ro.writer.block_bytes = 4096;
  ro.writer.queue_bytes = 4 * 4096;
  ro.writer.delay_per_block_s = 0.2;
  Recorder rec(ro);
  RecordRequest r;
  r.path = (dir / "take.bvh").string();
  REQUIRE(rec.start(r));
  const Clip clip = make_synthetic_clip(180, 200, 1.0 / 120.0);
  for (std::size_t i = 0; i < 200; ++i) rec.append(0, clip.frame(i), 0);
  const TakeStatus t = rec.take_status(0);
  CHECK(t.overflow > 0);
  CHECK(t.frames + t.overflow == 200);
  rec.stop();
  rec.wait();
  CHECK_FALSE(rec.take_status(0).ok());
  CHECK(read_bvh_file(r.path).frame_count == t.frames);
}

TEST_CASE("the default write queue holds 60 s of 8 avatars at 120 Hz") {
  const Clip clip = make_synthetic_clip(360, 1, 1.0 / 120.0);
  std::string line;
  append_motion_line(clip.frame(0), line);
  const TakeWriter::Options w;
  CHECK(w.queue_bytes >= std::uint64_t{60} * 8 * 120 * line.size());
  MESSAGE("a 360-value line is " << line.size() << " bytes; the queue holds "
                                 << w.queue_bytes / (8 * 120 * line.size()) << " s of 8 avatars");
}

TEST_CASE("a 120 Hz take killed with SIGKILL reads back at the stream's rate") {
#ifdef _WIN32
  MOCAP_POSIX_ONLY("fork and SIGKILL");
#else
  const fs::path dir = out_dir("killed");
  const Clip clip = make_synthetic_clip(180, 1200, 1.0 / 120.0);
  const std::string path = (dir / "take.bvh").string();
  const pid_t child = ::fork();  // sender and recorder both in the child, which is killed
  REQUIRE(child >= 0);
  if (child == 0) {
    ServerOptions so;
    so.port = 0;
    so.format = WireFormat::BinaryCurrent;
    so.rate_hz = 120;
    so.loop = true;
    StreamServer server(clip, so);
    server.start();
    StreamClient client(client_options(server.port()));
    RecordRequest r;
    r.path = path;
    client.start_recording(r);
    std::this_thread::sleep_for(std::chrono::seconds(60));
    ::_exit(4);
  }
  // Killed once at least 150 frames are on disk, not after a fixed time: a loaded machine or
  // a sanitizer build takes longer to get there.
  BvhReadOptions recover;
  recover.recover = true;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(50);
  std::size_t on_disk = 0;
  while (on_disk < 150 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    try {
      on_disk = read_bvh_file(path, recover).frame_count;
    } catch (const std::exception&) {
      on_disk = 0;  // not created yet, or its header not written yet
    }
  }
  ::kill(child, SIGKILL);
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  REQUIRE(WIFSIGNALED(status));
  const Clip back = read_bvh_file(path, recover);
  MESSAGE("after SIGKILL: " << back.frame_count << " frames, frame time " << back.frame_time);
  REQUIRE(back.frame_count >= 120);
  CHECK(std::fabs(back.frame_time * 120.0 - 1.0) < 0.02);
  // The frames are the sender's, in order, from wherever the take began.
  std::size_t start = 0;
  while (start < 1200 && !same_bits(back.frame(0), clip.frame(start))) ++start;
  REQUIRE(start < 1200);
  std::size_t bad = 0;
  for (std::size_t i = 0; i < back.frame_count; ++i)
    if (!same_bits(back.frame(i), clip.frame((start + i) % 1200))) ++bad;
  CHECK(bad == 0);
#endif
}
