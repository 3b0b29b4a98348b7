// StreamClient's connection, on the network thread: TCP connect (resolving a name if need
// be), reads, retries with a growing delay; UDP bind, datagrams, the senders seen and
// --udp-from. Every handler carries the generation it was started in: a reconnect or a
// disconnect makes the older ones return at once.
#include <algorithm>
#include <cstdio>

#include "stream/net/stream_client_impl.h"

namespace mocap {

void StreamClient::Impl::close_sockets() {
  asio::error_code ignored;
  resolver.cancel();
  retry_timer.cancel();
  if (tcp_socket.is_open()) {
    tcp_socket.shutdown(tcp::socket::shutdown_both, ignored);
    tcp_socket.close(ignored);
  }
  if (udp_socket.is_open()) udp_socket.close(ignored);
}

void StreamClient::Impl::reset_connection_state() {
  decoder->reset();
  have_index.fill(false);
  last_arrival0_ns = 0;
}

std::string StreamClient::Impl::endpoint_text() const {
  return config.host + ":" + std::to_string(st.port) + " (" +
         std::string(to_string(config.transport)) + ")";
}

void StreamClient::Impl::apply_config(const ClientConfig& c) {
  if (c.expected_values != config.expected_values) decoder = make_decoder(c);
  config = c;
  set_text(st.host, config.host);
  st.port = config.port;
  st.transport = config.transport;
  backoff_s = options.backoff_initial_s;
}

// ---- TCP ----------------------------------------------------------------------------

void StreamClient::Impl::start_connect() {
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
        asio::async_connect(
            tcp_socket, results,
            [this, gen](const asio::error_code& e2, const tcp::endpoint&) { on_connect(gen, e2); });
      });
}

void StreamClient::Impl::on_connect(std::uint64_t gen, const asio::error_code& ec) {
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

void StreamClient::Impl::read_tcp(std::uint64_t gen) {
  tcp_socket.async_read_some(asio::buffer(rx),
                             [this, gen](const asio::error_code& ec, std::size_t n) {
                               if (gen != generation) return;
                               if (n > 0) received(n);
                               if (ec) return on_tcp_closed(ec);
                               read_tcp(gen);
                             });
}

void StreamClient::Impl::on_tcp_closed(const asio::error_code& ec) {
  decoder->finish(*this);  // a partial frame is Truncated
  decoder->reset();
  asio::error_code ignored;
  tcp_socket.close(ignored);
  const std::string why =
      ec == asio::error::eof ? std::string("the sender closed the connection") : ec.message();
  schedule_retry(endpoint_text() + ": " + why);
}

void StreamClient::Impl::schedule_retry(const std::string& why) {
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

void StreamClient::Impl::disconnect() {
  ++generation;
  close_sockets();
  reset_connection_state();
  set_state(ConnectionState::Idle, "disconnected");
}

// ---- UDP ----------------------------------------------------------------------------

void StreamClient::Impl::start_udp() {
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
  if (!open_udp_socket(udp::endpoint(address, config.port), ec)) {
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

bool StreamClient::Impl::open_udp_socket(const udp::endpoint& local, asio::error_code& ec) {
  udp_socket.open(local.protocol(), ec);
  if (!ec) udp_socket.set_option(udp::socket::reuse_address(true), ec);
  if (!ec) udp_socket.bind(local, ec);
  if (ec) return false;
  // Room for bursts: a 120 Hz stream of 3 KiB datagrams must survive a stalled thread.
  asio::error_code ignored;
  udp_socket.set_option(asio::socket_base::receive_buffer_size(4 << 20), ignored);
  return true;
}

void StreamClient::Impl::read_udp(std::uint64_t gen) {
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
asio::ip::address StreamClient::Impl::plain(const asio::ip::address& a) {
  if (a.is_v6() && a.to_v6().is_v4_mapped())
    return asio::ip::make_address_v4(asio::ip::v4_mapped, a.to_v6());
  return a;
}

// Notes the datagram's sender among those seen; false when udp_from refuses it.
bool StreamClient::Impl::accept_sender() {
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

}  // namespace mocap
