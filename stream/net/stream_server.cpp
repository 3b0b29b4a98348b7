// StreamServer: one io_context thread accepts clients, paces frames on a steady schedule
// (timer deadlines start + k * period, so no drift) and writes every frame to every client.
#include "stream/net/stream_server.h"

#include <algorithm>
#include <asio.hpp>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <list>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

#include "stream/model/neuron_skeleton.h"
#include "stream/net/frame_encoder.h"

#ifdef _WIN32
#include <timeapi.h>  // Windows wakes timers on its 15.6 ms tick unless asked for 1 ms
#endif

namespace mocap {

namespace {
using tcp = asio::ip::tcp;
using udp = asio::ip::udp;
using Clock = std::chrono::steady_clock;
constexpr std::size_t kUnpacedChunk = 64 * 1024;  // bytes queued per client before waiting

std::string endpoint_text(const tcp::socket& s) {
  asio::error_code ec;
  const auto ep = s.remote_endpoint(ec);
  if (ec) return "?";
  return ep.address().to_string() + ":" + std::to_string(ep.port());
}
}  // namespace

Clip make_synthetic_clip(std::size_t values_per_frame, std::size_t frames, double frame_time) {
  Clip clip;
  if (const auto layout = layout_for_value_count(values_per_frame)) {
    clip.skeleton = neuron_skeleton(*layout);
  } else {  // a chain of 6-channel joints, enough to hold the count
    const std::vector<Channel> six{Channel::Xposition, Channel::Yposition, Channel::Zposition,
                                   Channel::Zrotation, Channel::Xrotation, Channel::Yrotation};
    std::size_t left = values_per_frame;
    for (int j = 0; left > 0; ++j) {
      std::vector<Channel> ch(
          six.begin(), six.begin() + static_cast<std::ptrdiff_t>(std::min<std::size_t>(6, left)));
      left -= ch.size();
      clip.skeleton.add_joint("Joint" + std::to_string(j), j - 1, {0.0f, j ? 10.0f : 0.0f, 0.0f},
                              std::move(ch));
    }
  }
  const std::size_t n = clip.skeleton.values_per_frame;
  clip.frame_time = frame_time;
  clip.frame_count = frames;
  clip.values.resize(n * frames);
  for (std::size_t f = 0; f < frames; ++f) {
    const double t = static_cast<double>(f) * (frame_time > 0 ? frame_time : 1.0 / 60.0);
    for (std::size_t v = 0; v < n; ++v) {
      const double phase = 0.37 * static_cast<double>(v);
      const double amplitude = v < 3 ? 5.0 : 20.0 + static_cast<double>(v % 7);
      double x = amplitude * std::sin(2.0 * 3.14159265358979 * 0.5 * t + phase);
      if (v == 1) x += 100.0;  // Hips height
      clip.values[f * n + v] = static_cast<float>(x);
    }
  }
  return clip;
}

struct StreamServer::Impl {
  struct Client {
    explicit Client(tcp::socket s) : socket(std::move(s)) {}
    tcp::socket socket;
    std::string peer;
    std::vector<std::uint8_t> pending, inflight;
    bool writing = false;
    bool dead = false;
    std::array<std::uint8_t, 256> sink{};  // what a client sends is read and ignored
  };

  Clip clip;
  ServerOptions options;
  asio::io_context io{1};
  tcp::acceptor acceptor{io};
  udp::socket udp_socket{io};
  udp::endpoint udp_target;
  asio::steady_timer timer{io};
  std::list<std::shared_ptr<Client>> clients;  // server thread only
  std::thread thread;

  std::size_t values_in = 0, values_out = 0, prefix = 0;
  // Text frames carry the clip's own motion text (a file's tokens as written), not floats.
  bool file_tokens = false;
  std::uint64_t total = 0;  // frames per avatar to send; 0 = endless
  std::uint64_t next_frame = 0;
  Clock::duration period{};
  Clock::time_point start_time;
  bool started = false, finished = false;
  std::vector<float> work;
  std::vector<std::uint8_t> batch, datagram;
  std::vector<std::string> names;

  std::atomic<std::uint16_t> bound_port{0};
  std::atomic<std::size_t> client_count{0};
  std::atomic<std::uint64_t> sent{0};
  std::atomic<std::uint64_t> accepted{0};
  double effective_rate = 0.0;

  std::mutex done_mutex;
  std::condition_variable done_cv;
  bool done = false;

  Impl(Clip c, ServerOptions o) : clip(std::move(c)), options(std::move(o)) {}

  void log(const std::string& line) {
    if (options.log) options.log(line);
  }

  void prepare() {
    values_in = clip.skeleton.values_per_frame;
    if (values_in == 0 || clip.frame_count == 0 ||
        clip.values.size() < clip.frame_count * values_in)
      throw std::runtime_error("the clip has no frames to send");
    prefix = options.reference ? 6 : 0;
    values_out = values_in + prefix;
    if (values_out > Frame::kMaxValues)
      throw std::runtime_error("the clip has " + std::to_string(values_out) +
                               " values a frame; at most " + std::to_string(Frame::kMaxValues) +
                               " can be sent");
    if (options.format != WireFormat::Text && options.format != WireFormat::BinaryCurrent &&
        options.format != WireFormat::BinaryOld)
      throw std::runtime_error("unknown wire format");
    if (options.avatars < 1 || options.avatars > 64)
      throw std::runtime_error("--avatars must be 1..64");
    work.assign(values_out, 0.0f);
    // A before_encode hook may change the values, which the file's text would not show.
    file_tokens =
        options.format == WireFormat::Text && clip.has_motion_text() && !options.before_encode;
    total = options.frames ? options.frames : (options.loop ? 0 : clip.frame_count);
    double rate = options.rate_hz;
    if (!(rate > 0.0)) rate = clip.frame_time > 0.0 ? 1.0 / clip.frame_time : 60.0;
    effective_rate = rate;
    period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate));
    for (int a = 0; a < options.avatars; ++a) {
      char name[48];
      if (options.avatar_name.empty())
        std::snprintf(name, sizeof name, "Avatar%02d", a);
      else if (options.avatars == 1)
        std::snprintf(name, sizeof name, "%s", options.avatar_name.c_str());
      else
        std::snprintf(name, sizeof name, "%s%02d", options.avatar_name.c_str(), a);
      names.emplace_back(name);
    }
    batch.reserve(kUnpacedChunk * 2);
  }

  void open() {
    asio::error_code ec;
    if (options.tcp) {
      const auto address = asio::ip::make_address(options.bind, ec);
      if (ec) throw std::runtime_error("cannot bind to '" + options.bind + "': not an IP address");
      const tcp::endpoint ep(address, options.port);
      acceptor.open(ep.protocol(), ec);
      if (!ec) acceptor.set_option(tcp::acceptor::reuse_address(true), ec);
      if (!ec) acceptor.bind(ep, ec);
      if (!ec) acceptor.listen(asio::socket_base::max_listen_connections, ec);
      if (ec)
        throw std::runtime_error("cannot listen on " + options.bind + ":" +
                                 std::to_string(options.port) + ": " + ec.message());
      bound_port = acceptor.local_endpoint().port();
    }
    if (!options.udp_host.empty()) {
      const auto address = asio::ip::make_address(options.udp_host, ec);
      if (ec)
        throw std::runtime_error("UDP destination '" + options.udp_host + "' is not an IP address");
      udp_target = udp::endpoint(address, options.udp_port);
      udp_socket.open(udp_target.protocol(), ec);
      if (ec) throw std::runtime_error("cannot open a UDP socket: " + ec.message());
    }
  }

  // ---- clients ----------------------------------------------------------------------

  void accept() {
    acceptor.async_accept([this](const asio::error_code& ec, tcp::socket socket) {
      if (ec) {
        if (ec == asio::error::operation_aborted || !acceptor.is_open()) return;
        log(std::string("accept failed: ") + ec.message());
        return accept();
      }
      asio::error_code ignored;
      socket.set_option(tcp::no_delay(true), ignored);
      auto c = std::make_shared<Client>(std::move(socket));
      c->peer = endpoint_text(c->socket);
      c->pending.reserve(kUnpacedChunk * 2);
      c->inflight.reserve(kUnpacedChunk * 2);
      clients.push_back(c);
      ++accepted;
      client_count = clients.size();
      log("client " + c->peer + " connected (" + std::to_string(clients.size()) + " connected)");
      watch(c);
      if (!started && options.wait_for_client &&
          static_cast<int>(clients.size()) >= options.wait_for_clients)
        begin();
      if (finished) finish_client(c);
      accept();
    });
  }

  // Reads (and ignores) what the client sends, to see it go away.
  void watch(const std::shared_ptr<Client>& c) {
    c->socket.async_read_some(
        asio::buffer(c->sink), [this, c](const asio::error_code& ec, std::size_t) {
          if (c->dead) return;
          if (ec)
            return drop(c, ec == asio::error::eof ? std::string("disconnected")
                                                  : "disconnected (" + ec.message() + ")");
          watch(c);
        });
  }

  void drop(const std::shared_ptr<Client>& c, const std::string& why) {
    if (c->dead) return;
    c->dead = true;
    asio::error_code ignored;
    c->socket.close(ignored);
    clients.remove(c);
    client_count = clients.size();
    log("client " + c->peer + " " + why + " (" + std::to_string(clients.size()) + " connected)");
    after_write_progress();
  }

  void queue(const std::shared_ptr<Client>& c, const std::vector<std::uint8_t>& bytes) {
    if (c->pending.size() + bytes.size() > options.max_pending_bytes)
      return drop(c, "dropped: it is more than " + std::to_string(options.max_pending_bytes) +
                         " bytes behind");
    c->pending.insert(c->pending.end(), bytes.begin(), bytes.end());
    write(c);
  }

  void write(const std::shared_ptr<Client>& c) {
    if (c->writing || c->dead || c->pending.empty()) return;
    std::swap(c->pending, c->inflight);
    c->writing = true;
    asio::async_write(c->socket, asio::buffer(c->inflight),
                      [this, c](const asio::error_code& ec, std::size_t) {
                        c->writing = false;
                        c->inflight.clear();
                        if (c->dead) return;
                        if (ec) return drop(c, "disconnected (" + ec.message() + ")");
                        write(c);
                        after_write_progress();
                      });
  }

  void finish_client(const std::shared_ptr<Client>& c) {
    if (c->dead || c->writing || !c->pending.empty()) return;
    c->dead = true;
    asio::error_code ignored;
    c->socket.shutdown(tcp::socket::shutdown_send, ignored);
    c->socket.close(ignored);
    clients.remove(c);
    client_count = clients.size();
    log("client " + c->peer + " closed: all frames sent");
  }

  bool all_idle() const {
    return std::all_of(clients.begin(), clients.end(),
                       [](const auto& c) { return !c->writing && c->pending.empty(); });
  }

  void after_write_progress() {
    if (finished) return check_done();
    if (started && options.unpaced) {
      const bool room = std::all_of(clients.begin(), clients.end(), [](const auto& c) {
        return c->pending.size() < kUnpacedChunk;
      });
      if (room) asio::post(io, [this] { produce_unpaced(); });
    }
  }

  // ---- frames -----------------------------------------------------------------------

  void begin() {
    started = true;
    start_time = Clock::now();
    if (options.unpaced)
      asio::post(io, [this] { produce_unpaced(); });
    else
      schedule();
  }

  void schedule() {
    timer.expires_at(start_time + period * static_cast<Clock::rep>(next_frame));
    timer.async_wait([this](const asio::error_code& ec) {
      if (ec) return;
      send_frame();
      if (!finished) schedule();
    });
  }

  bool unpaced_busy = false;
  void produce_unpaced() {
    if (finished || unpaced_busy) return;
    unpaced_busy = true;
    // A bounded burst, so the io_context keeps serving accepts and disconnects.
    for (int i = 0; i < 256 && !finished; ++i) {
      const bool room = std::all_of(clients.begin(), clients.end(), [](const auto& c) {
        return c->pending.size() < kUnpacedChunk;
      });
      if (!room) break;
      send_frame();
    }
    unpaced_busy = false;
    if (!finished && (clients.empty() || all_idle())) asio::post(io, [this] { produce_unpaced(); });
  }

  void send_frame() {
    const std::uint64_t k = next_frame++;
    batch.clear();
    for (int a = 0; a < options.avatars; ++a) {
      const std::uint64_t shift = clip.frame_count * static_cast<std::uint64_t>(a) /
                                  static_cast<std::uint64_t>(options.avatars);
      const std::size_t src = static_cast<std::size_t>((k + shift) % clip.frame_count);
      std::fill_n(work.begin(), prefix, 0.0f);
      const auto values = clip.frame(src);
      std::copy(values.begin(), values.end(), work.begin() + static_cast<std::ptrdiff_t>(prefix));
      if (options.before_encode)
        options.before_encode(static_cast<std::uint32_t>(a), k, std::span<float>(work));
      EncodeOptions e;
      e.format = options.format;
      e.avatar_index = static_cast<std::uint32_t>(a);
      e.avatar_name = names[static_cast<std::size_t>(a)];
      e.with_reference = values_out == 186 || values_out == 360;
      e.with_displacement = values_out == 354 || values_out == 360;
      e.frame_index = static_cast<std::uint32_t>(k);
      const std::size_t before = batch.size();
      std::span<const float> floats(work);
      if (file_tokens) {
        e.text_values = clip.motion_line(src);
        floats = floats.first(prefix);  // only the reference zeros are printed
      }
      encode_frame(floats, e, batch);
      if (udp_socket.is_open()) {
        asio::error_code ignored;  // UDP is fire and forget, as Axis Neuron does it
        udp_socket.send_to(asio::buffer(batch.data() + before, batch.size() - before), udp_target,
                           0, ignored);
      }
    }
    // Copy first: queue() may drop a client, which edits the list.
    for (auto& c : std::vector<std::shared_ptr<Client>>(clients.begin(), clients.end()))
      queue(c, batch);
    sent = k + 1;
    if (options.after_send) options.after_send(k);
    if (total != 0 && next_frame >= total) {
      finished = true;
      check_done();
    }
  }

  void check_done() {
    if (options.close_when_done) {
      for (auto& c : std::vector<std::shared_ptr<Client>>(clients.begin(), clients.end()))
        finish_client(c);
      if (!clients.empty()) return;
      asio::error_code ignored;
      acceptor.close(ignored);
    }
    set_done();
  }

  void set_done() {
    std::lock_guard lock(done_mutex);
    if (!done) {
      done = true;
      done_cv.notify_all();
    }
  }

  void run() {
    if (acceptor.is_open()) accept();
    if (!options.wait_for_client || !options.tcp) begin();
    io.run();
    set_done();
  }
};

StreamServer::StreamServer(Clip clip, ServerOptions options)
    : impl_(std::make_unique<Impl>(std::move(clip), std::move(options))) {}

StreamServer::~StreamServer() {
  stop();
}

void StreamServer::start() {
  if (impl_->thread.joinable()) return;
  impl_->prepare();
  impl_->open();
#ifdef _WIN32
  timeBeginPeriod(1);  // paced frames at 120-1000 Hz, not in bursts of 15.6 ms
#endif
  impl_->thread = std::thread([impl = impl_.get()] { impl->run(); });
}

void StreamServer::stop() {
  if (!impl_->thread.joinable()) return;
  impl_->io.stop();
  impl_->thread.join();
#ifdef _WIN32
  timeEndPeriod(1);
#endif
  asio::error_code ignored;
  for (auto& c : impl_->clients) c->socket.close(ignored);
  impl_->clients.clear();
  impl_->client_count = 0;
  impl_->acceptor.close(ignored);
  impl_->udp_socket.close(ignored);
  impl_->set_done();
}

bool StreamServer::wait_done(double seconds) {
  std::unique_lock lock(impl_->done_mutex);
  if (seconds < 0) {
    impl_->done_cv.wait(lock, [&] { return impl_->done; });
    return true;
  }
  return impl_->done_cv.wait_for(lock, std::chrono::duration<double>(seconds),
                                 [&] { return impl_->done; });
}

std::uint16_t StreamServer::port() const {
  return impl_->bound_port;
}
std::size_t StreamServer::clients() const {
  return impl_->client_count;
}
std::uint64_t StreamServer::frames_sent() const {
  return impl_->sent;
}
std::uint64_t StreamServer::clients_accepted() const {
  return impl_->accepted;
}
double StreamServer::rate_hz() const {
  return impl_->effective_rate;
}

}  // namespace mocap
