// The network thread: a TCP client (or UDP receiver) for a Perception Neuron stream that
// decodes frames, taps them into a Recorder and publishes the newest one per avatar.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "stream/model/frame.h"
#include "stream/model/neuron_skeleton.h"
#include "stream/model/skeleton.h"
#include "stream/net/frame_decoder.h"
#include "stream/net/recorder.h"

namespace mocap {

enum class Transport : unsigned char { Tcp, Udp };
std::string_view to_string(Transport t);  // "tcp" / "udp"

// Where to get the stream. TCP: connect to host:port. UDP: bind host:port (host "0.0.0.0"
// for every interface) and feed each datagram to the decoder.
struct ClientConfig {
  std::string host = "127.0.0.1";
  std::uint16_t port = 7001;
  Transport transport = Transport::Tcp;
  // 0: accept 180/186/354/360 values; otherwise only this count (a loaded generic header).
  std::size_t expected_values = 0;
  // UDP: accept datagrams only from this address (empty: from anyone).
  std::string udp_from;
};

// Parses "HOST:PORT", "HOST" or ":PORT" (missing parts keep `base`'s). nullopt if malformed.
std::optional<ClientConfig> parse_endpoint(std::string_view text, ClientConfig base = {});

enum class ConnectionState : unsigned char { Idle, Connecting, Connected, Retrying, Error };
std::string_view to_string(ConnectionState s);

inline constexpr std::size_t kMaxAvatars = 8;
inline constexpr std::size_t kArrivalHistory = 512;

struct AvatarInfo {
  bool seen = false;
  FixedText<Frame::kMaxName + 1> name{};
  std::uint64_t frames = 0;
  std::uint32_t value_count = 0;
};

// The recording, all takes together and each take file.
struct RecorderStatus {
  bool recording = false;
  bool waiting_for_layout = false;   // recording, but no frame has told a layout yet
  bool finishing = false;            // stopped; the writer is still writing or closing
  FixedText<256> path{};             // avatar 0's take, which names the others
  std::uint64_t frames_written = 0;  // appended to some take (queued or on disk)
  std::uint64_t frames_flushed = 0;  // on disk, counted in the files' "Frames:"
  std::uint64_t rejected = 0;        // frames no take could hold (no header, too many takes)
  std::uint64_t overflow = 0;        // frames refused because the write queue was full
  std::uint64_t lost = 0;            // frames queued but not written (a write error)
  std::uint64_t queued_bytes = 0, queue_capacity_bytes = 0;
  double elapsed_s = 0.0;
  FixedText<160> error{};  // the last failure (refused start, no header, create, write)
  std::uint32_t take_count = 0;
  std::array<TakeStatus, Recorder::kMaxTakes> takes{};
};

// Why a connected stream counts as stalled.
enum class Stall : unsigned char {
  None,
  NoBytes,        // nothing arrived for Options::stall_threshold_s
  NoValidFrames,  // bytes keep arriving, but none made a valid frame
};

// A snapshot of everything the UI shows, published by the network thread at ~10 Hz and on
// every state change. Trivially copyable: it travels through a TripleBuffer.
struct ClientStatus {
  std::uint64_t snapshot = 0;  // increments with every publish
  ConnectionState state = ConnectionState::Idle;
  FixedText<160> reason{};       // human words: "connection refused", "retrying in 1.0 s", ...
  double retry_in_s = 0.0;       // Retrying: the delay before the next attempt
  std::int64_t retry_at_ns = 0;  // Retrying: steady clock of the next attempt (countdowns)
  FixedText<128> host{};
  std::uint16_t port = 0;  // UDP bound to port 0: the port the system picked
  Transport transport = Transport::Tcp;
  std::uint64_t connects = 0;  // successful connections (TCP) or binds (UDP)

  double frames_per_s = 0.0;  // over the last second
  double bytes_per_s = 0.0;
  std::uint64_t total_frames = 0;
  std::uint64_t total_bytes = 0;
  DecoderStats decoder{};             // bad frames by kind, detected format and count
  std::uint64_t overwritten = 0;      // published frames the consumer never took
  std::uint64_t dropped_avatars = 0;  // frames for an avatar index >= kMaxAvatars
  bool any_decode_error = false;      // the last bad piece of the stream, for the UI
  DecodeError last_decode_error = DecodeError::Garbage;
  std::uint64_t last_decode_error_offset = 0;  // byte offset in the connection's stream

  WireFormat format = WireFormat::Unknown;  // of the last frame
  std::uint32_t value_count = 0;
  bool with_displacement = false;
  bool with_reference = false;
  std::array<AvatarInfo, kMaxAvatars> avatars{};

  std::int64_t last_frame_ns = 0;    // steady clock of the last frame (0: none yet)
  double since_last_frame_s = -1.0;  // at publish time; -1: no frame yet
  // Connected, but no frame for longer than Options::stall_threshold_s (since the last
  // frame, or since the connection if none came yet): the sender went quiet, or sends
  // what is no frame (`stall` tells which; bytes_since_frame counts the latter).
  bool stalled = false;
  Stall stall = Stall::None;
  std::uint64_t bytes_since_frame = 0;
  std::int64_t last_bytes_ns = 0;  // steady clock of the last bytes received

  // UDP: the sender addresses seen ("192.168.1.20:7012"), and datagrams refused by
  // ClientConfig::udp_from.
  static constexpr std::size_t kMaxSenders = 4;
  std::array<FixedText<64>, kMaxSenders> udp_senders{};
  std::uint32_t udp_sender_count = 0;
  std::uint64_t udp_refused = 0;

  RecorderStatus recorder{};

  // Network health of avatar 0: inter-arrival times in ms, oldest first, `arrival_count`
  // of them valid; late = more than 1.5x the median; missing = skipped binary indices.
  std::array<float, kArrivalHistory> inter_arrival_ms{};
  std::uint32_t arrival_count = 0;
  double median_inter_arrival_ms = 0.0;
  std::uint64_t late_frames = 0;
  std::uint64_t missing_frames = 0;
};

class StreamClient {
 public:
  struct Options {
    ClientConfig config;
    bool connect_on_start = true;
    // Called on the network thread for every decoded frame (receive_time_ns stamped),
    // including frames of avatars beyond kMaxAvatars. Must outlive the client.
    FrameSink* tap = nullptr;
    double status_interval_s = 0.1;
    double backoff_initial_s = 0.25;
    double backoff_max_s = 5.0;
    std::size_t read_buffer_bytes = 64 * 1024;
    double stall_threshold_s = 1.0;  // ClientStatus::stalled after this long without a frame
    Recorder::Options recorder;      // flush interval, write queue bound, sync interval
  };

  StreamClient();
  explicit StreamClient(Options options);
  ~StreamClient();  // stops the recording (final patch), closes, joins the thread
  StreamClient(const StreamClient&) = delete;
  StreamClient& operator=(const StreamClient&) = delete;

  // Control, from any thread: each call posts a request to the network thread.
  void connect(const ClientConfig& config);  // (re)connect to a new endpoint
  void reconnect();                          // drop the connection, connect again now
  void disconnect();                         // Idle until connect()
  // Starts recording every avatar (see Recorder); a refusal (an existing file without
  // overwrite, a missing folder) shows in RecorderStatus::error.
  void start_recording(RecordRequest request);
  // Closes every take; RecorderStatus::finishing until the writer has closed them.
  void stop_recording();

  // Consumer side, for ONE thread (the render thread): lock-free, no allocation.
  // Takes the newest frame of `avatar` if a new one arrived since the last take.
  bool take_frame(std::size_t avatar);
  // The frame last taken for `avatar` (value_count 0 before the first).
  const Frame& frame(std::size_t avatar) const;
  // Takes the newest status snapshot (if any) and returns it.
  const ClientStatus& status();
  // take_frame() and status() move the triple buffers' read index, so the first thread
  // that calls either owns them: a call from another thread aborts with a message. After
  // that thread is gone (joined), this hands the client to the next caller.
  void release_consumer();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Steady-clock nanoseconds, the time base of receive_time_ns.
std::int64_t steady_now_ns();

}  // namespace mocap
