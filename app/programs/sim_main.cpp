// mocap-stream-sim: a sender emulator that serves a .bvh clip as Axis Neuron does (TCP
// server, text or binary frames, optional UDP), for testing the viewer without a suit.
#include <CLI/CLI.hpp>
#include <atomic>
#include <charconv>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <thread>

#include "app/cli/command_docs.h"
#include "app/cli/exit_codes.h"
#include "stream/bvh/bvh_reader.h"
#include "stream/net/stream_server.h"
#include "stream/platform/file_io.h"
#include "stream/platform/process.h"

namespace {
std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) {
  g_stop = true;
}

// The command line's values; the server's options are filled in place.
struct SimCommandLine {
  std::string file, format = "text", udp;
  mocap::ServerOptions server;
};

void add_options(CLI::App& cli, SimCommandLine& c) {
  mocap::ServerOptions& o = c.server;
  cli.add_option("file", c.file, "the clip (.bvh); 180/354 values a frame for a Neuron stream")
      ->required();
  cli.add_option("--port", o.port, "TCP port to listen on (0: pick a free one and print it)");
  cli.add_option("--bind", o.bind, "address to listen on (default 127.0.0.1)");
  cli.add_option("--format", c.format, "text|binary|binary-old")
      ->check(CLI::IsMember({"text", "binary", "binary-old"}));
  cli.add_flag("--reference", o.reference, "prepend 6 zero reference values (186/360 values)");
  cli.add_option("--rate", o.rate_hz, "frames per second (default: the clip's frame time)")
      ->check(CLI::PositiveNumber);
  cli.add_flag("--loop", o.loop, "loop the clip");
  cli.add_option("--udp", c.udp, "also send every frame as a UDP datagram to HOST:PORT");
  cli.add_flag(
      "--no-tcp", [&o](std::int64_t) { o.tcp = false; }, "do not listen for TCP clients");
  cli.add_option("--avatars", o.avatars, "send N avatars (indices 0..N-1), motion offset in time")
      ->check(CLI::Range(1, 64));
  cli.add_option("--frames", o.frames,
                 "stop after N frames (default: the clip, or endless with --loop)");
  cli.add_option("--avatar-name", o.avatar_name, "avatar name (default Avatar00, Avatar01, ...)");
  cli.add_flag("--wait", o.wait_for_client, "hold the first frame until a client connects");
}

// --udp HOST:PORT into the server's options; false for anything else.
bool parse_udp_target(const std::string& udp, mocap::ServerOptions& o) {
  const auto colon = udp.rfind(':');
  unsigned port = 0;
  const char* begin = udp.data() + (colon == std::string::npos ? 0 : colon + 1);
  const auto [end, ec] = std::from_chars(begin, udp.data() + udp.size(), port);
  if (colon == std::string::npos || colon == 0 || ec != std::errc{} ||
      end != udp.data() + udp.size() || port == 0 || port > 65535)
    return false;
  o.udp_host = udp.substr(0, colon);
  o.udp_port = static_cast<std::uint16_t>(port);
  return true;
}

// Serves `clip` until it is done or a signal stops it; the exit code.
int serve(mocap::Clip clip, const mocap::ServerOptions& o, const std::string& format) {
  const std::size_t values = clip.skeleton.values_per_frame + (o.reference ? 6 : 0);
  const bool neuron = values == 180 || values == 186 || values == 354 || values == 360;

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
#ifdef SIGPIPE
  std::signal(SIGPIPE, SIG_IGN);
#endif
  mocap::StreamServer server(std::move(clip), o);
  try {
    server.start();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mocap-stream-sim: %s\n", e.what());
    return mocap::app::kExitFailed;
  }
  if (o.tcp)
    std::printf("listening on %s:%u (tcp), ", o.bind.c_str(), static_cast<unsigned>(server.port()));
  if (!o.udp_host.empty())
    std::printf("sending to %s:%u (udp), ", o.udp_host.c_str(), static_cast<unsigned>(o.udp_port));
  std::printf("%s, %zu values a frame%s, %.6g Hz, %d avatar(s)%s\n", format.c_str(), values,
              neuron ? "" : " (not a Neuron layout: the receiver needs the matching header)",
              server.rate_hz(), o.avatars, o.loop ? ", looping" : "");
  std::printf("port %u\n", static_cast<unsigned>(server.port()));
  std::fflush(stdout);

  while (!g_stop && !server.wait_done(0.1)) {
  }
  const std::uint64_t sent = server.frames_sent();
  server.stop();
  std::printf("sent %llu frames per avatar\n", static_cast<unsigned long long>(sent));
  return mocap::app::kExitDone;  // a signal is how a looping server is meant to stop
}

}  // namespace

int main(int argc, char** argv) {
  mocap::platform::prepare_process(argc, argv);
  SimCommandLine c;
  c.server.port = 7001;
  CLI::App cli{"mocap-stream-sim: serve a .bvh clip as a Perception Neuron (Axis Neuron) stream"};
  cli.allow_windows_style_options(false);  // "/work/take.bvh" is a path, not an option
  add_options(cli, c);
  cli.footer(mocap::app::exit_status_help(false));  // Ctrl+C is how it is meant to stop
  if (mocap::app::print_docs_if_asked(argc, argv, mocap::app::sim_command_doc(cli)))
    return mocap::app::kExitDone;
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return mocap::app::parse_error_exit(cli, e);
  }
  mocap::ServerOptions& o = c.server;
  o.format = c.format == "binary"       ? mocap::WireFormat::BinaryCurrent
             : c.format == "binary-old" ? mocap::WireFormat::BinaryOld
                                        : mocap::WireFormat::Text;
  if (!c.udp.empty() && !parse_udp_target(c.udp, o)) {
    std::fprintf(stderr, "mocap-stream-sim: --udp expects HOST:PORT, got '%s'\n", c.udp.c_str());
    return mocap::app::kExitUsage;
  }
  o.log = [](const std::string& line) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  };
  mocap::Clip clip;
  try {
    // Text frames carry each value exactly as the file writes it; binary ones its floats.
    mocap::BvhReadOptions read;
    read.keep_motion_text = o.format == mocap::WireFormat::Text;
    clip = mocap::read_bvh_file(mocap::platform::utf8_path(c.file), read);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mocap-stream-sim: %s\n", e.what());
    return mocap::app::kExitFailed;
  }
  return serve(std::move(clip), o, c.format);
}
