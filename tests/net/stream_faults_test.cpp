// Faults on a real loopback connection: a sender that is not there yet, one that dies in
// the middle of a frame, garbage, an endless line, a wrong count, skipped frame indices.
// Each checks the counted error and that the stream recovers.
#include <doctest/doctest.h>

#include <cstring>

#include "net_test_support.h"
#include "stream/net/stream_server.h"

using namespace mocap;
using namespace mocap::test;

namespace {
std::vector<float> frame_values(std::size_t count, float seed) {
  std::vector<float> v(count);
  for (std::size_t i = 0; i < count; ++i) v[i] = seed + 0.001f * static_cast<float>(i);
  return v;
}
}  // namespace

TEST_CASE("sender not running at start: the client retries, then connects when it comes up") {
  const std::uint16_t port = free_port();
  FrameCollector tap;
  StreamClient client(client_options(port, &tap));
  REQUIRE(wait_status(client, [](const ClientStatus& s) {
    return s.state == ConnectionState::Retrying && s.retry_in_s > 0.0;
  }));
  CHECK(std::string(client.status().reason.data()).find("retrying in") != std::string::npos);
  // The delay doubles from 0.05 s up to the 0.2 s cap (0.05 + 0.1 + 0.2 s of attempts).
  REQUIRE(wait_status(
      client, [](const ClientStatus& s) { return s.retry_in_s > 0.19; }, 5.0));
  CHECK(client.status().retry_in_s < 0.21);
  CHECK(client.status().retry_at_ns > 0);
  CHECK(client.status().connects == 0);

  const Clip clip = make_synthetic_clip(180, 100, 1.0 / 120.0);
  ServerOptions so;
  so.port = port;
  so.rate_hz = 1000;
  so.wait_for_client = true;
  StreamServer server(clip, so);
  server.start();
  REQUIRE(wait_until([&] { return tap.size() >= 100; }, 5.0));
  CHECK(client.status().connects == 1);
  CHECK(client.status().decoder.errors_total() == 0);
}

TEST_CASE("sender killed mid-frame: Truncated counted, nothing before it lost, reconnects") {
  const std::uint16_t port = free_port();
  const auto one = encoded(frame_values(354, 1.0f), WireFormat::BinaryCurrent, 0);
  std::vector<std::uint8_t> first;  // 10 whole frames then half of the 11th
  for (std::uint32_t i = 0; i < 10; ++i) {
    const auto f = encoded(frame_values(354, static_cast<float>(i)), WireFormat::BinaryCurrent, i);
    first.insert(first.end(), f.begin(), f.end());
  }
  first.insert(first.end(), one.begin(), one.begin() + static_cast<std::ptrdiff_t>(one.size() / 2));

  FrameCollector tap;
  std::optional<StreamClient> client;
  {
    RawServer dying([&](asio::ip::tcp::socket& s, int) { write_bytes(s, first); }, port);
    client.emplace(client_options(port, &tap));
    REQUIRE(wait_status(*client, [](const ClientStatus& st) {
      return st.decoder.errors[static_cast<std::size_t>(DecodeError::Truncated)] == 1;
    }));
  }
  CHECK(tap.size() == 10);
  REQUIRE(wait_status(
      *client, [](const ClientStatus& st) { return st.state == ConnectionState::Retrying; }));
  // A new sender on the same port: the client comes back by itself.
  std::vector<std::uint8_t> second;
  for (std::uint32_t i = 0; i < 5; ++i) {
    const auto f =
        encoded(frame_values(354, 100.0f + static_cast<float>(i)), WireFormat::BinaryCurrent, i);
    second.insert(second.end(), f.begin(), f.end());
  }
  RawServer revived([&](asio::ip::tcp::socket& s, int) { write_bytes(s, second); }, port);
  REQUIRE(wait_until([&] { return tap.size() >= 15; }, 5.0));
  const auto items = tap.items();
  REQUIRE(items.size() == 15);
  for (std::size_t i = 0; i < 10; ++i) CHECK(items[i].values[0] == static_cast<float>(i));
  for (std::size_t i = 0; i < 5; ++i)
    CHECK(items[10 + i].values[0] == 100.0f + static_cast<float>(i));
  REQUIRE(wait_status(*client, [](const ClientStatus& st) { return st.connects == 2; }));
  const auto& st = client->status();
  CHECK(st.decoder.errors[static_cast<std::size_t>(DecodeError::Truncated)] == 1);
  CHECK(st.decoder.errors_total() == 1);
  CHECK(st.missing_frames == 0);  // the index restarts with the new sender
}

TEST_CASE("garbage between frames is counted and skipped - the frames around it arrive") {
  std::string text;
  const auto good = [](float seed) {
    const auto b = encoded(frame_values(180, seed), WireFormat::Text);
    return std::string(b.begin(), b.end());
  };
  text += good(1.0f);
  text += "this is no frame at all\r\n";
  text += good(2.0f);
  text += std::string("\x01\x02\x03\xff\xfe garbage", 14) + "\n";
  text += good(3.0f);
  const auto bin = encoded(frame_values(180, 4.0f), WireFormat::BinaryCurrent, 7);
  text.append(bin.begin(), bin.end());
  text +=
      "\xff\xdd junk that starts like a binary header but is not one..........................\n";
  text += good(5.0f);
  FrameCollector tap;
  RawServer server([&](asio::ip::tcp::socket& s, int) { write_text(s, text); });
  StreamClient client(client_options(server.port(), &tap));
  REQUIRE(wait_until([&] { return tap.size() >= 5; }, 5.0));
  REQUIRE(wait_status(client,
                      [](const ClientStatus& s) { return s.state == ConnectionState::Retrying; }));
  const auto items = tap.items();
  REQUIRE(items.size() == 5);
  for (std::size_t i = 0; i < 5; ++i) CHECK(items[i].values[0] == static_cast<float>(i + 1));
  const auto& s = client.status();
  CHECK(s.decoder.errors_total() >= 3);
  CHECK(s.decoder.errors[static_cast<std::size_t>(DecodeError::Garbage)] +
            s.decoder.errors[static_cast<std::size_t>(DecodeError::NotANumber)] +
            s.decoder.errors[static_cast<std::size_t>(DecodeError::BadHeader)] >=
        3);
  CHECK(s.any_decode_error);
}

TEST_CASE("an endless line is cut at the bound, counted, and the next frame decodes") {
  FrameCollector tap;
  RawServer server([&](asio::ip::tcp::socket& s, int) {
    const auto a = encoded(frame_values(180, 1.0f), WireFormat::Text);
    write_bytes(s, a);
    write_text(s, "0 Avatar00 ");
    const std::string chunk(64 * 1024, '7');
    for (int i = 0; i < 16; ++i) write_text(s, chunk);  // 1 MiB, no terminator
    write_text(s, " ||\r\n");
    const auto b = encoded(frame_values(180, 2.0f), WireFormat::Text);
    write_bytes(s, b);
  });
  StreamClient client(client_options(server.port(), &tap));
  REQUIRE(wait_until([&] { return tap.size() >= 2; }, 5.0));
  REQUIRE(wait_status(client,
                      [](const ClientStatus& s) { return s.state == ConnectionState::Retrying; }));
  const auto items = tap.items();
  REQUIRE(items.size() == 2);
  CHECK(items[1].values[0] == 2.0f);
  const auto& s = client.status();
  CHECK(s.decoder.errors[static_cast<std::size_t>(DecodeError::LineTooLong)] >= 1);
}

TEST_CASE("a frame with a wrong value count is counted - the stream goes on") {
  FrameCollector tap;
  RawServer server([&](asio::ip::tcp::socket& s, int) {
    write_bytes(s, encoded(frame_values(180, 1.0f), WireFormat::Text));
    write_bytes(s, encoded(frame_values(179, 9.0f), WireFormat::Text));
    write_bytes(s, encoded(frame_values(180, 2.0f), WireFormat::Text));
    write_bytes(s, encoded(frame_values(181, 9.0f), WireFormat::BinaryCurrent, 1));
    write_bytes(s, encoded(frame_values(354, 3.0f), WireFormat::BinaryCurrent, 2));
  });
  StreamClient client(client_options(server.port(), &tap));
  REQUIRE(wait_until([&] { return tap.size() >= 3; }, 5.0));
  REQUIRE(wait_status(client,
                      [](const ClientStatus& s) { return s.state == ConnectionState::Retrying; }));
  const auto items = tap.items();
  REQUIRE(items.size() == 3);
  CHECK(items[0].values[0] == 1.0f);
  CHECK(items[1].values[0] == 2.0f);
  CHECK(items[2].values[0] == 3.0f);
  const auto& s = client.status();
  CHECK(s.decoder.errors[static_cast<std::size_t>(DecodeError::WrongCount)] +
            s.decoder.errors[static_cast<std::size_t>(DecodeError::BadDataCount)] ==
        2);
}

TEST_CASE("skipped binary frame indices count as missing - frames beyond 8 avatars are dropped") {
  FrameCollector tap;
  RawServer server([&](asio::ip::tcp::socket& s, int) {
    for (std::uint32_t i : {0u, 1u, 2u, 5u, 6u, 10u})
      write_bytes(s,
                  encoded(frame_values(180, static_cast<float>(i)), WireFormat::BinaryCurrent, i));
    write_bytes(s, encoded(frame_values(180, 50.0f), WireFormat::BinaryCurrent, 0, 9));
  });
  StreamClient client(client_options(server.port(), &tap));
  REQUIRE(wait_until([&] { return tap.size() >= 7; }, 5.0));
  REQUIRE(wait_status(client,
                      [](const ClientStatus& s) { return s.state == ConnectionState::Retrying; }));
  const auto& s = client.status();
  CHECK(s.missing_frames == 2 + 3);
  CHECK(s.dropped_avatars == 1);
  CHECK(s.total_frames == 7);
  CHECK(s.avatars[0].frames == 6);
}

TEST_CASE("the client shuts down cleanly in every state") {
  // Connecting to a port nobody serves, then destroyed while retrying.
  {
    StreamClient c(client_options(free_port()));
    REQUIRE(
        wait_status(c, [](const ClientStatus& s) { return s.state == ConnectionState::Retrying; }));
  }
  // Destroyed while connected and receiving.
  const Clip clip = make_synthetic_clip(180, 10, 1.0 / 120.0);
  ServerOptions so;
  so.port = 0;
  so.loop = true;
  so.rate_hz = 1000;
  StreamServer server(clip, so);
  server.start();
  for (int i = 0; i < 3; ++i) {
    StreamClient c(client_options(server.port()));
    REQUIRE(wait_status(c, [](const ClientStatus& s) { return s.total_frames > 5; }));
  }
  // A sender that accepts and never writes.
  RawServer silent([](asio::ip::tcp::socket&, int) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  });
  {
    StreamClient c(client_options(silent.port()));
    REQUIRE(wait_status(
        c, [](const ClientStatus& s) { return s.state == ConnectionState::Connected; }));
  }
  CHECK(wait_until([&] { return server.clients() == 0; }, 5.0));
}
