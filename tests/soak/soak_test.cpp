// The soak: the emulator streams the demo clip at 1000 Hz over loopback TCP to a
// StreamClient that records it, while a 60 Hz consumer thread plays the render loop, for
// MOCAP_SOAK_SECONDS (default 60; the long run is 600). Afterwards: every frame sent was
// recorded (and reads back bit-identical), no decoder error, and resident memory stayed
// flat after a 10 s warm-up (growth < 1 MiB). MOCAP_SOAK_FORMAT=binary streams binary.
#include <doctest/doctest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "assets/embedded_assets.h"
#include "stream/bvh/bvh_reader.h"
#include "stream/model/pose.h"
#include "stream/net/stream_client.h"
#include "stream/net/stream_server.h"
#include "support/proc_status.h"
#include "test_support.h"

using namespace mocap;
using mocap::test::vm_rss_kb;

namespace {

double env_seconds(const char* name, double fallback) {
  const char* v = std::getenv(name);
  if (!v || !*v) return fallback;
  const double s = std::strtod(v, nullptr);
  return s > 0 ? s : fallback;
}

template <class Pred>
bool wait_for(Pred pred, double seconds) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!pred()) {
    if (std::chrono::steady_clock::now() > end) return pred();
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

}  // namespace

TEST_CASE("1000 Hz for MOCAP_SOAK_SECONDS: no frame lost, no error, flat memory") {
  const double seconds = env_seconds("MOCAP_SOAK_SECONDS", 60.0);
  const double warmup_s = std::min(10.0, seconds / 3.0);
  const char* fmt_env = std::getenv("MOCAP_SOAK_FORMAT");
  const bool binary = fmt_env && std::string(fmt_env) == "binary";
  const Clip clip = read_bvh(assets::source("demo.bvh"), "demo.bvh");
  REQUIRE(clip.frame_count > 0);
  const std::uint64_t total = static_cast<std::uint64_t>(seconds * 1000.0);

  std::filesystem::create_directories(test::output_dir() / "soak");
  const auto path = test::output_dir() / "soak" / "soak.bvh";

  ServerOptions so;
  so.port = 0;
  so.rate_hz = 1000.0;
  so.format = binary ? WireFormat::BinaryCurrent : WireFormat::Text;
  so.loop = true;
  so.frames = total;
  so.wait_for_client = true;
  StreamServer server(clip, so);
  server.start();

  StreamClient::Options co;
  co.config.port = server.port();
  co.connect_on_start = false;
  co.backoff_initial_s = 0.05;
  co.backoff_max_s = 0.2;
  StreamClient client(co);
  RecordRequest rr;
  rr.path = path.string();
  rr.overwrite = true;  // the test's own file from an earlier run
  rr.frame_time = 0.001;
  client.start_recording(rr);
  client.connect(co.config);

  // The render loop: take the newest frame, read the status, run FK, at 60 Hz.
  std::atomic<bool> stop{false};
  std::atomic<std::uint64_t> consumer_frames{0}, consumer_loops{0};
  std::atomic<double> worst_period_ms{0.0};
  std::atomic<bool> consumer_errors{false};
  std::thread consumer([&] {
    Pose pose(clip.skeleton);
    auto next = std::chrono::steady_clock::now();
    auto prev = next;
    while (!stop.load()) {
      if (client.take_frame(0)) {
        const Frame& f = client.frame(0);
        if (f.value_count == clip.skeleton.values_per_frame)
          evaluate_pose(clip.skeleton, f.view(), pose);
        consumer_frames.fetch_add(1);
      }
      const ClientStatus& seen = client.status();
      if (seen.decoder.errors_total() != 0) consumer_errors.store(true);
      const auto now = std::chrono::steady_clock::now();
      const double period = std::chrono::duration<double, std::milli>(now - prev).count();
      if (consumer_loops.fetch_add(1) > 60 && period > worst_period_ms.load())
        worst_period_ms.store(period);
      prev = now;
      next += std::chrono::microseconds(16667);
      std::this_thread::sleep_until(next);
    }
  });

  // Resident memory once a second.
  std::vector<long> rss;
  rss.reserve(static_cast<std::size_t>(seconds) + 64);
  const auto t0 = std::chrono::steady_clock::now();
  bool done = false;
  while (!done) {
    done = server.wait_done(1.0);
    rss.push_back(vm_rss_kb());
    if (std::chrono::steady_clock::now() - t0 > std::chrono::duration<double>(seconds * 2 + 60))
      break;  // the server never finished: the checks below fail
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  CHECK(done);
  REQUIRE(wait_for([&] { return server.clients() == 0; }, 10.0));
  stop = true;
  consumer.join();
  client.release_consumer();  // the render loop is gone: this thread reads the status now

  // The client has seen the close; every frame has passed the recorder.
  ClientStatus st{};
  REQUIRE(wait_for(
      [&] {
        st = client.status();
        return st.total_frames >= total && st.state != ConnectionState::Connected;
      },
      10.0));
  const std::uint64_t recorded = st.recorder.frames_written;
  client.stop_recording();
  REQUIRE(wait_for(
      [&] { return !client.status().recorder.recording && !client.status().recorder.finishing; },
      10.0));

  const std::size_t warm_index = std::min(rss.size() - 1, static_cast<std::size_t>(warmup_s));
  const long warm_kb = rss[warm_index];
  long peak_after_kb = warm_kb, min_after_kb = warm_kb;
  for (std::size_t i = warm_index; i < rss.size(); ++i) {
    peak_after_kb = std::max(peak_after_kb, rss[i]);
    min_after_kb = std::min(min_after_kb, rss[i]);
  }
  const long growth_kb = peak_after_kb - warm_kb;

  const Clip back = read_bvh_file(path);
  const std::size_t n = clip.skeleton.values_per_frame;
  std::size_t compared = 0, mismatched = 0;
  if (back.frame_count == total && back.skeleton.values_per_frame == n) {
    for (std::uint64_t k = 0; k < total; k += 997) {
      const auto want = clip.frame(static_cast<std::size_t>(k % clip.frame_count));
      const auto got = back.frame(static_cast<std::size_t>(k));
      ++compared;
      if (std::memcmp(want.data(), got.data(), n * sizeof(float)) != 0) ++mismatched;
    }
    const auto want = clip.frame(static_cast<std::size_t>((total - 1) % clip.frame_count));
    const auto got = back.frame(static_cast<std::size_t>(total - 1));
    ++compared;
    if (std::memcmp(want.data(), got.data(), n * sizeof(float)) != 0) ++mismatched;
  }

  char report[1024];
  std::snprintf(report, sizeof report,
                "soak %s: %.0f s at 1000 Hz (%zu values/frame), wall %.1f s\n"
                "  frames sent %llu, received %llu, recorded %llu, read back %zu, "
                "sampled %zu bit-identical %zu\n"
                "  decoder errors %llu, missing %llu, late %llu, connects %llu, overwritten %llu\n"
                "  render loop: %llu loops, %llu frames taken, worst period %.1f ms\n"
                "  VmRSS: start %ld kB, after %.0f s warm-up %ld kB, peak after %ld kB, "
                "min after %ld kB, end %ld kB: growth %ld kB (limit 1024)\n",
                binary ? "binary" : "text", seconds, n, wall_s,
                static_cast<unsigned long long>(server.frames_sent()),
                static_cast<unsigned long long>(st.total_frames),
                static_cast<unsigned long long>(recorded), back.frame_count, compared,
                compared - mismatched, static_cast<unsigned long long>(st.decoder.errors_total()),
                static_cast<unsigned long long>(st.missing_frames),
                static_cast<unsigned long long>(st.late_frames),
                static_cast<unsigned long long>(st.connects),
                static_cast<unsigned long long>(st.overwritten),
                static_cast<unsigned long long>(consumer_loops.load()),
                static_cast<unsigned long long>(consumer_frames.load()), worst_period_ms.load(),
                rss.front(), warmup_s, warm_kb, peak_after_kb, min_after_kb, rss.back(), growth_kb);
  std::fputs(report, stdout);
  std::ofstream(test::output_dir() / "soak" / "soak-report.txt") << report;
  MESSAGE(report);

  CHECK(server.frames_sent() == total);
  CHECK(st.total_frames == total);
  CHECK(recorded == total);
  CHECK(back.frame_count == total);
  CHECK(compared > 0);
  CHECK(mismatched == 0);
  CHECK(st.decoder.errors_total() == 0);
  CHECK(!st.any_decode_error);
  CHECK(!consumer_errors.load());
  CHECK(st.missing_frames == 0);
  CHECK(st.connects == 1);
  CHECK(std::string(st.recorder.error.data()).empty());
  CHECK(consumer_frames.load() > static_cast<std::uint64_t>(seconds * 30));
  CHECK(growth_kb < 1024);
  std::filesystem::remove(path);  // 3 MB a second of stream
}
