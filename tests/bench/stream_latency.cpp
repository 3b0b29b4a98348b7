// Latency over loopback at 120 Hz: from the emulator beginning to encode a frame to that
// frame being readable from the client's triple buffer (a consumer spinning on take_frame).
// Same-run baseline, like for like: the same frames and rate, the clock started at the same
// point (before encoding, so before write()), nothing clamped, written to a bare socket and
// read by a blocking read(); both percentiles over the same frame indices (those the
// consumer took).
//   bench_stream_latency [--frames N] [--rate HZ] [--format text|binary] [--spin hard|yield]
#include <algorithm>
#include <asio.hpp>
#include <atomic>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "stream/net/frame_encoder.h"
#include "stream/net/stream_client.h"
#include "stream/net/stream_server.h"

using namespace mocap;

namespace {

struct Percentiles {
  double p50, p99, max;
};

Percentiles percentiles(std::vector<double> v) {
  if (v.empty()) return {0, 0, 0};
  std::sort(v.begin(), v.end());
  const auto at = [&](double q) {
    return v[std::min(v.size() - 1, static_cast<std::size_t>(q * static_cast<double>(v.size())))];
  };
  return {at(0.50), at(0.99), v.back()};
}

void print_row(const char* what, const Percentiles& p) {
  std::printf("  %-46s p50 %8.1f us   p99 %8.1f us   max %8.1f us\n", what, p.p50, p.p99, p.max);
}

// Baseline, like for like: the same frames (the same clip, the same count, the same rate),
// encoded by the same encoder, written to a plain socket and read by a thread blocked in
// read(). Its clock starts where the measure's does: just before the frame is encoded.
// Every frame is padded to `frame_bytes` so the reader knows where one ends.
std::vector<double> bare_tcp_latency(const Clip& clip, WireFormat format, std::size_t frame_bytes,
                                     std::size_t frames, double rate) {
  asio::io_context io;
  asio::ip::tcp::acceptor acceptor(io, {asio::ip::make_address("127.0.0.1"), 0});
  asio::ip::tcp::socket writer(io), reader(io);
  writer.connect(acceptor.local_endpoint());
  acceptor.accept(reader);
  writer.set_option(asio::ip::tcp::no_delay(true));
  std::vector<std::atomic<std::int64_t>> began(frames);
  std::vector<double> latency(frames, 0.0);  // by frame index
  std::thread rx([&] {
    std::vector<std::uint8_t> buf(frame_bytes);
    for (std::size_t i = 0; i < frames; ++i) {
      asio::read(reader, asio::buffer(buf));
      const std::int64_t now = steady_now_ns();
      latency[i] = static_cast<double>(now - began[i].load(std::memory_order_acquire)) * 1e-3;
    }
  });
  std::vector<float> values(clip.skeleton.values_per_frame);
  std::vector<std::uint8_t> buf;
  buf.reserve(frame_bytes);
  EncodeOptions eo;
  eo.format = format;
  const auto start = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < frames; ++i) {
    std::this_thread::sleep_until(
        start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                    std::chrono::duration<double>(static_cast<double>(i) / rate)));
    const auto src = clip.frame(i % clip.frame_count);
    std::copy(src.begin(), src.end(), values.begin());
    values[0] = static_cast<float>(i);
    began[i].store(steady_now_ns(), std::memory_order_release);
    buf.clear();
    eo.frame_index = static_cast<std::uint32_t>(i);
    encode_frame(values, eo, buf);
    buf.resize(frame_bytes, 0);
    asio::write(writer, asio::buffer(buf));
  }
  rx.join();
  return latency;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t frames = 10000;
  double rate = 120.0;
  std::string format = "binary";
  bool spin = false;  // --spin hard: never yield (best on an idle machine)
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--frames")
      frames = std::stoul(argv[i + 1]);
    else if (a == "--rate")
      rate = std::stod(argv[i + 1]);
    else if (a == "--format")
      format = argv[i + 1];
    else if (a == "--spin")
      spin = std::string(argv[i + 1]) == "hard";
  }
  const WireFormat wf = format == "text" ? WireFormat::Text : WireFormat::BinaryCurrent;
  const std::size_t values = 354;
  std::printf("stream latency: %zu frames at %.0f Hz, %s, %zu values, loopback TCP, consumer %s\n",
              frames, rate, format.c_str(), values, spin ? "spinning" : "spinning with yield");

  // Frame k carries k in value 0 (exact in a float up to 2^24); the server records when it
  // began encoding frame k and when the write of its bytes returned.
  std::vector<std::atomic<std::int64_t>> before(frames), after(frames);
  const Clip clip = make_synthetic_clip(values, 600, 1.0 / rate);
  ServerOptions so;
  so.port = 0;
  so.format = wf;
  so.rate_hz = rate;
  so.loop = true;
  so.frames = frames;
  so.wait_for_client = true;
  so.before_encode = [&](std::uint32_t, std::uint64_t k, std::span<float> v) {
    v[0] = static_cast<float>(k);
    before[k].store(steady_now_ns(), std::memory_order_release);
  };
  so.after_send = [&](std::uint64_t k) {
    after[k].store(steady_now_ns(), std::memory_order_release);
  };
  StreamServer server(clip, so);
  server.start();

  StreamClient::Options co;
  co.config.port = server.port();
  StreamClient client(co);

  std::vector<std::int64_t> taken(frames, 0), received(frames, 0);
  std::size_t got = 0, skipped = 0;
  std::int64_t last_k = -1;
  const auto deadline =
      std::chrono::steady_clock::now() +
      std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(static_cast<double>(frames) / rate + 10.0));
  while (got < frames && std::chrono::steady_clock::now() < deadline) {
    if (!client.take_frame(0)) {  // spin (yielding: 2 cores are shared with the sender)
      if (!spin) std::this_thread::yield();
      continue;
    }
    const std::int64_t now = steady_now_ns();
    const Frame& f = client.frame(0);
    const auto k = static_cast<std::int64_t>(f.values[0]);
    if (k < 0 || static_cast<std::size_t>(k) >= frames) continue;
    if (k != last_k + 1) skipped += static_cast<std::size_t>(k - last_k - 1);
    last_k = k;
    taken[static_cast<std::size_t>(k)] = now;
    received[static_cast<std::size_t>(k)] = f.receive_time_ns;
    ++got;
    if (static_cast<std::size_t>(k) + 1 == frames) break;
  }
  server.wait_done(5.0);

  std::vector<double> from_write, from_encode, from_receive;
  for (std::size_t k = 0; k < frames; ++k) {
    if (!taken[k]) continue;
    const std::int64_t a = after[k].load(), b = before[k].load();
    // Not clamped: the client can take a frame before the server thread gets back from
    // write(), and then this figure is negative (it is printed as measured).
    if (a) from_write.push_back(static_cast<double>(taken[k] - a) * 1e-3);
    if (b) from_encode.push_back(static_cast<double>(taken[k] - b) * 1e-3);
    from_receive.push_back(static_cast<double>(taken[k] - received[k]) * 1e-3);
  }
  std::printf("  frames taken %zu of %zu (skipped by the consumer: %zu)\n", got, frames, skipped);
  const Percentiles w = percentiles(from_write), e = percentiles(from_encode);
  print_row("encode began -> readable in the buffer", e);
  print_row("write() returned -> readable (not clamped)", w);
  print_row("read completed (receive stamp) -> taken", percentiles(from_receive));

  // The same clip, frame count and rate; the longest encoded frame fixes the padded size.
  std::size_t frame_bytes = 0;
  {
    std::vector<std::uint8_t> probe;
    EncodeOptions eo;
    eo.format = wf;
    eo.frame_index = static_cast<std::uint32_t>(frames);
    std::vector<float> v(values);
    for (std::size_t f = 0; f < clip.frame_count; ++f) {
      const auto src = clip.frame(f);
      std::copy(src.begin(), src.end(), v.begin());
      v[0] = static_cast<float>(frames);
      probe.clear();
      encode_frame(v, eo, probe);
      frame_bytes = std::max(frame_bytes, probe.size());
    }
  }
  // The baseline sends every frame too; its figures are over the same frame indices the
  // consumer took above (a consumer that only takes the newest frame skips some when it is
  // descheduled), so both percentiles are over the same count of the same frames.
  const std::vector<double> bare = bare_tcp_latency(clip, wf, frame_bytes, frames, rate);
  std::vector<double> bare_same;
  for (std::size_t k = 0; k < frames; ++k)
    if (taken[k] && before[k].load()) bare_same.push_back(bare[k]);
  const Percentiles base = percentiles(bare_same);
  print_row("baseline: encode began -> bare blocking TCP read", base);
  std::printf("  baseline over all %zu frames: p50 %.1f us, p99 %.1f us\n", frames,
              percentiles(bare).p50, percentiles(bare).p99);
  std::printf(
      "  ratio (encode began -> readable) / baseline, the same %zu frames each: p50 %.2fx, p99 "
      "%.2fx\n",
      bare_same.size(), e.p50 / base.p50, e.p99 / base.p99);
  std::printf("  target p99 < 200 us: %s\n", e.p99 < 200.0 ? "met" : "NOT met");
  return 0;
}
