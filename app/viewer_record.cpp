// mocap-viewer --headless --connect HOST:PORT [--record OUT.bvh] [--duration S]: receives
// (and records) a live stream without a window, then prints what arrived.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <thread>

#include "app/demo_source.h"
#include "app/viewer_options.h"
#include "stream/bvh/bvh_reader.h"
#include "stream/model/neuron_skeleton.h"
#include "stream/net/stream_client.h"
#include "stream/net/stream_server.h"

namespace mocap::app {

namespace {
std::atomic<bool> g_interrupted{false};
extern "C" void on_interrupt(int) {
  g_interrupted = true;
}

void print_decoder_errors(const DecoderStats& d, std::FILE* out) {
  std::fprintf(out, "bad frames: %llu", static_cast<unsigned long long>(d.errors_total()));
  for (std::size_t k = 0; k < kDecodeErrorKinds; ++k) {
    const auto kind = static_cast<DecodeError>(k);
    std::fprintf(out, "%s%s: %llu", k == 0 ? " (" : ", ", std::string(to_string(kind)).c_str(),
                 static_cast<unsigned long long>(d.errors[k]));
  }
  std::fprintf(out, ")\n");
}
}  // namespace

int run_headless_record(const ViewerOptions& o) {
  ClientConfig config;
  if (o.udp) config.transport = Transport::Udp;
  if (!o.connect.empty()) {
    const auto parsed = parse_endpoint(o.connect, config);
    if (!parsed) {
      std::fprintf(stderr, "mocap-viewer: --connect expects HOST:PORT, got '%s'\n",
                   o.connect.c_str());
      return 2;
    }
    config = *parsed;
  }

  RecordRequest request;
  request.path = o.record;
  request.order = o.view.order;
  request.variant = o.view.variant;
  if (!o.file.empty()) {  // a loaded header: the layout of a generic stream
    try {
      Clip clip = read_bvh_file(o.file);
      if (!layout_for_value_count(clip.skeleton.values_per_frame))
        config.expected_values = clip.skeleton.values_per_frame;
      request.generic_header = std::move(clip.skeleton);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "mocap-viewer: %s\n", e.what());
      return 1;
    }
  }

  std::unique_ptr<StreamServer> demo;
  if (o.demo) {
    try {
      demo = start_demo_server(o.demo_avatars);  // the embedded demo clip, looping
    } catch (const std::exception& e) {
      std::fprintf(stderr, "mocap-viewer: cannot start the demo sender: %s\n", e.what());
      return 1;
    }
    config.host = "127.0.0.1";
    config.port = demo->port();
    config.transport = Transport::Tcp;
  }

  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  StreamClient::Options options;
  options.config = config;
  StreamClient client(options);
  if (!o.record.empty()) client.start_recording(request);
  std::fprintf(stderr, "mocap-viewer: receiving from %s:%u (%s)%s%s\n", config.host.c_str(),
               static_cast<unsigned>(config.port), std::string(to_string(config.transport)).c_str(),
               o.record.empty() ? "" : ", recording to ", o.record.c_str());

  const auto start = std::chrono::steady_clock::now();
  const auto deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                    std::chrono::duration<double>(o.duration));
  ConnectionState last_state = ConnectionState::Idle;
  std::string last_reason;
  std::string last_record_error;
  bool last_stalled = false;
  while (!g_interrupted && (o.duration <= 0.0 || std::chrono::steady_clock::now() < deadline)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    const ClientStatus& s = client.status();
    if (s.state != last_state || last_reason != s.reason.data()) {
      last_state = s.state;
      last_reason = s.reason.data();
      std::fprintf(stderr, "mocap-viewer: %s: %s\n", std::string(to_string(s.state)).c_str(),
                   s.reason.data());
    }
    if (s.stalled != last_stalled) {  // connected, but the sender went quiet (or resumed)
      last_stalled = s.stalled;
      if (s.stalled)
        std::fprintf(stderr, "mocap-viewer: stalled: no data for %.1f s\n",
                     s.since_last_frame_s > 0 ? s.since_last_frame_s : 1.0);
      else
        std::fprintf(stderr, "mocap-viewer: data again\n");
    }
    if (last_record_error != s.recorder.error.data()) {
      last_record_error = s.recorder.error.data();
      if (!last_record_error.empty())
        std::fprintf(stderr, "mocap-viewer: recording failed: %s\n", last_record_error.c_str());
    }
  }

  // Stop the recording on the network thread and wait until the snapshot says so.
  client.stop_recording();
  const auto stop_deadline = std::chrono::steady_clock::now() + std::chrono::seconds(3);
  const ClientStatus* s = &client.status();
  const std::uint64_t asked_at = s->snapshot;
  while (std::chrono::steady_clock::now() < stop_deadline) {
    s = &client.status();
    if (s->snapshot > asked_at && !s->recorder.recording && !s->recorder.waiting_for_layout) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const ClientStatus final_status = *s;
  demo.reset();

  const auto& d = final_status.decoder;
  std::printf(
      "received %llu frames (%llu bytes) from %s:%u, format %s, %u values; %llu connect(s)\n",
      static_cast<unsigned long long>(final_status.total_frames),
      static_cast<unsigned long long>(final_status.total_bytes), final_status.host.data(),
      static_cast<unsigned>(final_status.port), std::string(to_string(final_status.format)).c_str(),
      final_status.value_count, static_cast<unsigned long long>(final_status.connects));
  print_decoder_errors(d, stdout);
  std::printf("late frames: %llu, missing frames: %llu, frames for avatars >= %zu: %llu\n",
              static_cast<unsigned long long>(final_status.late_frames),
              static_cast<unsigned long long>(final_status.missing_frames), kMaxAvatars,
              static_cast<unsigned long long>(final_status.dropped_avatars));
  if (!o.record.empty()) {
    if (final_status.recorder.error[0] != '\0')
      std::printf("recording failed: %s\n", final_status.recorder.error.data());
    std::printf("recorded %llu frames to %s\n",
                static_cast<unsigned long long>(final_status.recorder.frames_written),
                o.record.c_str());
  }
  std::fflush(stdout);
  return 0;
}

}  // namespace mocap::app
