// Helpers for the loopback tests: a frame collector tap, a raw TCP server that writes
// whatever bytes a test wants, and bounded waiting.
#pragma once
#include <asio.hpp>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "stream/net/frame_decoder.h"
#include "stream/net/frame_encoder.h"
#include "stream/net/stream_client.h"

namespace mocap::test {

// Waits (polling) until `done` is true or `seconds` pass; returns done().
inline bool wait_until(const std::function<bool()>& done, double seconds = 10.0) {
  const auto end = std::chrono::steady_clock::now() +
                   std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                       std::chrono::duration<double>(seconds));
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return done();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

// The latest status, polled until `pred` holds (the status comes at ~10 Hz).
inline bool wait_status(StreamClient& client, const std::function<bool(const ClientStatus&)>& pred,
                        double seconds = 10.0) {
  return wait_until([&] { return pred(client.status()); }, seconds);
}

// Every frame the network thread decodes, copied (the test thread reads under the lock).
class FrameCollector final : public FrameSink {
 public:
  struct Item {
    std::uint32_t avatar, frame_index;
    bool sender_index;
    WireFormat format;
    std::uint64_t sequence;
    std::int64_t receive_time_ns;
    std::vector<float> values;
  };
  void on_frame(const Frame& f) override {
    std::lock_guard lock(mutex_);
    items_.push_back({f.avatar_index, f.frame_index, f.sender_frame_index, f.format, f.sequence,
                      f.receive_time_ns, std::vector<float>(f.view().begin(), f.view().end())});
  }
  std::size_t size() {
    std::lock_guard lock(mutex_);
    return items_.size();
  }
  std::vector<Item> items() {
    std::lock_guard lock(mutex_);
    return items_;
  }

 private:
  std::mutex mutex_;
  std::vector<Item> items_;
};

// A TCP server on 127.0.0.1 whose every accepted connection is handed to `script`
// (on the server's own thread) to write raw bytes; the connection closes when it returns.
class RawServer {
 public:
  using Script = std::function<void(asio::ip::tcp::socket&, int connection)>;
  explicit RawServer(Script script, std::uint16_t port = 0, int connections = 1)
      : acceptor_(io_), script_(std::move(script)) {
    const asio::ip::tcp::endpoint ep(asio::ip::make_address("127.0.0.1"), port);
    acceptor_.open(ep.protocol());
    acceptor_.set_option(asio::ip::tcp::acceptor::reuse_address(true));
    acceptor_.bind(ep);
    acceptor_.listen();
    port_ = acceptor_.local_endpoint().port();
    thread_ = std::thread([this, connections] {
      for (int i = 0; i < connections; ++i) {
        asio::ip::tcp::socket socket(io_);
        asio::error_code ec;
        acceptor_.accept(socket, ec);
        if (ec) return;
        script_(socket, i);
        socket.shutdown(asio::ip::tcp::socket::shutdown_send, ec);
        socket.close(ec);
      }
    });
  }
  ~RawServer() { join(); }
  void join() {
    if (thread_.joinable()) thread_.join();
    asio::error_code ec;
    acceptor_.close(ec);
  }
  std::uint16_t port() const { return port_; }

 private:
  asio::io_context io_;
  asio::ip::tcp::acceptor acceptor_;
  Script script_;
  std::uint16_t port_ = 0;
  std::thread thread_;
};

inline void write_bytes(asio::ip::tcp::socket& s, const void* data, std::size_t n) {
  asio::error_code ec;
  asio::write(s, asio::buffer(data, n), ec);
}
inline void write_bytes(asio::ip::tcp::socket& s, const std::vector<std::uint8_t>& b) {
  write_bytes(s, b.data(), b.size());
}
inline void write_text(asio::ip::tcp::socket& s, std::string_view t) {
  write_bytes(s, t.data(), t.size());
}

// A port that nothing listens on right now (bound, read, released).
inline std::uint16_t free_port() {
  asio::io_context io;
  asio::ip::tcp::acceptor a(io, asio::ip::tcp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  return a.local_endpoint().port();
}

// Encodes `values` as one frame.
inline std::vector<std::uint8_t> encoded(std::span<const float> values, WireFormat format,
                                         std::uint32_t index = 0, std::uint32_t avatar = 0) {
  std::vector<std::uint8_t> out;
  EncodeOptions e;
  e.format = format;
  e.frame_index = index;
  e.avatar_index = avatar;
  e.with_displacement = values.size() == 354 || values.size() == 360;
  e.with_reference = values.size() == 186 || values.size() == 360;
  encode_frame(values, e, out);
  return out;
}

inline StreamClient::Options client_options(std::uint16_t port, FrameSink* tap = nullptr) {
  StreamClient::Options o;
  o.config.host = "127.0.0.1";
  o.config.port = port;
  o.tap = tap;
  o.backoff_initial_s = 0.05;
  o.backoff_max_s = 0.2;
  o.status_interval_s = 0.02;
  return o;
}

}  // namespace mocap::test
