// Network faults with the render loop running: the sender cut (mid-stream and mid-frame,
// then away for a while), stalled (no bytes for MOCAP_STALL_SECONDS, default 30), and
// flooding (writing as fast as it can for MOCAP_FLOOD_SECONDS, default 5). A 60 Hz
// consumer thread does what the viewer's render loop does (take_frame, status(),
// evaluate_pose) and its period is measured; the status must say what happened.
#include <doctest/doctest.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <mutex>

#include "child_process.h"
#include "net_test_support.h"
#include "stream/bvh/bvh_reader.h"
#include "stream/model/pose.h"
#include "stream/net/stream_server.h"
#include "support/proc_status.h"
#include "test_support.h"

using namespace mocap;
using mocap::test::vm_rss_kb;
using namespace mocap::test;

namespace {

constexpr double kSlowdown = kSanitized ? 4.0 : 1.0;

double env_seconds(const char* name, double fallback) {
  const char* v = std::getenv(name);
  const double s = v && *v ? std::strtod(v, nullptr) : 0.0;
  return s > 0 ? s : fallback;
}

std::filesystem::path out_path(const std::string& name) {
  std::filesystem::create_directories(output_dir() / "net");
  return output_dir() / "net" / name;
}

std::vector<float> frame_values(std::size_t count, float seed) {
  std::vector<float> v(count);
  for (std::size_t i = 0; i < count; ++i) v[i] = seed + 0.001f * static_cast<float>(i);
  return v;
}

// The render loop's part of the viewer on its own thread: 60 Hz, take the newest frame,
// read the status, run FK. The status is read here only (status() is single-consumer):
// the test reads the copy this loop keeps.
class RenderLoop {
 public:
  explicit RenderLoop(StreamClient& client, const Skeleton& skeleton)
      : client_(client), skeleton_(skeleton) {
    periods_ms_.reserve(1 << 16);
    thread_ = std::thread([this] { run(); });
  }
  ~RenderLoop() { stop(); }
  void stop() {
    stop_ = true;
    if (thread_.joinable()) {
      thread_.join();
      client_.release_consumer();  // the loop is gone: the test's thread may consume now
    }
  }
  ClientStatus status() {
    std::lock_guard lock(mutex_);
    return status_;
  }
  std::uint64_t frames_taken() const { return taken_.load(); }
  // Period percentiles over the loops since the last reset (ms).
  double period_percentile(double q) {
    std::lock_guard lock(mutex_);
    if (periods_ms_.empty()) return 0.0;
    std::vector<double> p = periods_ms_;
    const std::size_t k = std::min(p.size() - 1, static_cast<std::size_t>(q * (p.size() - 1)));
    std::nth_element(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(k), p.end());
    return p[k];
  }
  std::size_t loops() {
    std::lock_guard lock(mutex_);
    return periods_ms_.size();
  }
  void reset_periods() {
    std::lock_guard lock(mutex_);
    periods_ms_.clear();
  }

 private:
  void run() {
    Pose pose(skeleton_);
    const auto tick = std::chrono::microseconds(16667);
    auto next = std::chrono::steady_clock::now() + tick;
    auto prev = std::chrono::steady_clock::now();
    while (!stop_) {
      if (client_.take_frame(0)) {
        const Frame& f = client_.frame(0);
        if (f.value_count == skeleton_.values_per_frame) evaluate_pose(skeleton_, f.view(), pose);
        taken_.fetch_add(1);
      }
      const ClientStatus& s = client_.status();
      {
        std::lock_guard lock(mutex_);
        status_ = s;
        const auto now = std::chrono::steady_clock::now();
        if (periods_ms_.size() < periods_ms_.capacity())
          periods_ms_.push_back(std::chrono::duration<double, std::milli>(now - prev).count());
        prev = now;
      }
      std::this_thread::sleep_until(next);
      next += tick;
      const auto now = std::chrono::steady_clock::now();
      if (next < now) next = now;  // a missed tick is not caught up in a burst
    }
  }

  StreamClient& client_;
  const Skeleton& skeleton_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> taken_{0};
  std::mutex mutex_;
  ClientStatus status_{};
  std::vector<double> periods_ms_;
  std::thread thread_;
};

struct LoopFigures {
  double loops_per_s = 0, p50 = 0, p99 = 0;
};
// The render loop's figures over `seconds` while two threads spin on this machine's cores.
LoopFigures loop_beside_busy_threads(RenderLoop& loop, double seconds) {
  std::atomic<bool> stop{false};
  std::atomic<std::uint64_t> work{0};
  auto spin = [&] {
    while (!stop.load(std::memory_order_relaxed)) work.fetch_add(1, std::memory_order_relaxed);
  };
  std::thread a(spin), b(spin);
  loop.reset_periods();
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  LoopFigures f{static_cast<double>(loop.loops()) / seconds, loop.period_percentile(0.5),
                loop.period_percentile(0.99)};
  stop = true;
  a.join();
  b.join();
  return f;
}

bool wait_loop_status(RenderLoop& loop, const std::function<bool(const ClientStatus&)>& pred,
                      double seconds) {
  return wait_until([&] { return pred(loop.status()); }, seconds);
}

std::string reason(const ClientStatus& s) {
  return s.reason.data();
}

}  // namespace

TEST_CASE("cut: the sender goes away mid-stream, retries back off and say why, it comes back") {
  const Clip clip = make_synthetic_clip(180, 100, 1.0 / 120.0);
  ServerOptions so;
  so.port = 0;
  so.rate_hz = 500;
  so.frames = 200;
  so.format = WireFormat::BinaryCurrent;
  so.wait_for_client = true;
  auto first = std::make_unique<StreamServer>(clip, so);
  first->start();
  const std::uint16_t port = first->port();

  StreamClient::Options co = client_options(port);
  co.connect_on_start = false;
  co.backoff_initial_s = 0.05;
  co.backoff_max_s = 0.4;
  StreamClient client(co);
  const auto rec_path = out_path("faults_cut.bvh");
  RecordRequest rr;
  rr.path = rec_path.string();
  rr.overwrite = true;  // the test's own file from an earlier run
  rr.frame_time = 1.0 / 500;
  client.start_recording(rr);
  client.connect(co.config);
  RenderLoop loop(client, clip.skeleton);

  // The first sender sends its 200 frames, closes, and is gone (its port refuses).
  REQUIRE(first->wait_done(10.0 * kSlowdown));
  first.reset();
  REQUIRE(wait_loop_status(
      loop,
      [](const ClientStatus& s) {
        return s.state == ConnectionState::Retrying && s.total_frames == 200;
      },
      5.0 * kSlowdown));
  // Several refused attempts: the delay grows to the cap, the reason says what failed.
  std::vector<double> delays;
  const auto end = std::chrono::steady_clock::now() + std::chrono::milliseconds(1500);
  std::string refused_reason;
  while (std::chrono::steady_clock::now() < end) {
    const ClientStatus s = loop.status();
    if (s.state == ConnectionState::Retrying && (delays.empty() || s.retry_in_s != delays.back()))
      delays.push_back(s.retry_in_s);
    if (reason(s).find("refused") != std::string::npos) refused_reason = reason(s);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  INFO("refused reason: " << refused_reason);
  CHECK(refused_reason.find("retrying in") != std::string::npos);
  CHECK(refused_reason.find(std::to_string(port)) != std::string::npos);
  REQUIRE(delays.size() >= 2);
  CHECK(*std::max_element(delays.begin(), delays.end()) == doctest::Approx(0.4));
  CHECK(std::is_sorted(delays.begin(), delays.end()));
  CHECK(loop.status().connects == 1);
  CHECK(loop.status().recorder.recording);  // the recording survives the cut

  // The sender is back on the same port: the client reconnects by itself.
  so.port = port;
  so.frames = 300;
  StreamServer second(clip, so);
  second.start();
  REQUIRE(second.wait_done(10.0 * kSlowdown));
  REQUIRE(wait_loop_status(
      loop, [](const ClientStatus& s) { return s.connects == 2 && s.total_frames == 500; },
      5.0 * kSlowdown));
  const ClientStatus s = loop.status();
  CHECK(s.decoder.errors_total() == 0);
  CHECK(s.missing_frames == 0);  // the index restarts with the new sender
  CHECK(s.recorder.frames_written == 500);
  MESSAGE("cut: retry delays seen " << delays.size() << " (max " << delays.back()
                                    << " s); reason while down: '" << refused_reason << "'");
  client.stop_recording();
  loop.stop();
  REQUIRE(wait_status(client, [](const ClientStatus& st) {
    return !st.recorder.recording && !st.recorder.finishing;
  }));
  const Clip back = read_bvh_file(rec_path);
  CHECK(back.frame_count == 500);
}

TEST_CASE("cut mid-frame (text): Truncated counted once, every whole frame recorded") {
  const auto whole = [](std::uint32_t k) {
    return encoded(frame_values(180, static_cast<float>(k)), WireFormat::Text);
  };
  RawServer server(
      [&](asio::ip::tcp::socket& s, int connection) {
        std::vector<std::uint8_t> bytes;
        for (std::uint32_t k = 0; k < 40; ++k) {
          const auto f = whole(static_cast<std::uint32_t>(connection) * 100 + k);
          bytes.insert(bytes.end(), f.begin(), f.end());
        }
        if (connection == 0) {  // and half of one more, then the cable is pulled
          const auto f = whole(99);
          bytes.insert(bytes.end(), f.begin(),
                       f.begin() + static_cast<std::ptrdiff_t>(f.size() / 2));
        }
        write_bytes(s, bytes);
      },
      0, 2);
  const Skeleton skeleton = make_synthetic_clip(180, 1, 0.01).skeleton;
  StreamClient::Options co = client_options(server.port());
  co.connect_on_start = false;
  StreamClient client(co);
  const auto rec_path = out_path("faults_cut_text.bvh");
  RecordRequest rr;
  rr.path = rec_path.string();
  rr.overwrite = true;  // the test's own file from an earlier run
  rr.frame_time = 0.01;
  client.start_recording(rr);
  client.connect(co.config);
  RenderLoop loop(client, skeleton);
  REQUIRE(wait_loop_status(
      loop, [](const ClientStatus& s) { return s.connects == 2 && s.total_frames == 80; },
      5.0 * kSlowdown));
  REQUIRE(wait_loop_status(
      loop, [](const ClientStatus& s) { return s.state == ConnectionState::Retrying; },
      5.0 * kSlowdown));
  const ClientStatus s = loop.status();
  CHECK(s.decoder.errors[static_cast<std::size_t>(DecodeError::Truncated)] == 1);
  CHECK(s.decoder.errors_total() == 1);
  CHECK(s.any_decode_error);
  CHECK(s.last_decode_error == DecodeError::Truncated);
  CHECK(reason(s).find("the sender closed the connection") != std::string::npos);
  CHECK(reason(s).find("retrying in") != std::string::npos);
  loop.stop();
  client.stop_recording();
  REQUIRE(wait_status(client, [](const ClientStatus& st) {
    return !st.recorder.recording && !st.recorder.finishing;
  }));
  const Clip back = read_bvh_file(rec_path);
  REQUIRE(back.frame_count == 80);
  for (std::size_t k = 0; k < 40; ++k) {
    CHECK(back.frame(k)[0] == static_cast<float>(k));
    CHECK(back.frame(40 + k)[0] == static_cast<float>(100 + k));
  }
}

TEST_CASE("stall: no bytes for MOCAP_STALL_SECONDS (default 30), stalled shown, nothing lost") {
  const double stall_s = env_seconds("MOCAP_STALL_SECONDS", 30.0);
  constexpr std::uint32_t kBefore = 200, kAfter = 200;
  const Skeleton skeleton = make_synthetic_clip(354, 1, 0.01).skeleton;
  std::atomic<bool> resumed{false};
  RawServer server([&](asio::ip::tcp::socket& s, int) {
    for (std::uint32_t k = 0; k < kBefore + kAfter; ++k) {
      if (k == kBefore) {
        std::this_thread::sleep_for(std::chrono::duration<double>(stall_s));  // the stall
        resumed = true;
      }
      write_bytes(s,
                  encoded(frame_values(354, static_cast<float>(k)), WireFormat::BinaryCurrent, k));
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  });
  StreamClient::Options co = client_options(server.port());
  co.stall_threshold_s = 1.0;
  co.connect_on_start = false;
  StreamClient client(co);
  const auto rec_path = out_path("faults_stall.bvh");
  RecordRequest rr;
  rr.path = rec_path.string();
  rr.overwrite = true;  // the test's own file from an earlier run
  rr.frame_time = 0.001;
  client.start_recording(rr);
  client.connect(co.config);
  RenderLoop loop(client, skeleton);

  REQUIRE(wait_loop_status(
      loop, [&](const ClientStatus& s) { return s.total_frames == kBefore; }, 10.0 * kSlowdown));
  CHECK(!loop.status().stalled);
  loop.reset_periods();
  const auto stall_t0 = std::chrono::steady_clock::now();
  // Quiet for more than the threshold: stalled, still connected, the gap grows.
  REQUIRE(wait_loop_status(
      loop, [](const ClientStatus& s) { return s.stalled; }, 5.0));
  const ClientStatus early = loop.status();
  CHECK(early.state == ConnectionState::Connected);
  CHECK(early.since_last_frame_s > 1.0);
  const double wait_s = std::min(stall_s - 2.0, 0.5 * stall_s);
  std::this_thread::sleep_for(std::chrono::duration<double>(std::max(wait_s - 1.0, 0.2)));
  const ClientStatus later = loop.status();
  CHECK(later.stalled);
  CHECK(later.state == ConnectionState::Connected);
  CHECK(later.since_last_frame_s > early.since_last_frame_s + 0.1);
  CHECK(later.frames_per_s == doctest::Approx(0.0));
  CHECK(later.total_frames == kBefore);
  const double stall_p99 = loop.period_percentile(0.99);
  const std::size_t stall_loops = loop.loops();
  const double stall_elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - stall_t0).count();

  // The sender resumes: frames flow, stalled clears, nothing is missing.
  REQUIRE(wait_loop_status(
      loop, [&](const ClientStatus& s) { return s.total_frames == kBefore + kAfter; },
      stall_s + 20.0 * kSlowdown));
  CHECK(resumed.load());
  REQUIRE(wait_loop_status(
      loop,
      [](const ClientStatus& s) {
        return s.state == ConnectionState::Retrying || (!s.stalled && s.since_last_frame_s < 1.0);
      },
      5.0));
  const ClientStatus after = loop.status();
  CHECK(after.decoder.errors_total() == 0);
  CHECK(after.missing_frames == 0);
  CHECK(after.recorder.frames_written == kBefore + kAfter);
  // The stall made no reconnect. (After its last frame the sender closes the connection,
  // so by now the client may have reconnected: `after` cannot tell.)
  CHECK(later.connects == 1);
  MESSAGE("stall " << stall_s << " s: stalled after " << early.since_last_frame_s << " s; gap seen "
                   << later.since_last_frame_s << " s; render loop p99 " << stall_p99 << " ms over "
                   << stall_loops << " loops");
  // The render loop keeps its rate while nothing arrives (p99 depends on the machine's load).
  CHECK(static_cast<double>(stall_loops) >= stall_elapsed * 60.0 * 0.85 - 2.0);
  loop.stop();
  client.stop_recording();
  REQUIRE(wait_status(client, [](const ClientStatus& st) {
    return !st.recorder.recording && !st.recorder.finishing;
  }));
  const Clip back = read_bvh_file(rec_path);
  REQUIRE(back.frame_count == kBefore + kAfter);
  for (std::size_t k = 0; k < kBefore + kAfter; k += 37)
    CHECK(back.frame(k)[0] == static_cast<float>(k));
}

TEST_CASE("stall: a sender that connects and never sends a byte shows stalled too") {
  RawServer server([](asio::ip::tcp::socket&, int) {
    std::this_thread::sleep_for(std::chrono::milliseconds(static_cast<int>(2500 * kSlowdown)));
  });
  StreamClient::Options co = client_options(server.port());
  co.stall_threshold_s = 0.5;
  StreamClient client(co);
  REQUIRE(wait_status(
      client, [](const ClientStatus& s) { return s.stalled; }, 5.0 * kSlowdown));
  const ClientStatus& s = client.status();
  CHECK(s.state == ConnectionState::Connected);
  CHECK(s.since_last_frame_s == -1.0);  // no frame yet
  CHECK(s.total_frames == 0);
}

TEST_CASE("flood: a sender as fast as it can, the render loop keeps 60 Hz, memory bounded") {
  const double flood_s = env_seconds("MOCAP_FLOOD_SECONDS", 5.0);
  const Clip clip = make_synthetic_clip(180, 600, 1.0 / 120.0);
  ServerOptions so;
  so.port = 0;
  so.unpaced = true;  // as fast as the client reads: the socket is always full
  so.loop = true;
  so.format = WireFormat::BinaryCurrent;
  so.wait_for_client = true;
  StreamServer server(clip, so);
  server.start();

  StreamClient::Options co = client_options(server.port());
  co.connect_on_start = false;
  StreamClient client(co);
  const auto rec_path = out_path("faults_flood.bvh");
  RecordRequest rr;
  rr.path = rec_path.string();
  rr.overwrite = true;  // the test's own file from an earlier run
  rr.frame_time = 1.0 / 120.0;
  // Same-run baseline: the render loop beside two threads that only burn CPU (a flood keeps
  // both cores busy too), on this machine, now; measured before and after the flood, the
  // worse of the two counts (a shared machine's load comes and goes).
  RenderLoop loop(client, clip.skeleton);
  // Warmed up: half a second of ticks (30 at 60 Hz) before the baseline is measured.
  REQUIRE(wait_until([&] { return loop.loops() >= 30; }, 30.0));
  const LoopFigures before = loop_beside_busy_threads(loop, 2.0);
  client.start_recording(rr);
  client.connect(co.config);

  REQUIRE(wait_loop_status(
      loop, [](const ClientStatus& s) { return s.total_frames > 1000; }, 10.0 * kSlowdown));
  std::this_thread::sleep_for(std::chrono::seconds(1));  // warm-up: buffers at full size
  loop.reset_periods();
  const long rss_start = vm_rss_kb();
  long rss_peak = rss_start;
  std::uint64_t queued_peak = 0;  // the take writer's queue: bounded by design (>= 60 s)
  const ClientStatus at_start = loop.status();
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - t0 < std::chrono::duration<double>(flood_s)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    rss_peak = std::max(rss_peak, vm_rss_kb());
    queued_peak = std::max(queued_peak, loop.status().recorder.queued_bytes);
  }
  const ClientStatus at_end = loop.status();
  const double p50 = loop.period_percentile(0.5), p99 = loop.period_percentile(0.99);
  const std::size_t loops = loop.loops();
  const std::uint64_t taken = loop.frames_taken();
  server.stop();  // the flood ends; the client sees the close
  REQUIRE(wait_loop_status(
      loop, [](const ClientStatus& s) { return s.state == ConnectionState::Retrying; },
      5.0 * kSlowdown));
  const LoopFigures after = loop_beside_busy_threads(loop, 2.0);
  const double base_rate = std::min(before.loops_per_s, after.loops_per_s);
  const double base_p50 = std::max(before.p50, after.p50);
  const double base_p99 = std::max(before.p99, after.p99);
  loop.stop();
  const ClientStatus end = loop.status();

  const double rate = static_cast<double>(at_end.total_frames - at_start.total_frames) / flood_s;
  char figures[768];
  std::snprintf(
      figures, sizeof figures,
      "flood %.0f s: %.0f frames/s (%.1f MB/s), render loop %zu loops p50 %.2f ms "
      "p99 %.2f ms, frames taken %llu, overwritten +%llu, VmRSS %ld -> peak %ld kB "
      "(+%ld kB), recorded %llu of %llu received; baseline render loop (beside 2 busy "
      "threads) %.1f loops/s p50 %.2f ms p99 %.2f ms",
      flood_s, rate, static_cast<double>(at_end.total_bytes - at_start.total_bytes) / flood_s / 1e6,
      loops, p50, p99, static_cast<unsigned long long>(taken),
      static_cast<unsigned long long>(at_end.overwritten - at_start.overwritten), rss_start,
      rss_peak, rss_peak - rss_start, static_cast<unsigned long long>(end.recorder.frames_written),
      static_cast<unsigned long long>(end.total_frames), base_rate, base_p50, base_p99);
  MESSAGE(figures);
  std::printf("%s\n", figures);

  // It is a flood: frames come far faster than the render loop ticks (most are overwritten),
  // a bound from this run's own loop rather than a frame rate a loaded machine may not reach.
  CHECK(rate > 4.0 * static_cast<double>(loops) / flood_s);
  // The rate holds: (nearly) as many 60 Hz ticks as beside any two busy threads, the median
  // period is the tick (or the baseline's), and the tail is no worse than the baseline's,
  // give or take one tick.
  CHECK(static_cast<double>(loops) >= flood_s * std::min(60.0, base_rate) * 0.85);
  CHECK(p50 <= std::max(16.7, base_p50) * 1.15);
  CHECK(p99 < std::max(16.7 * 2 * kSlowdown, base_p99 * 1.5 + 16.7));
  CHECK(at_end.overwritten - at_start.overwritten > 0);
  CHECK(at_end.decoder.errors_total() == 0);  // while flooding: not one bad frame
  CHECK(!at_end.any_decode_error);
  // stop() may cut the sender in the middle of a frame: that one is Truncated, no more.
  CHECK(end.decoder.errors_total() ==
        end.decoder.errors[static_cast<std::size_t>(DecodeError::Truncated)]);
  CHECK(end.decoder.errors_total() <= 1);
  CHECK(end.missing_frames == 0);  // TCP back-pressure: nothing lost on the way
  CHECK(end.recorder.frames_written == end.total_frames);  // the recorder kept every frame
  CHECK(std::string(end.recorder.error.data()).empty());
  // Memory: the take writer's queue may hold up to its capacity while the disk catches up
  // (freed blocks stay in the allocator's heap, hence twice the peak); beyond that, growth is
  // bounded. ASan's freed-memory quarantine and shadow grow with the traffic: a wider bound.
  MESSAGE("write queue peak " << queued_peak / 1024 << " kB of "
                              << end.recorder.queue_capacity_bytes / 1024 << " kB");
  CHECK(queued_peak <= end.recorder.queue_capacity_bytes);
  CHECK(rss_peak - rss_start <
        (kSanitized ? 96 : 16) * 1024 + 2 * static_cast<long>(queued_peak / 1024));

  client.stop_recording();
  REQUIRE(wait_status(
      client,
      [](const ClientStatus& st) { return !st.recorder.recording && !st.recorder.finishing; },
      30.0));
  const Clip back = read_bvh_file(rec_path);
  CHECK(back.frame_count == end.total_frames);
  std::filesystem::remove(rec_path);  // hundreds of MB
}

TEST_CASE("flood: the real mocap-viewer --headless --record against a flooding sender exits 0") {
  const std::filesystem::path app = output_dir().parent_path().parent_path() / "app";
  const std::filesystem::path viewer = program_path(app, "mocap-viewer");
  if (!std::filesystem::exists(viewer)) {
    MESSAGE("SKIPPED: mocap-viewer not built in " << app.string());
    return;
  }
  const Clip clip = make_synthetic_clip(180, 600, 1.0 / 120.0);
  ServerOptions so;
  so.port = 0;
  so.unpaced = true;
  so.loop = true;
  so.format = WireFormat::BinaryCurrent;
  so.wait_for_client = true;
  StreamServer server(clip, so);
  server.start();
  const auto rec = out_path("faults_flood_viewer.bvh");
  std::filesystem::remove(rec);
  // Quoted for sh and cmd.exe alike.
  const std::string command = "\"" + viewer.string() +
                              "\" --headless --connect 127.0.0.1:" + std::to_string(server.port()) +
                              " --record \"" + rec.string() + "\" --duration 2 2>&1";
  int code = -1;
  const std::string out = run_command(command, code);
  server.stop();
  CAPTURE(out);
  CHECK(code == 0);
  CHECK(out.find("bad frames: 0") != std::string::npos);
  unsigned long long recorded = 0;
  const auto at = out.find("recorded ");
  REQUIRE(at != std::string::npos);
  std::sscanf(out.c_str() + at, "recorded %llu", &recorded);
  CHECK(recorded > 2000);
  const Clip back = read_bvh_file(rec);
  CHECK(back.frame_count == recorded);
  MESSAGE("viewer under flood: recorded " << recorded << " frames in 2 s");
  std::filesystem::remove(rec);
}
