// StreamClient's public face: endpoints, the control calls (each posted to the network
// thread) and the consumer side (triple buffers). The network thread's work is in
// stream_client_connection.cpp and stream_client_status.cpp (stream_client_impl.h).
#include "stream/net/stream_client.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "stream/net/stream_client_impl.h"

namespace mocap {

std::int64_t steady_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

std::string_view to_string(Transport t) {
  return t == Transport::Udp ? "udp" : "tcp";
}

std::string_view to_string(ConnectionState s) {
  switch (s) {
    case ConnectionState::Idle:
      return "idle";
    case ConnectionState::Connecting:
      return "connecting";
    case ConnectionState::Connected:
      return "connected";
    case ConnectionState::Retrying:
      return "retrying";
    case ConnectionState::Error:
      return "error";
  }
  return "?";
}

std::optional<ClientConfig> parse_endpoint(std::string_view text, ClientConfig base) {
  std::string_view host = text, port;
  if (!text.empty() && text.front() == '[') {  // [v6]:port
    const auto close = text.find(']');
    if (close == std::string_view::npos) return std::nullopt;
    host = text.substr(1, close - 1);
    const auto rest = text.substr(close + 1);
    if (!rest.empty()) {
      if (rest.front() != ':') return std::nullopt;
      port = rest.substr(1);
    }
  } else if (const auto colon = text.rfind(':'); colon != std::string_view::npos) {
    if (text.find(':') != colon) {
      host = text;  // a bare IPv6 address
    } else {
      host = text.substr(0, colon);
      port = text.substr(colon + 1);
      if (port.empty()) return std::nullopt;
    }
  }
  if (!host.empty()) base.host = std::string(host);
  if (!port.empty()) {
    unsigned value = 0;
    const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), value);
    if (ec != std::errc{} || end != port.data() + port.size() || value > 65535) return std::nullopt;
    base.port = static_cast<std::uint16_t>(value);
  }
  if (base.host.empty()) return std::nullopt;
  return base;
}

namespace {
const Frame kEmptyFrame{};
}  // namespace

StreamClient::Impl::Impl(Options o) : options(std::move(o)), config(options.config) {
  rx.resize(std::max<std::size_t>(options.read_buffer_bytes, 65536));
  backoff_s = options.backoff_initial_s;
  decoder = make_decoder(config);
  set_text(st.host, config.host);
  st.port = config.port;
  st.transport = config.transport;
  set_text(st.reason, "not connected");
  publish_status();
}

std::unique_ptr<FrameDecoder> StreamClient::Impl::make_decoder(const ClientConfig& c) {
  FrameDecoder::Options d;
  d.expected_values = c.expected_values;
  return std::make_unique<FrameDecoder>(d);
}

void StreamClient::Impl::run() {
  next_tick = std::chrono::steady_clock::now();
  arm_status_timer();
  if (options.connect_on_start) start_connect();
  io.run();
}

StreamClient::StreamClient() : StreamClient(Options{}) {}

StreamClient::StreamClient(Options options) : impl_(std::make_unique<Impl>(std::move(options))) {
  impl_->thread = std::thread([impl = impl_.get()] { impl->run(); });
}

StreamClient::~StreamClient() {
  impl_->io.stop();
  if (impl_->thread.joinable()) impl_->thread.join();
  // The thread is gone: finishing the recording here is safe (join orders it); the
  // recorder's destructor then waits until its writer has closed every take.
  impl_->recorder.stop();
}

void StreamClient::connect(const ClientConfig& config) {
  asio::post(impl_->io, [impl = impl_.get(), config] {
    impl->apply_config(config);
    impl->start_connect();
  });
}

void StreamClient::reconnect() {
  asio::post(impl_->io, [impl = impl_.get()] {
    impl->backoff_s = impl->options.backoff_initial_s;
    impl->start_connect();
  });
}

void StreamClient::disconnect() {
  asio::post(impl_->io, [impl = impl_.get()] { impl->disconnect(); });
}

void StreamClient::start_recording(RecordRequest request) {
  asio::post(impl_->io, [impl = impl_.get(), r = std::move(request)]() mutable {
    impl->start_recording(std::move(r));
  });
}

void StreamClient::stop_recording() {
  asio::post(impl_->io, [impl = impl_.get()] { impl->stop_recording(); });
}

// The single-consumer rule, enforced: one relaxed load a call once the owner is known.
void StreamClient::Impl::check_consumer() {
  const std::thread::id me = std::this_thread::get_id();
  std::thread::id owner = consumer.load(std::memory_order_relaxed);
  if (owner == me) return;
  if (owner == std::thread::id{} && consumer.compare_exchange_strong(owner, me)) return;
  std::fprintf(stderr,
               "StreamClient: take_frame()/status() called from a second thread; they are for "
               "one consumer thread (release_consumer() hands over)\n");
  std::abort();
}

void StreamClient::release_consumer() {
  impl_->consumer.store(std::thread::id{});
}

bool StreamClient::take_frame(std::size_t avatar) {
  impl_->check_consumer();
  return avatar < kMaxAvatars && impl_->frames[avatar].take();
}

const Frame& StreamClient::frame(std::size_t avatar) const {
  return avatar < kMaxAvatars ? impl_->frames[avatar].read() : kEmptyFrame;
}

const ClientStatus& StreamClient::status() {
  impl_->check_consumer();
  impl_->status_buffer.take();
  return impl_->status_buffer.read();
}

}  // namespace mocap
