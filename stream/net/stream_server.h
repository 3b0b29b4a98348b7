// The sender emulator: serves a clip as Axis Neuron does (the sender is the TCP server,
// every connected client gets the stream), optionally also to a UDP destination.
// Used by mocap-stream-sim, by mocap-viewer --demo (in-process) and by the tests.
#pragma once
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>

#include "stream/model/frame.h"
#include "stream/model/skeleton.h"

namespace mocap {

struct ServerOptions {
  std::string bind = "127.0.0.1";
  std::uint16_t port = 7001;  // 0: pick a free port (see StreamServer::port())
  bool tcp = true;            // listen for TCP clients
  std::string udp_host;       // non-empty: also send every frame as a datagram here
  std::uint16_t udp_port = 0;
  // Text, BinaryCurrent or BinaryOld. Text sends a clip's motion text (Clip::motion_text,
  // a file's tokens as written) when it has one and no before_encode is set; otherwise the
  // floats, shortest round-trip. Binary sends the floats.
  WireFormat format = WireFormat::Text;
  bool reference = false;        // prepend 6 zero reference values (180 -> 186, 354 -> 360)
  double rate_hz = 0.0;          // 0: the clip's rate (1 / frame_time, 60 if unknown)
  bool unpaced = false;          // as fast as the clients take it (back-pressure), for tests
  bool loop = false;             // loop the clip (frames continue counting)
  std::uint64_t frames = 0;      // stop after this many frames per avatar (0: clip length, or
                                 // endless with loop)
  int avatars = 1;               // avatar indices 0..N-1, motion offset in time
  std::string avatar_name;       // empty: Avatar00, Avatar01, ...; else NAME (NAME00.. if N>1)
  bool wait_for_client = false;  // hold frame 0 until a TCP client is connected
  int wait_for_clients = 1;      // ... until this many are (with wait_for_client)
  // After the last frame: close every client once its data is written.
  bool close_when_done = true;
  std::size_t max_pending_bytes = 8 * 1024 * 1024;  // a client further behind is dropped
  // One line per client connect/disconnect and per notable event; called on the server
  // thread. Empty: silent.
  std::function<void(const std::string&)> log;
  // Called on the server thread with the values just before a frame is encoded (the
  // latency benchmark stamps a send time into them). May modify them.
  std::function<void(std::uint32_t avatar, std::uint64_t frame, std::span<float> values)>
      before_encode;
  // Called on the server thread after a frame's bytes were handed to every client socket.
  std::function<void(std::uint64_t frame)> after_send;
};

// A synthetic clip of a Neuron layout: smooth motion (every angle a sine of its own phase,
// values with all their float digits), for the demo fallback, tests and benchmarks.
Clip make_synthetic_clip(std::size_t values_per_frame, std::size_t frames, double frame_time);

class StreamServer {
 public:
  StreamServer(Clip clip, ServerOptions options);
  ~StreamServer();  // stop()
  StreamServer(const StreamServer&) = delete;
  StreamServer& operator=(const StreamServer&) = delete;

  // Binds and starts the server thread. Throws std::runtime_error if the port cannot be
  // bound or the clip cannot be sent (no frames, too many values).
  void start();
  // Stops sending, closes every socket, joins. Idempotent.
  void stop();
  // Blocks until every frame was sent (and clients closed if close_when_done) or stop().
  // Returns true when done, false on timeout (seconds < 0: no timeout).
  bool wait_done(double seconds = -1.0);

  std::uint16_t port() const;         // the bound TCP port (valid after start)
  std::size_t clients() const;        // connected TCP clients
  std::uint64_t frames_sent() const;  // per avatar
  std::uint64_t clients_accepted() const;
  double rate_hz() const;  // the effective rate

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mocap
