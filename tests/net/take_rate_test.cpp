// A take's Frame Time against a real loopback sender that keeps an exact average rate but
// delivers in bursts (Wi-Fi, Nagle, a relay) or steadily at each usual rate; and a stream
// that arrives in one write, whose rate cannot be measured and is said to be so.
#include <doctest/doctest.h>

#include <asio.hpp>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>
#include <vector>

#include "net_test_support.h"
#include "stream/bvh/bvh_reader.h"
#include "stream/net/recorder.h"
#include "stream/net/stream_server.h"
#include "test_support.h"

using namespace mocap;
using namespace mocap::test;
namespace fs = std::filesystem;

namespace {

struct TakeResult {
  Clip clip;
  TakeStatus status;
};

// `frames` text frames at `hz` on average, written `burst` at a time in one write each,
// on an absolute schedule (a late write is caught up, so the average stays exact); the
// client records them; the take as read back and the recorder's word on it.
TakeResult record_paced(const std::string& name, double hz, int frames, int burst) {
  const fs::path dir = output_dir() / "net" / "take_rate";
  fs::create_directories(dir);
  const fs::path path = dir / (name + ".bvh");
  fs::remove(path);
  const Clip clip = make_synthetic_clip(180, static_cast<std::size_t>(frames), 1.0 / hz);
  std::vector<std::vector<std::uint8_t>> bursts;
  for (int first = 0; first < frames; first += burst) {
    std::vector<std::uint8_t> bytes;
    for (int i = first; i < std::min(first + burst, frames); ++i) {
      const std::vector<std::uint8_t> one =
          encoded(clip.frame(static_cast<std::size_t>(i)), WireFormat::Text);
      bytes.insert(bytes.end(), one.begin(), one.end());
    }
    bursts.push_back(std::move(bytes));
  }
  std::atomic<bool> recording{false};
  RawServer server([&](asio::ip::tcp::socket& s, int) {
    wait_until([&] { return recording.load(); });
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t b = 0; b < bursts.size(); ++b) {
      // A burst leaves when its last frame is due.
      const int last =
          std::min(static_cast<int>((b + 1) * static_cast<std::size_t>(burst)), frames) - 1;
      std::this_thread::sleep_until(start +
                                    std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                        std::chrono::duration<double>(last / hz)));
      write_bytes(s, bursts[b]);
    }
  });
  StreamClient client(client_options(server.port()));
  RecordRequest r;
  r.path = path.string();
  client.start_recording(r);
  recording = true;
  REQUIRE(wait_status(
      client,
      [&](const ClientStatus& s) { return s.total_frames >= static_cast<std::uint64_t>(frames); },
      frames / hz + 30.0));
  client.stop_recording();
  REQUIRE(wait_status(client, [](const ClientStatus& s) {
    return !s.recorder.recording && !s.recorder.finishing && s.recorder.take_count > 0;
  }));
  TakeResult out{read_bvh_file(path.string()), client.status().recorder.takes[0]};
  REQUIRE(out.clip.frame_count == static_cast<std::size_t>(frames));
  return out;
}

}  // namespace

TEST_CASE("take rate: 120 Hz sent in bursts of 3 or 5 is written as 120 Hz within 0.5 %") {
  for (int burst : {3, 5}) {
    const TakeResult t = record_paced("burst" + std::to_string(burst), 120.0, 360, burst);
    INFO("bursts of " << burst << ": Frame Time " << t.clip.frame_time);
    CHECK(std::fabs(t.clip.frame_time * 120.0 - 1.0) < 0.005);
    CHECK(t.status.rate_measured);
    CHECK_FALSE(t.status.rate_changed);
  }
}

TEST_CASE("take rate: steady 60, 90, 96, 100, 120 and 240 Hz are written within 0.5 %") {
  for (double hz : {60.0, 90.0, 96.0, 100.0, 120.0, 240.0}) {
    const TakeResult t = record_paced("steady" + std::to_string(static_cast<int>(hz)), hz,
                                      static_cast<int>(hz * 2), 1);
    INFO(hz << " Hz: Frame Time " << t.clip.frame_time);
    CHECK(std::fabs(t.clip.frame_time * hz - 1.0) < 0.005);
    CHECK(t.status.rate_measured);
  }
}

TEST_CASE("take rate: 200 frames in one write are not measured, and the fallback is written") {
  const TakeResult t = record_paced("one_write", 120.0, 200, 200);
  CHECK_FALSE(t.status.rate_measured);
  const double fallback = RecordRequest{}.fallback_frame_time;
  CHECK(t.clip.frame_time == doctest::Approx(fallback).epsilon(1e-6));
  CHECK(t.clip.frame_time > 0.0);
}
