// StreamClient: one Asio io_context on one thread owns the sockets, the decoder, the
// recorder and every counter. Other threads talk to it only by posting requests and by
// reading the triple buffers, so nothing here needs a lock.
#include "stream/net/stream_client.h"

#include <algorithm>
#include <asio.hpp>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <thread>
#include <vector>

#include "stream/net/recorder.h"
#include "stream/net/triple_buffer.h"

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

// Copies the used part of a frame only (the values array is 4 KiB, a frame often 720 B).
void copy_frame(Frame& dst, const Frame& src) {
  dst.avatar_index = src.avatar_index;
  dst.avatar_name = src.avatar_name;
  dst.frame_index = src.frame_index;
  dst.sender_frame_index = src.sender_frame_index;
  dst.format = src.format;
  dst.with_displacement = src.with_displacement;
  dst.with_reference = src.with_reference;
  dst.sequence = src.sequence;
  dst.receive_time_ns = src.receive_time_ns;
  dst.value_count = std::min<std::uint32_t>(src.value_count, Frame::kMaxValues);
  std::memcpy(dst.values.data(), src.values.data(), dst.value_count * sizeof(float));
}

const Frame kEmptyFrame{};

}  // namespace

struct StreamClient::Impl final : FrameSink {
  using tcp = asio::ip::tcp;
  using udp = asio::ip::udp;

  Options options;
  std::atomic<std::thread::id> consumer{};  // the one thread that takes frames and status
  void check_consumer();
  asio::io_context io{1};
  asio::executor_work_guard<asio::io_context::executor_type> work{io.get_executor()};
  tcp::socket tcp_socket{io};
  udp::socket udp_socket{io};
  tcp::resolver resolver{io};
  asio::steady_timer retry_timer{io};
  asio::steady_timer status_timer{io};
  std::vector<std::uint8_t> rx;

  // Network-thread state.
  ClientConfig config;
  std::unique_ptr<FrameDecoder> decoder;
  std::uint64_t generation = 0;  // bumped on every (re)connect/disconnect: stale handlers
  double backoff_s = 0.25;
  std::int64_t rx_time_ns = 0;
  std::int64_t connected_ns = 0;  // steady clock of the last connect (stall detection)
  Frame scratch;                  // frames of avatars beyond kMaxAvatars
  ClientStatus st;                // the master copy; published by copy

  // Health of avatar 0.
  std::array<float, kArrivalHistory> arrivals{};
  std::uint32_t arrival_head = 0, arrival_count = 0;
  std::int64_t last_arrival0_ns = 0;
  std::int64_t late_threshold_ns = 0;  // 1.5x the median, refreshed at every status tick
  std::array<std::uint32_t, kMaxAvatars> last_index{};
  std::array<bool, kMaxAvatars> have_index{};

  // Rates over the last second: one sample a status tick.
  struct Sample {
    std::int64_t t_ns;
    std::uint64_t frames, bytes;
  };
  std::array<Sample, 64> window{};
  std::size_t window_head = 0, window_count = 0;
  std::chrono::steady_clock::time_point next_tick;

  // Recording: every avatar's frames go to the recorder, which writes on its own thread.
  Recorder recorder{options.recorder};
  std::string refused;  // why the last start_recording was refused (empty: it was not)

  // UDP senders seen, and the one accepted (udp_from) once resolved.
  udp::endpoint udp_sender;
  std::array<udp::endpoint, ClientStatus::kMaxSenders> senders_seen{};
  std::optional<asio::ip::address> udp_only;
  std::int64_t bytes_at_last_frame = 0;

  // Shared with the consumer thread (lock-free).
  std::array<TripleBuffer<Frame>, kMaxAvatars> frames;
  TripleBuffer<ClientStatus> status_buffer;

  std::thread thread;

  explicit Impl(Options o) : options(std::move(o)), config(options.config) {
    rx.resize(std::max<std::size_t>(options.read_buffer_bytes, 65536));
    backoff_s = options.backoff_initial_s;
    decoder = make_decoder(config);
    set_text(st.host, config.host);
    st.port = config.port;
    st.transport = config.transport;
    set_text(st.reason, "not connected");
    publish_status();
  }

  static std::unique_ptr<FrameDecoder> make_decoder(const ClientConfig& c) {
    FrameDecoder::Options d;
    d.expected_values = c.expected_values;
    return std::make_unique<FrameDecoder>(d);
  }

  // ---- status -----------------------------------------------------------------------

  void set_state(ConnectionState s, std::string_view reason, double retry_in = 0.0) {
    st.state = s;
    st.retry_in_s = retry_in;
    st.retry_at_ns =
        retry_in > 0.0 ? steady_now_ns() + static_cast<std::int64_t>(retry_in * 1e9) : 0;
    set_text(st.reason, reason);
    publish_status();
  }

  void publish_status() {
    const std::int64_t now = steady_now_ns();
    ++st.snapshot;
    st.decoder = decoder->stats();
    st.since_last_frame_s =
        st.last_frame_ns ? static_cast<double>(now - st.last_frame_ns) * 1e-9 : -1.0;
    const std::int64_t quiet_since = std::max(st.last_frame_ns, connected_ns);
    st.stalled = st.state == ConnectionState::Connected && quiet_since != 0 &&
                 static_cast<double>(now - quiet_since) * 1e-9 > options.stall_threshold_s;
    st.bytes_since_frame = st.total_bytes - static_cast<std::uint64_t>(bytes_at_last_frame);
    const bool bytes_lately =
        st.last_bytes_ns > quiet_since &&
        static_cast<double>(now - st.last_bytes_ns) * 1e-9 <= options.stall_threshold_s;
    st.stall = !st.stalled ? Stall::None : bytes_lately ? Stall::NoValidFrames : Stall::NoBytes;
    fill_recorder_status();
    // Oldest first.
    st.arrival_count = arrival_count;
    const std::uint32_t start = (arrival_head + kArrivalHistory - arrival_count) % kArrivalHistory;
    for (std::uint32_t i = 0; i < arrival_count; ++i)
      st.inter_arrival_ms[i] = arrivals[(start + i) % kArrivalHistory];
    status_buffer.write_slot() = st;
    status_buffer.publish();
  }

  void on_status_tick() {
    const std::int64_t now = steady_now_ns();
    // Rates over the last second.
    window[window_head] = {now, st.total_frames, st.total_bytes};
    window_head = (window_head + 1) % window.size();
    window_count = std::min(window_count + 1, window.size());
    const Sample& newest = window[(window_head + window.size() - 1) % window.size()];
    std::size_t back = 0;  // find the oldest sample no older than ~1 s
    for (std::size_t k = window_count - 1; k > 0; --k) {
      const Sample& s = window[(window_head + window.size() - 1 - k) % window.size()];
      if (newest.t_ns - s.t_ns <= 1'050'000'000) {
        back = k;
        break;
      }
    }
    if (back > 0) {
      const Sample& old = window[(window_head + window.size() - 1 - back) % window.size()];
      const double dt = static_cast<double>(newest.t_ns - old.t_ns) * 1e-9;
      st.frames_per_s = static_cast<double>(newest.frames - old.frames) / dt;
      st.bytes_per_s = static_cast<double>(newest.bytes - old.bytes) / dt;
    }
    // Median inter-arrival of avatar 0.
    if (arrival_count >= 8) {
      std::array<float, kArrivalHistory> tmp;
      std::copy_n(arrivals.begin(), arrival_count, tmp.begin());
      auto mid = tmp.begin() + arrival_count / 2;
      std::nth_element(tmp.begin(), mid, tmp.begin() + arrival_count);
      st.median_inter_arrival_ms = *mid;
      late_threshold_ns = static_cast<std::int64_t>(*mid * 1.5e6);
    }
    recorder.flush_if_due(now);
    publish_status();
  }

  void arm_status_timer() {
    next_tick += std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(options.status_interval_s));
    status_timer.expires_at(next_tick);
    status_timer.async_wait([this](const asio::error_code& ec) {
      if (ec) return;
      on_status_tick();
      arm_status_timer();
    });
  }

  // ---- connection -------------------------------------------------------------------

  void close_sockets() {
    asio::error_code ignored;
    resolver.cancel();
    retry_timer.cancel();
    if (tcp_socket.is_open()) {
      tcp_socket.shutdown(tcp::socket::shutdown_both, ignored);
      tcp_socket.close(ignored);
    }
    if (udp_socket.is_open()) udp_socket.close(ignored);
  }

  void reset_connection_state() {
    decoder->reset();
    have_index.fill(false);
    last_arrival0_ns = 0;
  }

  std::string endpoint_text() const {
    return config.host + ":" + std::to_string(st.port) + " (" +
           std::string(to_string(config.transport)) + ")";
  }

  void apply_config(const ClientConfig& c) {
    if (c.expected_values != config.expected_values) decoder = make_decoder(c);
    config = c;
    set_text(st.host, config.host);
    st.port = config.port;
    st.transport = config.transport;
    backoff_s = options.backoff_initial_s;
  }

  void start_connect() {
    ++generation;
    close_sockets();
    reset_connection_state();
    if (config.transport == Transport::Udp) return start_udp();
    if (config.port == 0) return set_state(ConnectionState::Error, "TCP port 0 is not valid");
    set_state(ConnectionState::Connecting, "connecting to " + endpoint_text());
    asio::error_code ec;
    const auto address = asio::ip::make_address(config.host, ec);
    const std::uint64_t gen = generation;
    if (!ec) {
      tcp_socket.async_connect(tcp::endpoint(address, config.port),
                               [this, gen](const asio::error_code& e) { on_connect(gen, e); });
      return;
    }
    resolver.async_resolve(
        config.host, std::to_string(config.port),
        [this, gen](const asio::error_code& e, const tcp::resolver::results_type& results) {
          if (gen != generation) return;
          if (e) return schedule_retry("cannot resolve " + config.host + ": " + e.message());
          asio::async_connect(tcp_socket, results,
                              [this, gen](const asio::error_code& e2, const tcp::endpoint&) {
                                on_connect(gen, e2);
                              });
        });
  }

  void on_connect(std::uint64_t gen, const asio::error_code& ec) {
    if (gen != generation) return;
    if (ec) {
      asio::error_code ignored;
      tcp_socket.close(ignored);
      return schedule_retry(endpoint_text() + ": " + ec.message());
    }
    asio::error_code ignored;
    tcp_socket.set_option(tcp::no_delay(true), ignored);
    backoff_s = options.backoff_initial_s;
    ++st.connects;
    connected_ns = steady_now_ns();
    set_state(ConnectionState::Connected, "connected to " + endpoint_text());
    read_tcp(gen);
  }

  void read_tcp(std::uint64_t gen) {
    tcp_socket.async_read_some(asio::buffer(rx),
                               [this, gen](const asio::error_code& ec, std::size_t n) {
                                 if (gen != generation) return;
                                 if (n > 0) received(n);
                                 if (ec) return on_tcp_closed(ec);
                                 read_tcp(gen);
                               });
  }

  void on_tcp_closed(const asio::error_code& ec) {
    decoder->finish(*this);  // a partial frame is Truncated
    decoder->reset();
    asio::error_code ignored;
    tcp_socket.close(ignored);
    const std::string why =
        ec == asio::error::eof ? std::string("the sender closed the connection") : ec.message();
    schedule_retry(endpoint_text() + ": " + why);
  }

  void schedule_retry(const std::string& why) {
    const double delay = backoff_s;
    backoff_s = std::min(backoff_s * 2.0, options.backoff_max_s);
    char text[48];
    std::snprintf(text, sizeof text, "; retrying in %.2g s", delay);
    set_state(ConnectionState::Retrying, why + text, delay);
    const std::uint64_t gen = generation;
    retry_timer.expires_after(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(delay)));
    retry_timer.async_wait([this, gen](const asio::error_code& ec) {
      if (ec || gen != generation) return;
      start_connect();
    });
  }

  void start_udp() {
    asio::error_code ec;
    const auto address = asio::ip::make_address(config.host, ec);
    if (ec)
      return set_state(ConnectionState::Error,
                       "UDP needs a local IP address to bind, not " + config.host);
    udp_only.reset();
    if (!config.udp_from.empty()) {
      const auto only = asio::ip::make_address(config.udp_from, ec);
      if (ec)
        return set_state(ConnectionState::Error,
                         "--udp-from needs an IP address, not " + config.udp_from);
      udp_only = plain(only);
    }
    const udp::endpoint local(address, config.port);
    udp_socket.open(local.protocol(), ec);
    if (!ec) udp_socket.set_option(udp::socket::reuse_address(true), ec);
    if (!ec) udp_socket.bind(local, ec);
    if (!ec) {
      // Room for bursts: a 120 Hz stream of 3 KiB datagrams must survive a stalled thread.
      asio::error_code ignored;
      udp_socket.set_option(asio::socket_base::receive_buffer_size(4 << 20), ignored);
    }
    if (ec) {
      asio::error_code ignored;
      udp_socket.close(ignored);
      return schedule_retry("cannot bind " + endpoint_text() + ": " + ec.message());
    }
    backoff_s = options.backoff_initial_s;
    ++st.connects;
    connected_ns = steady_now_ns();
    st.port = udp_socket.local_endpoint(ec).port();  // the real one when asked for port 0
    set_state(ConnectionState::Connected, "listening on " + endpoint_text());
    read_udp(generation);
  }

  void read_udp(std::uint64_t gen) {
    udp_socket.async_receive_from(asio::buffer(rx), udp_sender,
                                  [this, gen](const asio::error_code& ec, std::size_t n) {
                                    if (gen != generation) return;
                                    if (ec) {
                                      if (ec == asio::error::operation_aborted) return;
                                      // e.g. ICMP port unreachable echoes: keep listening
                                    } else if (accept_sender()) {
                                      received(n);
                                      decoder->finish(*this);  // a datagram is whole frames
                                      decoder->reset();
                                    }
                                    read_udp(gen);
                                  });
  }

  // An IPv4 sender on a dual-stack socket ("::") arrives as ::ffff:a.b.c.d: compared and
  // shown as a.b.c.d, so --udp-from 192.168.1.20 matches it.
  static asio::ip::address plain(const asio::ip::address& a) {
    if (a.is_v6() && a.to_v6().is_v4_mapped())
      return asio::ip::make_address_v4(asio::ip::v4_mapped, a.to_v6());
    return a;
  }

  // Notes the datagram's sender among those seen; false when udp_from refuses it.
  bool accept_sender() {
    const asio::ip::address from = plain(udp_sender.address());
    if (udp_only && from != *udp_only) {
      ++st.udp_refused;
      return false;
    }
    for (std::uint32_t i = 0; i < st.udp_sender_count; ++i)
      if (senders_seen[i] == udp_sender) return true;
    if (st.udp_sender_count < ClientStatus::kMaxSenders) {  // a new one: words once
      senders_seen[st.udp_sender_count] = udp_sender;
      set_text(st.udp_senders[st.udp_sender_count++],
               from.to_string() + ":" + std::to_string(udp_sender.port()));
      publish_status();
    }
    return true;
  }

  void disconnect() {
    ++generation;
    close_sockets();
    reset_connection_state();
    set_state(ConnectionState::Idle, "disconnected");
  }

  // ---- frames -----------------------------------------------------------------------

  void received(std::size_t n) {
    rx_time_ns = steady_now_ns();
    st.last_bytes_ns = rx_time_ns;
    st.total_bytes += n;
    decoder->feed(std::span<const std::uint8_t>(rx.data(), n), *this);
  }

  void on_error(DecodeError error, std::uint64_t offset) override {
    st.any_decode_error = true;
    st.last_decode_error = error;
    st.last_decode_error_offset = offset;
  }

  void on_frame(const Frame& f) override {
    const std::uint32_t avatar = f.avatar_index;
    const bool kept = avatar < kMaxAvatars;
    Frame& out = kept ? frames[avatar].write_slot() : scratch;
    copy_frame(out, f);
    out.receive_time_ns = rx_time_ns;

    ++st.total_frames;
    st.last_frame_ns = rx_time_ns;
    st.format = f.format;
    st.value_count = f.value_count;
    st.with_displacement = f.with_displacement;
    st.with_reference = f.with_reference;
    if (kept) {
      AvatarInfo& info = st.avatars[avatar];
      if (!info.seen || std::strcmp(info.name.data(), f.avatar_name.data()) != 0) {
        info.seen = true;
        set_text(info.name, f.name());
      }
      ++info.frames;
      info.value_count = f.value_count;
      if (f.sender_frame_index) {
        if (have_index[avatar] && f.frame_index > last_index[avatar] + 1)
          st.missing_frames += f.frame_index - last_index[avatar] - 1;
        last_index[avatar] = f.frame_index;
        have_index[avatar] = true;
      }
      if (avatar == 0) {
        if (last_arrival0_ns != 0) {
          const std::int64_t gap = rx_time_ns - last_arrival0_ns;
          arrivals[arrival_head] = static_cast<float>(static_cast<double>(gap) * 1e-6);
          arrival_head = (arrival_head + 1) % kArrivalHistory;
          arrival_count = std::min<std::uint32_t>(arrival_count + 1, kArrivalHistory);
          if (late_threshold_ns > 0 && gap > late_threshold_ns) ++st.late_frames;
        }
        last_arrival0_ns = rx_time_ns;
      }
    } else {
      ++st.dropped_avatars;
    }

    bytes_at_last_frame = static_cast<std::int64_t>(st.total_bytes);
    recorder.append(avatar, out.view(), rx_time_ns, f.text_values);
    if (options.tap) options.tap->on_frame(out);
    if (kept && frames[avatar].publish()) ++st.overwritten;
  }

  // ---- recording --------------------------------------------------------------------

  void fill_recorder_status() {
    RecorderStatus& r = st.recorder;
    r.recording = recorder.recording();
    r.waiting_for_layout = r.recording && recorder.take_count() == 0;
    set_text(r.path, recorder.path());
    r.frames_written = recorder.frames();
    r.rejected = recorder.rejected();
    r.elapsed_s = recorder.elapsed_s();
    r.queued_bytes = recorder.queued_bytes();
    r.queue_capacity_bytes = recorder.queue_capacity_bytes();
    r.take_count = static_cast<std::uint32_t>(recorder.take_count());
    r.frames_flushed = r.overflow = r.lost = 0;
    r.finishing = false;
    std::string error = !refused.empty() ? refused : recorder.error();
    for (std::size_t i = 0; i < recorder.take_count(); ++i) {
      TakeStatus& t = r.takes[i];
      t = recorder.take_status(i);
      r.frames_flushed += t.frames_on_disk;
      r.overflow += t.overflow;
      r.lost += t.lost;
      r.finishing = r.finishing || (!t.open && !t.closed);
      if (t.error[0] != '\0') error = t.error.data();
    }
    set_text(r.error, error);
  }

  void start_recording(RecordRequest r) {
    refused.clear();
    if (!recorder.start(std::move(r))) refused = recorder.error();
    publish_status();
  }

  void stop_recording() {
    recorder.stop();
    publish_status();
  }

  // ---- thread -----------------------------------------------------------------------

  void run() {
    next_tick = std::chrono::steady_clock::now();
    arm_status_timer();
    if (options.connect_on_start) start_connect();
    io.run();
  }
};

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
