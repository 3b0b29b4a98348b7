// The Recorder: lossless (read back bit-identical by the BVH reader), valid after stop,
// recoverable after the process is killed; and recording a live stream through the client.
#include <doctest/doctest.h>
#ifndef _WIN32
#include <sys/wait.h>
#include <unistd.h>
#endif

#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "child_process.h"
#include "net_test_support.h"
#include "stream/bvh/bvh_reader.h"
#include "stream/model/neuron_skeleton.h"
#include "stream/net/recorder.h"
#include "stream/net/stream_server.h"
#include "test_support.h"

using namespace mocap;
using namespace mocap::test;

namespace {

bool same_bits(std::span<const float> a, std::span<const float> b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

std::filesystem::path out_path(const std::string& name) {
  std::filesystem::create_directories(output_dir() / "net");
  return output_dir() / "net" / name;
}

// Awkward floats: shortest round-trip must still give back the same bits.
Clip awkward_clip(std::size_t values, std::size_t frames) {
  Clip clip = make_synthetic_clip(values, frames, 1.0 / 120.0);
  for (std::size_t i = 0; i < clip.values.size(); i += 97) {
    const float specials[] = {1e-38f, -0.0f, 3.4e38f, 1.17549435e-38f, 0.1f, -123456.789f, 1e-45f};
    clip.values[i] = specials[(i / 97) % 7];
  }
  return clip;
}

}  // namespace

TEST_CASE("recorder: 2000 frames, stop, read back: same count, bit-identical values") {
  for (std::size_t values : {180u, 354u}) {
    CAPTURE(values);
    const Clip clip = awkward_clip(values, 2000);
    const auto path = out_path("recorder_" + std::to_string(values) + ".bvh");
    Recorder rec;
    REQUIRE(rec.start(path.string(), clip.skeleton, 0.0));
    const std::int64_t t0 = 1'000'000'000;
    for (std::size_t i = 0; i < clip.frame_count; ++i)
      REQUIRE(rec.append(clip.frame(i), t0 + static_cast<std::int64_t>(i) * 8'333'333));
    CHECK(!rec.append(std::vector<float>(values + 1, 0.0f), t0));  // wrong count
    CHECK(rec.rejected() == 1);
    rec.stop();
    CHECK(!rec.recording());
    const Clip back = read_bvh_file(path);  // strict: the count must be exact
    REQUIRE(back.frame_count == 2000);
    REQUIRE(back.skeleton.values_per_frame == values);
    CHECK(back.frame_time == doctest::Approx(1.0 / 120.0));
    CHECK(same_bits(back.values, clip.values));
    CHECK(back.warnings.empty());
  }
}

TEST_CASE("recorder: the Frames count is patched at every flush, so the file is always valid") {
  const Clip clip = make_synthetic_clip(180, 300, 1.0 / 60.0);
  const auto path = out_path("recorder_flush.bvh");
  Recorder rec;
  REQUIRE(rec.start(path.string(), clip.skeleton, 1.0 / 60.0));
  for (std::size_t i = 0; i < 100; ++i) rec.append(clip.frame(i), 0);
  REQUIRE(rec.flush());
  // Copy the file as a killed process would leave it: no stop(), no final patch.
  const Clip mid = read_bvh_file(path);
  CHECK(mid.frame_count == 100);
  CHECK(same_bits(mid.values, std::span(clip.values).first(100 * 180)));
  for (std::size_t i = 100; i < 300; ++i) rec.append(clip.frame(i), 0);
  rec.stop();
  CHECK(read_bvh_file(path).frame_count == 300);
}

TEST_CASE("recorder: a killed process leaves every frame up to the last flush recoverable") {
#ifdef _WIN32
  MOCAP_POSIX_ONLY("fork and SIGKILL");
#else
  const Clip clip = awkward_clip(354, 1200);
  const auto path = out_path("recorder_killed.bvh");
  int pipe_fd[2];
  REQUIRE(::pipe(pipe_fd) == 0);
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    ::close(pipe_fd[0]);
    Recorder::Options ro;
    ro.flush_bytes = 64 << 20;  // only the once-a-second flush
    Recorder rec(ro);
    if (!rec.start(path.string(), clip.skeleton, 0.0)) ::_exit(3);
    // 120 Hz time stamps: the recorder flushes once a (stream) second.
    for (std::size_t i = 0; i < 1000; ++i)
      rec.append(clip.frame(i), 1'000'000'000 + static_cast<std::int64_t>(i) * 8'333'333);
    const std::uint64_t flushed = rec.frames_flushed();
    [[maybe_unused]] auto n = ::write(pipe_fd[1], &flushed, sizeof flushed);
    ::raise(SIGKILL);  // no stop(), no destructor
    ::_exit(4);
  }
  ::close(pipe_fd[1]);
  std::uint64_t flushed = 0;
  REQUIRE(::read(pipe_fd[0], &flushed, sizeof flushed) == static_cast<ssize_t>(sizeof flushed));
  ::close(pipe_fd[0]);
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  REQUIRE(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGKILL);
  CHECK(flushed >= 960);  // 8 flushes in 8.3 s of stream time
  CHECK(flushed < 1000);  // and the tail was still buffered
  BvhReadOptions recover;
  recover.recover = true;
  const Clip back = read_bvh_file(path, recover);
  CHECK(back.frame_count >= flushed);
  REQUIRE(back.frame_count <= 1000);
  CHECK(same_bits(back.values, std::span(clip.values).first(back.frame_count * 354)));
  // The count patched at the last flush is right, so even a strict reader accepts it.
  CHECK(read_bvh_file(path).frame_count == flushed);
#endif
}

TEST_CASE("recording a live stream through the client: every frame, the stream's header") {
  for (WireFormat format : {WireFormat::BinaryCurrent, WireFormat::Text}) {
    CAPTURE(to_string(format));
    const Clip clip = awkward_clip(354, 2000);
    ServerOptions so;
    so.port = 0;
    so.format = format;
    so.unpaced = true;
    so.wait_for_client = true;
    so.reference = true;  // 360 values on the wire
    StreamServer server(clip, so);
    const auto path =
        out_path(std::string("client_record_") + std::string(to_string(format)) + ".bvh");
    StreamClient::Options o = client_options(0);
    o.connect_on_start = false;
    StreamClient client(o);
    RecordRequest r;
    r.path = path.string();
    client.start_recording(r);
    REQUIRE(
        wait_status(client, [](const ClientStatus& s) { return s.recorder.waiting_for_layout; }));
    server.start();
    ClientConfig c;
    c.port = server.port();
    client.connect(c);
    REQUIRE(server.wait_done(30.0));
    REQUIRE(wait_status(
        client, [](const ClientStatus& s) { return s.recorder.frames_written == 2000; }, 30.0));
    client.stop_recording();
    REQUIRE(wait_status(client, [](const ClientStatus& s) {
      return !s.recorder.recording && !s.recorder.waiting_for_layout;
    }));
    const Clip back = read_bvh_file(path);
    REQUIRE(back.frame_count == 2000);
    REQUIRE(back.skeleton.values_per_frame == 360);
    const auto match = recognize_neuron(back.skeleton);
    REQUIRE(match.has_value());
    CHECK(match->layout.reference);
    CHECK(match->layout.displacement);
    std::size_t bad = 0;
    for (std::size_t i = 0; i < 2000; ++i)
      if (!same_bits(back.frame(i).subspan(6), clip.frame(i))) ++bad;
    CHECK(bad == 0);
    CHECK(back.frame_time > 0.0);
  }
}

TEST_CASE("recording a count with no header is refused with a reason") {
  const Clip clip = make_synthetic_clip(100, 20, 1.0 / 120.0);
  ServerOptions so;
  so.port = 0;
  so.loop = true;
  so.rate_hz = 1000;
  StreamServer server(clip, so);
  server.start();
  StreamClient::Options o = client_options(server.port());
  o.config.expected_values = 100;
  StreamClient client(o);
  RecordRequest r;
  r.path = out_path("refused.bvh").string();
  client.start_recording(r);
  REQUIRE(wait_status(client, [](const ClientStatus& s) { return s.recorder.error[0] != '\0'; }));
  CHECK(std::string(client.status().recorder.error.data()).find("100 values") != std::string::npos);
  // With the loaded header it records.
  RecordRequest g;
  g.path = out_path("generic.bvh").string();
  g.generic_header = clip.skeleton;
  client.start_recording(g);
  REQUIRE(
      wait_status(client, [](const ClientStatus& s) { return s.recorder.frames_written >= 20; }));
  client.stop_recording();
  REQUIRE(wait_status(client, [](const ClientStatus& s) {
    return !s.recorder.recording && !s.recorder.waiting_for_layout;
  }));
  const std::uint64_t written = client.status().recorder.frames_written;
  const Clip back = read_bvh_file(g.path);
  CHECK(back.frame_count == written);
  CHECK(back.skeleton.values_per_frame == 100);
}

TEST_CASE("recording to a full disk or a missing folder fails with a reason - the stream goes on") {
  const Clip clip = make_synthetic_clip(180, 20, 1.0 / 120.0);
  ServerOptions so;
  so.port = 0;
  so.loop = true;
  so.rate_hz = 1000;
  StreamServer server(clip, so);
  server.start();
  StreamClient client(client_options(server.port()));
  for (const char* path : {"/dev/full", "/nonexistent-folder/x.bvh"}) {
    CAPTURE(path);
    RecordRequest r;
    r.path = path;
    client.start_recording(r);
    // (The snapshot may still show the previous path's error for a moment.)
    REQUIRE(wait_status(client, [&](const ClientStatus& s) {
      return std::string(s.recorder.error.data()).find(path) != std::string::npos;
    }));
    const ClientStatus s = client.status();
    CHECK(!s.recorder.recording);
    MESSAGE(std::string(s.recorder.error.data()));
    const std::uint64_t frames = s.total_frames;
    CHECK(wait_status(client, [&](const ClientStatus& t) { return t.total_frames > frames + 10; }));
    client.stop_recording();
  }
  // A direct Recorder on /dev/full: the header write already fails.
  Recorder rec;
  CHECK(!rec.start("/dev/full", clip.skeleton, 0.0));
  CHECK(rec.error().find("No space") != std::string::npos);
}
