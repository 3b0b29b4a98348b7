// StreamClient's inside, shared by its three parts: the connection (stream_client_
// connection.cpp: TCP connect / UDP bind, reads, retries), the frames and the status
// (stream_client_status.cpp: decoding hand-off, counters, rates, the recorder) and the
// public face (stream_client.cpp). One Asio io_context on one thread owns the sockets, the
// decoder, the recorder and every counter; other threads only post requests and read the
// triple buffers, so nothing here needs a lock. Not for use outside stream/net.
#pragma once
#include <array>
#include <asio.hpp>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "stream/net/recorder.h"
#include "stream/net/stream_client.h"
#include "stream/net/triple_buffer.h"

namespace mocap {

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

  explicit Impl(Options o);
  static std::unique_ptr<FrameDecoder> make_decoder(const ClientConfig& c);
  void run();

  // ---- status (stream_client_status.cpp) ----------------------------------------------
  void set_state(ConnectionState s, std::string_view reason, double retry_in = 0.0);
  void publish_status();
  void update_stall(std::int64_t now);
  void on_status_tick();
  void update_rates(std::int64_t now);
  void update_median_arrival();
  void arm_status_timer();
  void fill_recorder_status();
  void start_recording(RecordRequest r);
  void stop_recording();

  // ---- frames (stream_client_status.cpp) ----------------------------------------------
  void received(std::size_t n);
  void on_error(DecodeError error, std::uint64_t offset) override;
  void on_frame(const Frame& f) override;
  void count_avatar_frame(const Frame& f, std::uint32_t avatar);

  // ---- connection (stream_client_connection.cpp) --------------------------------------
  void close_sockets();
  void reset_connection_state();
  std::string endpoint_text() const;
  void apply_config(const ClientConfig& c);
  void start_connect();
  void on_connect(std::uint64_t gen, const asio::error_code& ec);
  void read_tcp(std::uint64_t gen);
  void on_tcp_closed(const asio::error_code& ec);
  void schedule_retry(const std::string& why);
  void start_udp();
  bool open_udp_socket(const udp::endpoint& local, asio::error_code& ec);
  void read_udp(std::uint64_t gen);
  static asio::ip::address plain(const asio::ip::address& a);
  bool accept_sender();
  void disconnect();
};

}  // namespace mocap
