// mocap-viewer --headless --connect HOST:PORT [--record OUT.bvh] [--duration S]: receives
// (and records every avatar) without a window, then prints what arrived and one line per
// take file. Done only if a frame arrived and every take was written, closed and holds one.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <thread>

#include "app/cli/exit_codes.h"
#include "app/cli/viewer_options.h"
#include "app/session/demo_source.h"
#include "stream/bvh/bvh_reader.h"
#include "stream/model/neuron_skeleton.h"
#include "stream/net/stream_client.h"
#include "stream/net/stream_server.h"
#include "stream/platform/file_io.h"
#include "stream/platform/interrupt.h"

namespace mocap::app {

namespace {
using ull = unsigned long long;

void print_decoder_errors(const DecoderStats& d, std::FILE* out) {
  std::fprintf(out, "bad frames: %llu", static_cast<ull>(d.errors_total()));
  for (std::size_t k = 0; k < kDecodeErrorKinds; ++k) {
    const auto kind = static_cast<DecodeError>(k);
    std::fprintf(out, "%s%s: %llu", k == 0 ? " (" : ", ", std::string(to_string(kind)).c_str(),
                 static_cast<ull>(d.errors[k]));
  }
  std::fprintf(out, "); bytes discarded: %llu", static_cast<ull>(d.discarded_bytes));
  if (d.named_frames > 0)
    std::fprintf(out, "; frames named, not numbered: %llu", static_cast<ull>(d.named_frames));
  std::fprintf(out, "\n");
}

// The connection's words as they change, and the stall and recording errors.
struct Progress {
  ConnectionState state = ConnectionState::Idle;
  std::string reason, record_error;
  Stall stall = Stall::None;
  std::uint32_t takes = 0;

  void report(const ClientStatus& s) {
    if (s.state != state || reason != s.reason.data()) {
      state = s.state;
      reason = s.reason.data();
      std::fprintf(stderr, "mocap-viewer: %s: %s\n", std::string(to_string(s.state)).c_str(),
                   s.reason.data());
    }
    if (s.stall != stall) {  // connected, but the sender went quiet (or resumed)
      stall = s.stall;
      if (s.stall == Stall::NoBytes)
        std::fprintf(stderr, "mocap-viewer: stalled: no bytes for %.1f s\n",
                     s.since_last_frame_s > 0 ? s.since_last_frame_s : 1.0);
      else if (s.stall == Stall::NoValidFrames)
        std::fprintf(stderr,
                     "mocap-viewer: stalled: bytes arriving but no valid frame for %.1f s "
                     "(%llu bytes)\n",
                     s.since_last_frame_s > 0 ? s.since_last_frame_s : 1.0,
                     static_cast<ull>(s.bytes_since_frame));
      else
        std::fprintf(stderr, "mocap-viewer: frames again\n");
    }
    for (; takes < s.recorder.take_count; ++takes)
      std::fprintf(stderr, "mocap-viewer: recording avatar %u (%u values) to %s\n",
                   s.recorder.takes[takes].avatar, s.recorder.takes[takes].value_count,
                   s.recorder.takes[takes].path.data());
    if (record_error != s.recorder.error.data()) {
      record_error = s.recorder.error.data();
      if (!record_error.empty())
        std::fprintf(stderr, "mocap-viewer: recording: %s\n", record_error.c_str());
    }
  }
};

// Stops receiving, then the recording, and waits until the writer has closed every take.
// Disconnecting first makes the summary's "received" count the frames that arrived while
// the take ran, not those that came while the writer was closing it.
ClientStatus finish_recording(StreamClient& client, bool recording) {
  client.disconnect();
  if (recording) client.stop_recording();
  const ClientStatus* s = &client.status();
  const std::uint64_t asked_at = s->snapshot;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    s = &client.status();
    if (s->snapshot > asked_at && s->state == ConnectionState::Idle && !s->recorder.recording &&
        !s->recorder.finishing)
      break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return *s;
}

// One line per take file, then why the recording failed if it did. True if all is well.
bool print_takes(const RecorderStatus& r) {
  bool ok = r.error[0] == '\0' && r.take_count > 0 && r.rejected == 0;
  for (std::uint32_t i = 0; i < r.take_count; ++i) {
    const TakeStatus& t = r.takes[i];
    if (t.created && t.frames_on_disk > 0) {
      char rate[96];
      if (t.rate_measured)
        std::snprintf(rate, sizeof rate, "%.6g Hz measured", 1.0 / t.frame_time);
      else
        std::snprintf(rate, sizeof rate, "rate not measured: written as %.6g Hz",
                      1.0 / t.frame_time);
      std::printf("recorded %llu frames to %s (avatar %u%s%s, %u values, frame time %.9g s, %s)\n",
                  static_cast<ull>(t.frames_on_disk), t.path.data(), t.avatar,
                  t.part > 1 ? ", part " : "", t.part > 1 ? std::to_string(t.part).c_str() : "",
                  t.value_count, t.frame_time, rate);
      if (t.rate_changed)
        std::printf("the rate of %s changed during the take: %.4g .. %.4g Hz (its Frame Time is "
                    "the take's mean)\n",
                    t.path.data(), t.slowest_hz, t.fastest_hz);
    }
    if (t.part > 1)
      std::printf("avatar %u changed its layout to %u values: a new take, %s\n", t.avatar,
                  t.value_count, t.path.data());
    if (t.overflow > 0)
      std::printf("recording failed: %llu frames of %s refused: the write queue was full\n",
                  static_cast<ull>(t.overflow), t.path.data());
    if (t.lost > 0 || t.frames_on_disk != t.frames)
      std::printf("recording failed: %llu of %llu frames not written to %s\n",
                  static_cast<ull>(t.frames - t.frames_on_disk), static_cast<ull>(t.frames),
                  t.path.data());
    if (t.error[0] != '\0') std::printf("recording failed: %s\n", t.error.data());
    ok = ok && t.ok();
  }
  if (r.take_count == 0 && r.error[0] == '\0')
    std::printf("recording failed: no valid frame arrived; no file written\n");
  else if (r.error[0] != '\0')
    std::printf("recording failed: %s\n", r.error.data());
  if (r.rejected > 0)
    std::printf("recording failed: %llu frames had no take (see the error above)\n",
                static_cast<ull>(r.rejected));
  return ok;
}

void print_summary(const ClientStatus& s) {
  std::printf(
      "received %llu frames (%llu bytes) from %s:%u, format %s, %u values; %llu connect(s)\n",
      static_cast<ull>(s.total_frames), static_cast<ull>(s.total_bytes), s.host.data(),
      static_cast<unsigned>(s.port), std::string(to_string(s.format)).c_str(), s.value_count,
      static_cast<ull>(s.connects));
  print_decoder_errors(s.decoder, stdout);
  std::printf("late frames: %llu, missing frames: %llu, frames for avatars >= %zu: %llu\n",
              static_cast<ull>(s.late_frames), static_cast<ull>(s.missing_frames), kMaxAvatars,
              static_cast<ull>(s.dropped_avatars));
  for (std::uint32_t i = 0; i < s.udp_sender_count; ++i)
    std::printf("UDP sender: %s\n", s.udp_senders[i].data());
  if (s.udp_refused > 0)
    std::printf("UDP datagrams refused (not from --udp-from): %llu\n",
                static_cast<ull>(s.udp_refused));
}

// The summary and the takes; failed when no frame arrived (said last, in one line) or a
// take failed.
int report_end(const ClientStatus& s, const ClientConfig& config, bool recording) {
  print_summary(s);
  const bool ok = !recording || print_takes(s.recorder);
  std::fflush(stdout);
  if (s.total_frames == 0) {
    std::fprintf(stderr, "mocap-viewer: no frame arrived from %s:%u\n", config.host.c_str(),
                 static_cast<unsigned>(config.port));
    return kExitFailed;
  }
  return ok ? kExitDone : kExitFailed;
}

}  // namespace

int run_headless_record(const ViewerOptions& o) {
  ClientConfig config;
  if (o.udp) config.transport = Transport::Udp;
  config.udp_from = o.udp_from;
  if (!o.connect.empty()) {
    const auto parsed = parse_endpoint(o.connect, config);
    if (!parsed) {
      std::fprintf(stderr, "mocap-viewer: --connect expects HOST:PORT, got '%s'\n",
                   o.connect.c_str());
      return kExitUsage;
    }
    config = *parsed;
  }

  RecordRequest request;
  request.path = o.record;
  request.overwrite = o.overwrite;
  request.fallback_frame_time = 1.0 / o.assumed_rate;
  request.order = o.view.order;
  request.variant = o.view.variant;
  if (!o.file.empty()) {  // a loaded header: the layout of a generic stream
    try {
      Clip clip = read_bvh_file(platform::utf8_path(o.file));
      if (!layout_for_value_count(clip.skeleton.values_per_frame))
        config.expected_values = clip.skeleton.values_per_frame;
      request.generic_header = std::move(clip.skeleton);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "mocap-viewer: %s\n", e.what());
      return kExitFailed;
    }
  }
  if (!o.record.empty()) {
    // Refused before connecting: an existing take, a missing folder.
    if (const std::string why = Recorder::refusal(request); !why.empty()) {
      const bool exists = why.find(" exists") != std::string::npos;
      std::fprintf(stderr, "mocap-viewer: %s%s\n", why.c_str(),
                   exists ? " (choose another name, or --overwrite)" : "");
      return kExitFailed;
    }
  }

  std::unique_ptr<StreamServer> demo;
  if (o.demo) {
    try {
      demo = start_demo_server(o.demo_avatars);  // the embedded demo clip, looping
    } catch (const std::exception& e) {
      std::fprintf(stderr, "mocap-viewer: cannot start the demo sender: %s\n", e.what());
      return kExitFailed;
    }
    config.host = "127.0.0.1";
    config.port = demo->port();
    config.transport = Transport::Tcp;
  }

  platform::catch_interrupts();
  StreamClient::Options options;
  options.config = config;
  options.connect_on_start = false;  // recording first: the first frame is in the take
  StreamClient client(options);
  if (!o.record.empty()) client.start_recording(request);
  client.connect(config);
  std::fprintf(stderr, "mocap-viewer: receiving from %s:%u (%s)%s%s\n", config.host.c_str(),
               static_cast<unsigned>(config.port), std::string(to_string(config.transport)).c_str(),
               o.record.empty() ? "" : ", recording to ", o.record.c_str());

  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(o.duration));
  Progress progress;
  while (!platform::interrupted() &&
         (o.duration <= 0.0 || std::chrono::steady_clock::now() < deadline)) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    progress.report(client.status());
  }

  const ClientStatus final_status = finish_recording(client, !o.record.empty());
  demo.reset();
  return report_end(final_status, config, !o.record.empty());
}

}  // namespace mocap::app
