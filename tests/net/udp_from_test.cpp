// --udp-from over real UDP sockets on loopback: datagrams from another source address are
// refused and counted, those from the named address decoded; the senders seen are listed.
#include <doctest/doctest.h>

#include <asio.hpp>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "child_process.h"
#include "net_test_support.h"
#include "stream/bvh/bvh_reader.h"
#include "test_support.h"

using namespace mocap;
using mocap::test::FrameCollector;
using mocap::test::wait_status;
using udp = asio::ip::udp;

namespace {

// One text frame of 354 values whose first value is `marker` (tells the senders apart).
std::vector<std::uint8_t> datagram(float marker) {
  std::vector<float> values(354, 1.5f);
  values[0] = marker;
  std::vector<std::uint8_t> out;
  encode_frame(values, EncodeOptions{}, out);
  return out;
}

// A UDP socket bound to `address` (port chosen by the system); false if the address cannot
// be bound here (no 127.0.0.2 route, IPv6 off), so the caller can say it skipped.
bool bind_sender(udp::socket& s, const char* address) {
  asio::error_code ec;
  const udp::endpoint ep(asio::ip::make_address(address), 0);
  s.open(ep.protocol(), ec);
  if (!ec) s.bind(ep, ec);
  return !ec;
}

// The source address a datagram sent from `from` arrives with on 127.0.0.1, or "" if none
// arrives within a second.
std::string arrives_from(udp::socket& from) {
  asio::io_context io;
  udp::socket probe(io, udp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  probe.non_blocking(true);
  const char byte = 'p';
  from.send_to(asio::buffer(&byte, 1), probe.local_endpoint());
  char got = 0;
  udp::endpoint sender;
  for (int i = 0; i < 100; ++i) {
    asio::error_code ec;
    if (probe.receive_from(asio::buffer(&got, 1), sender, 0, ec) == 1 && !ec)
      return sender.address().to_string();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return "";
}

// `good` on 127.0.0.1 and `other` on 127.0.0.2; false (said) if 127.0.0.2 is not here, or
// if this system does not keep it as the source of a loopback datagram (Wine binds
// 127.0.0.2 but delivers its datagrams as from 127.0.0.1: nothing to tell apart there).
bool bind_good_and_other(udp::socket& good, udp::socket& other) {
  REQUIRE(bind_sender(good, "127.0.0.1"));
  if (!bind_sender(other, "127.0.0.2")) {
    MESSAGE("SKIPPED: cannot bind 127.0.0.2 here (no second loopback address)");
    return false;
  }
  const std::string source = arrives_from(other);
  if (source == "127.0.0.2") return true;
  MESSAGE("SKIPPED: a datagram sent from 127.0.0.2 arrives as from '"
          << source << "' here (Wine does this), so no source can be refused");
  return false;
}

StreamClient::Options udp_options(const char* bind, const char* from, FrameCollector* tap) {
  StreamClient::Options o;
  o.config.host = bind;
  o.config.port = 0;
  o.config.transport = Transport::Udp;
  o.config.udp_from = from;
  o.status_interval_s = 0.02;
  o.tap = tap;
  return o;
}

// Sends `n` datagrams from each socket, interleaved: markers 1000+i from `refused` (to
// `refused_to`), i from `accepted` (to `accepted_to`).
void send_both(udp::socket& refused, const udp::endpoint& refused_to, udp::socket& accepted,
               const udp::endpoint& accepted_to, int n) {
  for (int i = 0; i < n; ++i) {
    refused.send_to(asio::buffer(datagram(1000.0f + static_cast<float>(i))), refused_to);
    accepted.send_to(asio::buffer(datagram(static_cast<float>(i))), accepted_to);
  }
}

// Once `n` datagrams were refused and `n` decoded: the frames are exactly markers 0 .. n-1
// in order (none of the refused ones), and `accepted` is the one sender listed, shown as
// 127.0.0.1:PORT.
void check_filtered(StreamClient& client, FrameCollector& tap, int n, const udp::socket& accepted) {
  const auto want = static_cast<std::uint64_t>(n);
  REQUIRE(wait_status(client, [&](const ClientStatus& s) {
    return s.udp_refused == want && s.total_frames == want;
  }));
  const auto items = tap.items();
  REQUIRE(items.size() == static_cast<std::size_t>(n));
  int wrong = 0;
  for (int i = 0; i < n; ++i)
    if (items[static_cast<std::size_t>(i)].values[0] != static_cast<float>(i)) ++wrong;
  CHECK(wrong == 0);
  const ClientStatus& s = client.status();
  CHECK(s.decoder.errors_total() == 0);
  REQUIRE(s.udp_sender_count == 1);  // the refused sender is not listed as a source
  CHECK(std::string(s.udp_senders[0].data()) ==
        "127.0.0.1:" + std::to_string(accepted.local_endpoint().port()));
}

}  // namespace

TEST_CASE("UDP --udp-from 127.0.0.1: datagrams from 127.0.0.2 are refused and counted") {
  FrameCollector tap;
  StreamClient client(udp_options("127.0.0.1", "127.0.0.1", &tap));
  REQUIRE(wait_status(client, [](const ClientStatus& s) {
    return s.state == ConnectionState::Connected && s.port != 0;
  }));
  const udp::endpoint to(asio::ip::make_address("127.0.0.1"), client.status().port);
  asio::io_context io;
  udp::socket other(io), good(io);
  if (!bind_good_and_other(good, other)) return;
  constexpr int kFrames = 60;
  send_both(other, to, good, to, kFrames);
  check_filtered(client, tap, kFrames, good);

  // Without --udp-from both are accepted, and both are listed.
  FrameCollector all;
  StreamClient open_client(udp_options("127.0.0.1", "", &all));
  REQUIRE(wait_status(open_client, [](const ClientStatus& st) { return st.port != 0; }));
  const udp::endpoint open_to(to.address(), open_client.status().port);
  send_both(other, open_to, good, open_to, kFrames);
  REQUIRE(wait_status(open_client, [&](const ClientStatus& st) {
    return st.total_frames == 2 * kFrames && st.udp_sender_count == 2;
  }));
  CHECK(open_client.status().udp_refused == 0);
}

TEST_CASE("UDP on both stacks (::): --udp-from 127.0.0.1 accepts the IPv4 sender, refuses ::1") {
  FrameCollector tap;
  StreamClient client(udp_options("::", "127.0.0.1", &tap));
  if (!wait_status(
          client, [](const ClientStatus& s) { return s.state == ConnectionState::Connected; },
          3.0)) {
    MESSAGE("SKIPPED: cannot bind a dual-stack UDP socket here (IPv6 off)");
    return;
  }
  const std::uint16_t port = client.status().port;
  asio::io_context io;
  udp::socket v6(io), v4(io);
  REQUIRE(bind_sender(v4, "127.0.0.1"));
  if (!bind_sender(v6, "::1")) {
    MESSAGE("SKIPPED: no ::1 here (IPv6 off)");
    return;
  }
  send_both(v6, udp::endpoint(asio::ip::make_address("::1"), port), v4,
            udp::endpoint(asio::ip::make_address("127.0.0.1"), port), 40);
  check_filtered(client, tap, 40, v4);  // shown as 127.0.0.1, not ::ffff:127.0.0.1
}

TEST_CASE("mocap-viewer --headless --udp --udp-from: refused datagrams counted in the summary") {
  const auto app_dir = mocap::test::output_dir().parent_path().parent_path() / "app";
  const std::string viewer = mocap::test::program_path(app_dir, "mocap-viewer").string();
  if (!std::filesystem::exists(viewer)) {
    MESSAGE("SKIPPED: mocap-viewer not built in " << app_dir.string());
    return;
  }
  asio::io_context io;
  udp::socket other(io), good(io);
  if (!bind_good_and_other(good, other)) return;
  const auto take = mocap::test::output_dir() / "net" / "udp_from_take.bvh";
  std::filesystem::create_directories(take.parent_path());
  std::filesystem::remove(take);
  FILE* out = mocap::test::open_command(viewer +
                                        " --headless --connect 127.0.0.1:0 --udp --udp-from "
                                        "127.0.0.1 --duration 2.5 --record " +
                                        take.string() + " 2>&1");
  REQUIRE(out != nullptr);
  std::string log;
  unsigned port = 0;
  char line[512];
  while (port == 0 && std::fgets(line, sizeof line, out)) {
    log += line;
    if (const char* at = std::strstr(line, "listening on 127.0.0.1:"))
      std::sscanf(at, "listening on 127.0.0.1:%u", &port);
  }
  REQUIRE(port != 0);
  constexpr int kFrames = 50;
  const udp::endpoint to(asio::ip::make_address("127.0.0.1"), static_cast<std::uint16_t>(port));
  send_both(other, to, good, to, kFrames);
  while (std::fgets(line, sizeof line, out)) log += line;
  const int code = mocap::test::close_command(out);
  CAPTURE(log);
  CHECK(code == 0);
  CHECK(log.find("UDP datagrams refused (not from --udp-from): 50") != std::string::npos);
  CHECK(log.find("UDP sender: 127.0.0.1:" + std::to_string(good.local_endpoint().port())) !=
        std::string::npos);
  CHECK(log.find("UDP sender: 127.0.0.2") == std::string::npos);
  CHECK(log.find("recorded 50 frames to") != std::string::npos);
  const Clip back = read_bvh_file(take);
  REQUIRE(back.frame_count == kFrames);
  CHECK(back.frame(kFrames - 1)[0] == static_cast<float>(kFrames - 1));
}
