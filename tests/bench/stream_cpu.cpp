// CPU time of the network thread while receiving a 120 Hz stream (thread CPU clock), its
// heap allocations in steady state (counted by a global operator new), and a same-run
// baseline: an idle io_context thread with the same 10 Hz status timer, blocked in epoll.
//   bench_stream_cpu [--seconds S] [--rate HZ] [--format text|binary] [--record]
#include <pthread.h>
#include <time.h>

#include <asio.hpp>
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <new>
#include <string>
#include <thread>

#include "stream/net/stream_client.h"
#include "stream/net/stream_server.h"
#include "support/allocation_counter.h"

using namespace mocap;

namespace {

double thread_cpu_s(clockid_t id) {
  timespec ts{};
  clock_gettime(id, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

// The tap runs on the network thread: it hands over that thread's CPU clock and marks the
// thread so operator new counts its allocations.
class ThreadProbe final : public FrameSink {
 public:
  void on_frame(const Frame&) override {
    if (!ready_.load(std::memory_order_relaxed)) {
      pthread_getcpuclockid(pthread_self(), &clock_);
      mocap::test::count_this_thread(true);
      ready_.store(true, std::memory_order_release);
    }
    frames_.fetch_add(1, std::memory_order_relaxed);
  }
  bool ready() const { return ready_.load(std::memory_order_acquire); }
  clockid_t clock() const { return clock_; }
  std::uint64_t frames() const { return frames_.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> ready_{false};
  clockid_t clock_{};
  std::atomic<std::uint64_t> frames_{0};
};

}  // namespace

int main(int argc, char** argv) {
  double seconds = 10.0, rate = 120.0;
  std::string format = "text";
  bool record = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--seconds" && i + 1 < argc)
      seconds = std::stod(argv[++i]);
    else if (a == "--rate" && i + 1 < argc)
      rate = std::stod(argv[++i]);
    else if (a == "--format" && i + 1 < argc)
      format = argv[++i];
    else if (a == "--record")
      record = true;
  }
  const WireFormat wf = format == "binary" ? WireFormat::BinaryCurrent : WireFormat::Text;
  std::printf("network thread CPU: %.0f Hz, %s, 354 values, %.0f s%s\n", rate, format.c_str(),
              seconds, record ? ", recording" : "");

  const Clip clip = make_synthetic_clip(354, 600, 1.0 / rate);
  ServerOptions so;
  so.port = 0;
  so.format = wf;
  so.rate_hz = rate;
  so.loop = true;
  StreamServer server(clip, so);
  server.start();

  ThreadProbe probe;
  StreamClient::Options co;
  co.config.port = server.port();
  co.tap = &probe;
  StreamClient client(co);
  const auto path = std::filesystem::temp_directory_path() / "bench_stream_cpu.bvh";
  if (record) {
    RecordRequest r;
    r.path = path.string();
    r.overwrite = true;  // the benchmark's own file from an earlier run
    client.start_recording(r);
  }
  while (!probe.ready()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // warm up (recorder opens, ...)

  const std::uint64_t allocs0 = mocap::test::counted_allocations();
  const std::uint64_t frames0 = probe.frames();
  const double cpu0 = thread_cpu_s(probe.clock());
  const auto wall0 = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  const double cpu1 = thread_cpu_s(probe.clock());
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  const std::uint64_t frames = probe.frames() - frames0;
  const std::uint64_t allocs = mocap::test::counted_allocations() - allocs0;
  const ClientStatus status = client.status();

  // Baseline: an io_context thread that only runs a 10 Hz timer, as the client's status
  // tick does, for the same wall time.
  double idle_cpu = 0.0;
  {
    asio::io_context io;
    asio::steady_timer timer(io);
    std::atomic<bool> stop{false};
    std::function<void()> arm;
    auto next = std::chrono::steady_clock::now();
    arm = [&] {
      next += std::chrono::milliseconds(100);
      timer.expires_at(next);
      timer.async_wait([&](const asio::error_code& ec) {
        if (!ec && !stop) arm();
      });
    };
    std::atomic<bool> ready{false};
    clockid_t idle_clock{};
    std::thread t([&] {
      pthread_getcpuclockid(pthread_self(), &idle_clock);
      ready = true;
      arm();
      io.run();
    });
    while (!ready) std::this_thread::yield();
    const double c0 = thread_cpu_s(idle_clock);
    std::this_thread::sleep_for(std::chrono::duration<double>(wall));
    idle_cpu = thread_cpu_s(idle_clock) - c0;
    stop = true;
    asio::post(io, [&] { timer.cancel(); });
    t.join();
  }

  const double busy = cpu1 - cpu0;
  std::printf("  frames received %llu in %.2f s (%.1f/s), %llu bytes/s, bad frames %llu\n",
              static_cast<unsigned long long>(frames), wall, static_cast<double>(frames) / wall,
              static_cast<unsigned long long>(status.bytes_per_s),
              static_cast<unsigned long long>(status.decoder.errors_total()));
  std::printf("  network thread CPU: %.4f s = %.3f %% of one core (%.2f us a frame)\n", busy,
              100.0 * busy / wall, frames ? 1e6 * busy / static_cast<double>(frames) : 0.0);
  std::printf(
      "  baseline, idle io_context thread with the 10 Hz timer: %.4f s = %.4f %% of one core\n",
      idle_cpu, 100.0 * idle_cpu / wall);
  std::printf("  ratio network / idle: %.1fx\n", idle_cpu > 0 ? busy / idle_cpu : 0.0);
  std::printf("  heap allocations on the network thread in steady state: %llu\n",
              static_cast<unsigned long long>(allocs));
  if (record)
    std::printf("  recorded %llu frames (%s)\n",
                static_cast<unsigned long long>(status.recorder.frames_written), path.c_str());
  std::printf("  target < 2 %% of one core: %s\n", 100.0 * busy / wall < 2.0 ? "met" : "NOT met");
  return 0;
}
