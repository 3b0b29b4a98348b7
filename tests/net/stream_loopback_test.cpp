// End to end over real loopback sockets: the emulator (StreamServer) -> StreamClient, every
// frame seen through the tap, in order and bit-exact, for every wire format and layout.
#include <doctest/doctest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <thread>
#include <vector>

#include "net_test_support.h"
#include "stream/net/stream_server.h"

using namespace mocap;
using namespace mocap::test;

namespace {

bool same_bits(std::span<const float> a, std::span<const float> b) {
  // memcmp must not get the null data() of an empty span.
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0);
}

struct Case {
  WireFormat format;
  std::size_t values;
  bool reference;
};

void run_case(const Case& c, std::size_t frames) {
  CAPTURE(to_string(c.format));
  CAPTURE(c.values);
  CAPTURE(c.reference);
  const Clip clip = make_synthetic_clip(c.values, frames, 1.0 / 120.0);
  ServerOptions so;
  so.port = 0;
  so.format = c.format;
  so.reference = c.reference;
  so.unpaced = true;
  so.wait_for_client = true;
  StreamServer server(clip, so);
  server.start();

  FrameCollector tap;
  StreamClient client(client_options(server.port(), &tap));
  REQUIRE(server.wait_done(30.0));
  REQUIRE(wait_until([&] { return tap.size() >= frames; }, 30.0));
  // The sender closed after the last frame: the client must have seen a clean end.
  REQUIRE(wait_status(client,
                      [](const ClientStatus& s) { return s.state == ConnectionState::Retrying; }));
  const auto items = tap.items();
  REQUIRE(items.size() == frames);
  const std::size_t prefix = c.reference ? 6 : 0;
  std::size_t bad = 0;
  for (std::size_t i = 0; i < frames; ++i) {
    const auto& it = items[i];
    if (it.values.size() != c.values + prefix) {
      ++bad;
      continue;
    }
    const bool zeros =
        std::all_of(it.values.begin(), it.values.begin() + static_cast<std::ptrdiff_t>(prefix),
                    [](float v) { return v == 0.0f; });
    const bool values_ok = zeros && same_bits(std::span(it.values).subspan(prefix), clip.frame(i));
    const bool index_ok =
        c.format != WireFormat::BinaryCurrent || (it.sender_index && it.frame_index == i);
    if (!values_ok || !index_ok || it.format != c.format || it.avatar != 0) ++bad;
  }
  CHECK(bad == 0);
  const ClientStatus& s = client.status();
  CHECK(s.decoder.errors_total() == 0);
  CHECK(s.total_frames == frames);
  CHECK(s.value_count == c.values + prefix);
  CHECK(s.format == c.format);
  CHECK(s.with_reference == c.reference);
  CHECK(s.with_displacement == (c.values == 354));
  CHECK(s.missing_frames == 0);
  CHECK(std::string(s.avatars[0].name.data()) == "Avatar00");
  // The render side sees the newest frame: the last one.
  REQUIRE(client.take_frame(0));
  CHECK(same_bits(client.frame(0).view().subspan(prefix), clip.frame(frames - 1)));
  CHECK(client.frame(0).receive_time_ns > 0);
  CHECK(s.overwritten > 0);  // 2000 unpaced frames, nobody took them
}

}  // namespace

TEST_CASE("emulator to client: text, binary and old binary, 180/186/354/360 values, every frame") {
  for (const Case& c :
       {Case{WireFormat::Text, 180, false}, Case{WireFormat::Text, 354, false},
        Case{WireFormat::Text, 354, true}, Case{WireFormat::BinaryCurrent, 180, false},
        Case{WireFormat::BinaryCurrent, 354, false}, Case{WireFormat::BinaryCurrent, 180, true},
        Case{WireFormat::BinaryOld, 180, false}, Case{WireFormat::BinaryOld, 354, true}})
    run_case(c, 2000);
}

TEST_CASE("paced at 240 Hz: the rate, the inter-arrival history and no late or missing frames") {
  // The sender's timer deadlines are start + k / 240 s, so it is never early; on a loaded
  // machine it can be late. The receive side is therefore checked against the sender's own
  // send stamps of this run (the same-run baseline), not against the wall clock.
  const Clip clip = make_synthetic_clip(180, 120, 1.0 / 240.0);
  constexpr std::size_t kFrames = 360;  // 1.5 s
  ServerOptions so;
  so.port = 0;
  so.format = WireFormat::BinaryCurrent;
  so.loop = true;
  so.frames = kFrames;
  so.wait_for_client = true;
  so.close_when_done = false;  // connected after the last frame: the history stays whole
  std::vector<std::atomic<std::int64_t>> sent(kFrames);
  so.after_send = [&](std::uint64_t k) {
    if (k < kFrames) sent[k].store(steady_now_ns(), std::memory_order_release);
  };
  StreamServer server(clip, so);
  server.start();
  FrameCollector tap;
  StreamClient client(client_options(server.port(), &tap));
  // The rate over the last second, polled while the frames come: it must read above 0 then.
  double peak_frames_per_s = 0.0;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (!server.wait_done(0.01) && std::chrono::steady_clock::now() < until)
    peak_frames_per_s = std::max(peak_frames_per_s, client.status().frames_per_s);
  REQUIRE(server.wait_done(0.0));
  REQUIRE(wait_until([&] { return tap.size() >= kFrames; }, 10.0));
  const auto items = tap.items();
  REQUIRE(items.size() == kFrames);
  const auto span_of = [](std::int64_t a, std::int64_t b) {
    return static_cast<double>(b - a) * 1e-9;
  };
  const double send_span_s = span_of(sent[0].load(), sent[kFrames - 1].load());
  const double recv_span_s = span_of(items.front().receive_time_ns, items.back().receive_time_ns);
  MESSAGE("sent over " << send_span_s << " s, received over " << recv_span_s
                       << " s (359 / 240 = " << 359.0 / 240.0 << " s)");
  // Paced, not as fast as possible: never ahead of the schedule (1 ms of timer slack).
  CHECK(send_span_s >= 359.0 / 240.0 - 0.001);
  // Each frame arrives after it was sent; the received span follows the sent one, within
  // what a descheduled thread can add at either end.
  CHECK(std::abs(recv_span_s - send_span_s) < 0.05 + 0.1 * send_span_s);
  // The first status published with every interval (the history holds 512) carries the
  // median of the final history: it is computed at the same tick.
  REQUIRE(
      wait_status(client, [](const ClientStatus& st) { return st.arrival_count == kFrames - 1; }));
  const ClientStatus s = client.status();
  // The intervals telescope to the received span (the tap's stamps are the client's own):
  // equal but for the rounding of each ~4 ms interval to a float (2^-24 relative).
  double sum_ms = 0.0;
  for (std::uint32_t i = 0; i < s.arrival_count; ++i) sum_ms += s.inter_arrival_ms[i];
  const double mean_recv_ms = sum_ms / s.arrival_count;
  const double mean_sent_ms = send_span_s * 1e3 / (kFrames - 1);
  MESSAGE("inter-arrival: median " << s.median_inter_arrival_ms << " ms, mean " << mean_recv_ms
                                   << " ms; sent every " << mean_sent_ms << " ms");
  CHECK(mean_recv_ms == doctest::Approx(recv_span_s * 1e3 / (kFrames - 1)).epsilon(1e-6));
  // The median the client publishes is the median of the history it publishes with it.
  std::vector<float> history(s.inter_arrival_ms.begin(),
                             s.inter_arrival_ms.begin() + s.arrival_count);
  std::nth_element(history.begin(), history.begin() + history.size() / 2, history.end());
  CHECK(s.median_inter_arrival_ms == doctest::Approx(history[history.size() / 2]));
  CHECK(s.missing_frames == 0);
  // Above 0 while frames came; 0 once a second (the rate's window) has passed without any.
  CHECK(peak_frames_per_s > 0.0);
  CHECK(wait_status(client, [](const ClientStatus& st) { return st.frames_per_s == 0.0; }));
}

TEST_CASE("several clients at once each get every frame - several avatars are told apart") {
  const Clip clip = make_synthetic_clip(354, 300, 1.0 / 120.0);
  ServerOptions so;
  so.port = 0;
  so.format = WireFormat::Text;
  so.avatars = 3;
  so.rate_hz = 1000;
  so.frames = 300;
  so.wait_for_client = true;
  so.wait_for_clients = 2;
  std::mutex log_mutex;
  std::vector<std::string> log;
  so.log = [&](const std::string& line) {
    std::lock_guard lock(log_mutex);
    log.push_back(line);
  };
  StreamServer server(clip, so);
  server.start();
  FrameCollector tap_a, tap_b;
  StreamClient a(client_options(server.port(), &tap_a));
  StreamClient b(client_options(server.port(), &tap_b));
  REQUIRE(server.wait_done(10.0));
  REQUIRE(wait_until([&] { return tap_a.size() >= 900 && tap_b.size() >= 900; }, 10.0));
  const auto retrying = [](const ClientStatus& s) { return s.state == ConnectionState::Retrying; };
  REQUIRE(wait_status(a, retrying));
  REQUIRE(wait_status(b, retrying));
  CHECK(server.clients_accepted() == 2);
  for (auto* tap : {&tap_a, &tap_b}) {
    // Avatars interleave 0,1,2,0,1,2..., each avatar's motion 100 frames after the last.
    const auto items = tap->items();
    REQUIRE(items.size() == 900);
    std::size_t bad = 0;
    for (std::size_t k = 0; k < 300; ++k)
      for (std::uint32_t av = 0; av < 3; ++av) {
        const auto& it = items[k * 3 + av];
        if (it.avatar != av || !same_bits(it.values, clip.frame((k + 100 * av) % 300))) ++bad;
      }
    CHECK(bad == 0);
  }
  REQUIRE(wait_status(a, [](const ClientStatus& s) { return s.avatars[2].frames == 300; }));
  const ClientStatus s = a.status();
  CHECK(std::string(s.avatars[0].name.data()) == "Avatar00");
  CHECK(std::string(s.avatars[1].name.data()) == "Avatar01");
  CHECK(std::string(s.avatars[2].name.data()) == "Avatar02");
  CHECK(!s.avatars[3].seen);
  REQUIRE(a.take_frame(2));
  CHECK(a.frame(2).avatar_index == 2);
  std::lock_guard lock(log_mutex);
  CHECK(std::count_if(log.begin(), log.end(), [](const std::string& l) {
          return l.find("connected (") != std::string::npos;
        }) >= 2);
}

TEST_CASE("connect() switches to another sender at run time - disconnect() goes idle") {
  const Clip clip = make_synthetic_clip(180, 50, 1.0 / 120.0);
  ServerOptions so;
  so.port = 0;
  so.rate_hz = 500;
  so.loop = true;
  so.avatar_name = "First";
  StreamServer first(clip, so);
  first.start();
  so.avatar_name = "Second";
  StreamServer second(clip, so);
  second.start();
  StreamClient client(client_options(first.port()));
  REQUIRE(wait_status(client, [](const ClientStatus& s) {
    return std::string(s.avatars[0].name.data()) == "First";
  }));
  ClientConfig c;
  c.port = second.port();
  client.connect(c);
  REQUIRE(wait_status(client, [](const ClientStatus& s) {
    return std::string(s.avatars[0].name.data()) == "Second";
  }));
  CHECK(client.status().connects == 2);
  client.disconnect();
  REQUIRE(
      wait_status(client, [](const ClientStatus& s) { return s.state == ConnectionState::Idle; }));
  const std::uint64_t frames = client.status().total_frames;
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  CHECK(wait_status(
      client, [&](const ClientStatus& s) { return s.total_frames == frames; }, 1.0));
  client.reconnect();
  REQUIRE(wait_status(client, [&](const ClientStatus& s) { return s.total_frames > frames + 10; }));
  // And over to UDP (a local port picked by the system), then back to TCP.
  ClientConfig u;
  u.transport = Transport::Udp;
  u.port = 0;
  client.connect(u);
  REQUIRE(wait_status(client, [](const ClientStatus& s) {
    return s.transport == Transport::Udp && s.state == ConnectionState::Connected && s.port != 0;
  }));
  CHECK(std::string(client.status().reason.data()).find("listening on") != std::string::npos);
  client.connect(c);
  REQUIRE(wait_status(client, [](const ClientStatus& s) {
    return s.transport == Transport::Tcp && s.state == ConnectionState::Connected;
  }));
}

TEST_CASE("UDP: a few hundred datagrams over loopback, every one decoded") {
  StreamClient::Options o = client_options(0);
  o.config.transport = Transport::Udp;
  FrameCollector tap;
  o.tap = &tap;
  StreamClient client(o);
  REQUIRE(wait_status(client, [](const ClientStatus& s) {
    return s.state == ConnectionState::Connected && s.port != 0;
  }));
  const std::uint16_t port = client.status().port;
  for (WireFormat format : {WireFormat::BinaryCurrent, WireFormat::Text}) {
    const std::size_t before = tap.size();
    const Clip clip = make_synthetic_clip(354, 300, 1.0 / 120.0);
    ServerOptions so;
    so.tcp = false;
    so.udp_host = "127.0.0.1";
    so.udp_port = port;
    so.format = format;
    so.rate_hz = 300;  // the socket buffer (rmem_max) must absorb a starved receiver
    StreamServer server(clip, so);
    server.start();
    REQUIRE(server.wait_done(10.0));
    REQUIRE(wait_until([&] { return tap.size() >= before + 300; }, 5.0));
    const auto items = tap.items();
    REQUIRE(items.size() == before + 300);
    std::size_t bad = 0;
    for (std::size_t i = 0; i < 300; ++i)
      if (!same_bits(items[before + i].values, clip.frame(i)) || items[before + i].format != format)
        ++bad;
    CHECK(bad == 0);
  }
  CHECK(client.status().decoder.errors_total() == 0);
}
