// Live wiring of mocap-viewer: received frames -> Scene (with sensor health), the client's
// status -> the Connection panel, the panel's requests -> the client.
#ifdef MOCAP_HAVE_VIEWER
#include "app/session/live_source.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <thread>

#include "app/session/demo_source.h"

namespace mocap::app {
namespace {

// Centre-line colour of each avatar (the sides stay warm / cool); none is red, magenta or
// the selection's yellow, which mean something else.
constexpr glm::vec3 kAvatarColours[kMaxAvatars] = {
    {0.82f, 0.82f, 0.80f}, {0.45f, 0.85f, 0.45f}, {0.80f, 0.70f, 0.55f}, {0.65f, 0.55f, 0.95f},
    {0.35f, 0.85f, 0.85f}, {0.95f, 0.60f, 0.75f}, {0.70f, 0.75f, 0.30f}, {0.55f, 0.70f, 0.95f}};

viewer::ConnectionView::State view_state(ConnectionState s) {
  using V = viewer::ConnectionView::State;
  switch (s) {
    case ConnectionState::Idle:
      return V::Disconnected;
    case ConnectionState::Connecting:
      return V::Connecting;
    case ConnectionState::Connected:
      return V::Connected;
    case ConnectionState::Retrying:
      return V::Retrying;
    case ConnectionState::Error:
      return V::Error;
  }
  return V::Disconnected;
}

// How many of the newest inter-arrival times the plot shows (about 5 s at 60 Hz).
constexpr std::size_t kPlotArrivals = 300;

}  // namespace

// ---------------------------------------------------------------------------------------
// LiveScene

LiveScene::LiveScene(const SensorHealthOptions& health) : health_options_(health) {}

bool LiveScene::apply(const Frame& frame, viewer::Scene& scene, NeuronVariant variant,
                      EulerOrder order) {
  const std::size_t index = frame.avatar_index;
  if (index >= kMaxAvatars) return false;
  Slot& slot = slots_[index];
  if (!slot.built || slot.value_count != frame.value_count || slot.variant != variant ||
      slot.order != order) {
    // A new avatar, layout, rotation order or name set: the BVH header this stream stands
    // for. The only allocating step, and it happens only on such a change.
    const auto layout = layout_for_value_count(frame.value_count, variant, order);
    if (!layout) return false;
    if (scene.avatars.size() <= index) scene.avatars.resize(index + 1);
    viewer::Avatar& av = scene.avatars[index];
    av.set_skeleton(neuron_skeleton(*layout));
    av.colour = kAvatarColours[index];
    av.health_checked = true;
    slot.health.emplace(*layout, health_options_);
    slot.built = true;
    slot.value_count = frame.value_count;
    slot.variant = variant;
    slot.order = order;
    slot.name.clear();
  }
  viewer::Avatar& av = scene.avatars[index];
  if (slot.name != frame.name() || av.name.empty()) {
    slot.name.assign(frame.name());
    if (slot.name.empty()) {
      char text[32];
      std::snprintf(text, sizeof text, "Avatar%02zu", index);
      av.name = text;
    } else {
      av.name = slot.name;
    }
  }
  av.set_values(frame.view());
  slot.health->feed(frame);
  std::fill(av.alerts.begin(), av.alerts.end(), viewer::JointAlert::None);
  if (av.neuron) {
    for (const std::size_t bone : slot.health->flagged()) {
      const int j = av.neuron->joint_of_bone[bone];
      if (j < 0) continue;
      av.alerts[static_cast<std::size_t>(j)] = slot.health->state(bone) == BoneHealth::Jump
                                                   ? viewer::JointAlert::Jump
                                                   : viewer::JointAlert::Frozen;
    }
  }
  return true;
}

void LiveScene::arrange(viewer::Scene& scene, bool side_by_side) {
  const std::size_t n = scene.avatars.size();
  float size = 0.0f;
  for (const viewer::Avatar& av : scene.avatars) size = std::max(size, av.scale);
  for (std::size_t i = 0; i < n; ++i) {
    const float slot = static_cast<float>(i) - 0.5f * static_cast<float>(n - 1);
    scene.avatars[i].offset =
        side_by_side ? glm::vec3(slot * 1.2f * size, 0.0f, 0.0f) : glm::vec3(0.0f);
  }
}

void LiveScene::fill_flags(viewer::ConnectionView& view, double now_s) const {
  std::size_t count = 0;
  bool any = false;
  for (const Slot& slot : slots_)
    if (slot.health) {
      any = true;
      count += slot.health->flagged().size();
    }
  view.sensor_health = any;
  view.sensor_flags.resize(count);
  std::size_t k = 0;
  for (std::size_t a = 0; a < slots_.size(); ++a) {
    const auto& health = slots_[a].health;
    if (!health) continue;
    for (const std::size_t bone : health->flagged()) {
      viewer::ConnectionView::SensorFlag& f = view.sensor_flags[k++];
      f.avatar = static_cast<int>(a);
      f.bone = static_cast<int>(bone);
      f.label.assign(health->label(bone));
      f.jump = health->state(bone) == BoneHealth::Jump;
      f.for_s = std::max(0.0, now_s - health->since(bone));
    }
  }
}

const SensorHealth* LiveScene::health(std::size_t avatar) const {
  if (avatar >= slots_.size() || !slots_[avatar].health) return nullptr;
  return &*slots_[avatar].health;
}

void LiveScene::reset() {
  for (Slot& slot : slots_) {
    slot.built = false;
    slot.health.reset();
  }
}

// ---------------------------------------------------------------------------------------
// LiveSource

LiveSource::LiveSource(const LiveOptions& options)
    : config_(options.config),
      takes_dir_(options.takes_dir),
      overwrite_(options.overwrite),
      assumed_rate_hz_(options.assumed_rate_hz),
      live_scene_(options.health) {
  if (options.demo_avatars > 0) {
    demo_ = start_demo_server(options.demo_avatars);
    config_.host = "127.0.0.1";
    config_.port = demo_->port();
    config_.transport = Transport::Tcp;
  }
  StreamClient::Options client_options;
  client_options.config = config_;
  client_options.connect_on_start = options.connect_on_start || demo_ != nullptr;
  client_ = std::make_unique<StreamClient>(client_options);
  drives_scene_ = take_over_ = client_options.connect_on_start;
}

LiveSource::~LiveSource() {
  client_.reset();  // stops a recording (final patch) before the sender goes
  demo_.reset();
}

std::string LiveSource::source_text() const {
  if (demo_ && config_.port == demo_->port() && config_.transport == Transport::Tcp) return "demo";
  return "live " + config_.host + ":" + std::to_string(config_.port) +
         (config_.transport == Transport::Udp ? " (UDP)" : "");
}

void LiveSource::connect_now() {
  client_->connect(config_);
  drives_scene_ = true;
  take_over_ = true;
}

void LiveSource::handle(const viewer::UiRequests& req, const viewer::ViewerSettings& settings) {
  if (req.host) config_.host = *req.host;
  if (req.port) config_.port = static_cast<std::uint16_t>(std::clamp(*req.port, 1, 65535));
  if (req.udp) config_.transport = *req.udp ? Transport::Udp : Transport::Tcp;
  if (req.disconnect) client_->disconnect();
  if (req.connect) connect_now();
  if (req.record_start) {
    RecordRequest r;
    r.path = req.record_path;
    r.overwrite = overwrite_;
    r.fallback_frame_time = 1.0 / assumed_rate_hz_;
    std::error_code ec;
    if (r.path.empty()) {  // no name given: a new one, never an existing take's
      if (!takes_dir_.empty()) std::filesystem::create_directories(takes_dir_, ec);
      r.path = new_take_path(takes_dir_.string(), std::time(nullptr));
    } else {
      r.path = typed_take_path(r.path, takes_dir_.string());
      if (!takes_dir_.empty() && std::filesystem::path(r.path).parent_path() == takes_dir_)
        std::filesystem::create_directories(takes_dir_, ec);
    }
    r.variant = settings.variant;
    r.order = settings.order;
    client_->start_recording(std::move(r));
  }
  if (req.record_stop) client_->stop_recording();
}

int LiveSource::update(viewer::Scene& scene, const viewer::ViewerSettings& settings,
                       viewer::ConnectionView& view) {
  const ClientStatus& status = client_->status();
  if (status.connects != connects_seen_) {
    // A new connection: the health history of the old one says nothing about it.
    connects_seen_ = status.connects;
    live_scene_.reset();
  }
  int applied = 0;
  if (drives_scene_) {
    for (std::size_t a = 0; a < kMaxAvatars; ++a) {
      if (!client_->take_frame(a)) continue;
      if (take_over_) {
        // The first live frame replaces what the scene showed (T-pose, a file).
        take_over_ = false;
        scene.avatars.clear();
        scene.selected_avatar = 0;
        scene.frame_count = scene.frame_index = 0;
        scene.playing = false;
        scene.clip = nullptr;  // no file behind the live avatars
        scene.source = source_text();
        live_scene_.reset();
      }
      if (live_scene_.apply(client_->frame(a), scene, settings.variant, settings.order)) ++applied;
    }
    if (applied) {
      LiveScene::arrange(scene, settings.avatars_side_by_side);
      const int count = static_cast<int>(scene.avatars.size());
      scene.selected_avatar = std::clamp(scene.selected_avatar, 0, std::max(count - 1, 0));
      if (count > 0 &&
          scene.selected_joint >=
              static_cast<int>(scene.avatars[static_cast<std::size_t>(scene.selected_avatar)]
                                   .skeleton.joints.size()))
        scene.selected_joint = -1;
    }
  }
  if (status.snapshot != last_snapshot_) {
    last_snapshot_ = status.snapshot;
    fill_view(status, view);
    // The status line names the target the client really talks to (after a reconnect to
    // another port too, before its first frame).
    const bool shows_live = scene.source.rfind("live ", 0) == 0 || scene.source == "demo";
    if (drives_scene_ && (!take_over_ || shows_live)) name_target(status, scene.source);
    live_scene_.fill_flags(view, static_cast<double>(steady_now_ns()) * 1e-9);
  }
  // Countdowns move every frame, not only at the status rate.
  const std::int64_t now = steady_now_ns();
  rates_.update(status.avatars, now);
  if (drives_scene_)  // each avatar's own rate, for its name tag in the 3D view
    for (std::size_t a = 0; a < scene.avatars.size() && a < kMaxAvatars; ++a)
      scene.avatars[a].rate_hz = rates_.hz(a);
  view.since_last_frame_s =
      status.last_frame_ns > 0 ? static_cast<double>(now - status.last_frame_ns) * 1e-9 : -1.0;
  view.retry_in_s = status.state == ConnectionState::Retrying && status.retry_at_ns > 0
                        ? std::max(0.0, static_cast<double>(status.retry_at_ns - now) * 1e-9)
                        : -1.0;
  return applied;
}

void AvatarRates::update(const std::array<AvatarInfo, kMaxAvatars>& avatars, std::int64_t now_ns) {
  if (since_ns_ != 0 && now_ns - since_ns_ < 500'000'000) return;
  const double seconds = static_cast<double>(now_ns - since_ns_) * 1e-9;
  for (std::size_t a = 0; a < avatars.size(); ++a) {
    const std::uint64_t frames = avatars[a].frames;
    // A new connection counts from 0 again: no rate until the next sample.
    hz_[a] = since_ns_ != 0 && frames >= frames_[a]
                 ? static_cast<double>(frames - frames_[a]) / seconds
                 : 0.0;
    frames_[a] = frames;
  }
  since_ns_ = now_ns;
}

void LiveSource::name_target(const ClientStatus& s, std::string& out) const {
  char text[176];
  if (demo_ && s.port == demo_->port() && s.transport == Transport::Tcp)
    std::snprintf(text, sizeof text, "demo");
  else
    std::snprintf(text, sizeof text, "live %s:%u%s", s.host.data(), static_cast<unsigned>(s.port),
                  s.transport == Transport::Udp ? " (UDP)" : "");
  if (out != text) out.assign(text);  // in place: no allocation once it has its size
}

void LiveSource::fill_view(const ClientStatus& s, viewer::ConnectionView& v) {
  v.stalled = s.stalled;
  v.live_shown = drives_scene_;
  // Strings are assigned in place: once they have their size, a refresh allocates nothing.
  v.available = true;
  v.state = view_state(s.state);
  v.reason.assign(s.reason.data());
  if (s.state == ConnectionState::Error)
    v.error.assign(s.reason.data());
  else
    v.error.clear();
  v.host.assign(s.host.data());
  v.port = s.port;
  v.udp = s.transport == Transport::Udp;
  v.frames_per_second = s.frames_per_s;
  v.bytes_per_second = s.bytes_per_s;
  v.frames_total = s.total_frames;
  v.bytes_total = s.total_bytes;
  fill_stream_view(s, v);
  fill_avatar_rows(s, v);
  fill_network_view(s, v);
  fill_recording_view(s.recorder, v);
}

// Bad frames by kind, the wire format and the layout.
void LiveSource::fill_stream_view(const ClientStatus& s, viewer::ConnectionView& v) {
  std::size_t kinds = 0;
  for (std::size_t k = 0; k < kDecodeErrorKinds; ++k) kinds += s.decoder.errors[k] ? 1 : 0;
  v.bad_frames.resize(kinds);
  std::size_t row = 0;
  for (std::size_t k = 0; k < kDecodeErrorKinds; ++k) {
    if (!s.decoder.errors[k]) continue;
    v.bad_frames[row].first.assign(to_string(static_cast<DecodeError>(k)));
    v.bad_frames[row].second = s.decoder.errors[k];
    ++row;
  }
  if (s.format == WireFormat::Unknown)
    v.format.clear();
  else
    v.format.assign(to_string(s.format));
  if (s.value_count != layout_count_) {  // describe() allocates: only on a change
    layout_count_ = s.value_count;
    if (s.value_count == 0)
      v.layout.clear();
    else if (const auto layout = layout_for_value_count(s.value_count))
      v.layout = describe(*layout);
    else
      v.layout = std::to_string(s.value_count) + " values: no Neuron layout (not shown)";
  }
}

// One row per avatar seen, then one per take of the recording, where the operator looks:
// its avatar, count and trouble.
void LiveSource::fill_avatar_rows(const ClientStatus& s, viewer::ConnectionView& v) const {
  char text[160];
  std::size_t avatars = 0;
  for (const AvatarInfo& a : s.avatars) avatars += a.seen ? 1 : 0;
  const RecorderStatus& rec = s.recorder;
  v.avatars.resize(avatars + rec.take_count);
  std::size_t row = 0;
  for (std::size_t a = 0; a < s.avatars.size(); ++a) {
    const AvatarInfo& info = s.avatars[a];
    if (!info.seen) continue;
    const int n = std::snprintf(text, sizeof text, "%zu: %s, %.1f frames/s, %llu frames, %u values",
                                a, info.name[0] ? info.name.data() : "(no name)", rates_.hz(a),
                                static_cast<unsigned long long>(info.frames), info.value_count);
    v.avatars[row++].assign(text, static_cast<std::size_t>(std::clamp(n, 0, 159)));
  }
  for (std::uint32_t i = 0; i < rec.take_count; ++i) {
    const TakeStatus& t = rec.takes[i];
    const char* name = std::strrchr(t.path.data(), '/');
    const int n = std::snprintf(
        text, sizeof text, "take %s (avatar %u): %llu frames, %llu on disk%s%s",
        name ? name + 1 : t.path.data(), t.avatar, static_cast<unsigned long long>(t.frames),
        static_cast<unsigned long long>(t.frames_on_disk), t.overflow ? ", FRAMES REFUSED" : "",
        t.error[0] ? ", FAILED" : "");
    v.avatars[row++].assign(text, static_cast<std::size_t>(std::clamp(n, 0, 159)));
  }
}

// Why it stalls, late and missing frames, and avatar 0's inter-arrival times.
void LiveSource::fill_network_view(const ClientStatus& s, viewer::ConnectionView& v) {
  if (s.stall == Stall::NoBytes) {
    v.reason.assign("stalled: no bytes for 1 s");
  } else if (s.stall == Stall::NoValidFrames) {
    char text[160];
    const int n =
        std::snprintf(text, sizeof text, "stalled: bytes arriving but no valid frame (%llu bytes)",
                      static_cast<unsigned long long>(s.bytes_since_frame));
    v.reason.assign(text, static_cast<std::size_t>(std::clamp(n, 0, 159)));
  }
  v.late_frames = s.late_frames;
  v.missing_frames = s.missing_frames;
  v.median_inter_arrival_ms = s.median_inter_arrival_ms;
  const std::size_t arrivals = std::min<std::size_t>(s.arrival_count, kArrivalHistory);
  const std::size_t shown = std::min(arrivals, kPlotArrivals);
  v.inter_arrival_ms.reserve(kPlotArrivals);  // once: the plot then never reallocates
  v.inter_arrival_ms.assign(
      s.inter_arrival_ms.begin() + static_cast<std::ptrdiff_t>(arrivals - shown),
      s.inter_arrival_ms.begin() + static_cast<std::ptrdiff_t>(arrivals));
}

// REC, its time, frames and errors, and the take to open once the writer has closed it.
void LiveSource::fill_recording_view(const RecorderStatus& r, viewer::ConnectionView& v) {
  v.recording = r.recording || r.waiting_for_layout;
  v.record_waiting = r.waiting_for_layout;
  if (r.path[0]) v.record_path.assign(r.path.data());
  v.record_elapsed_s = r.elapsed_s;
  v.record_frames = r.frames_written;
  // A Start that created nothing was refused: said beside the Start button, not as a failure.
  const bool refused = r.error[0] != '\0' && !v.recording && r.take_count == 0 &&
                       r.frames_written == 0 && !r.finishing;
  std::string_view error(r.error.data());
  if (error.starts_with("recorder: ")) error.remove_prefix(10);
  v.record_refused.assign(refused ? error : std::string_view());
  v.record_error.assign(refused ? std::string_view() : std::string_view(r.error.data()));
  if (r.overflow > 0) {
    char words[96];
    const int n =
        std::snprintf(words, sizeof words, "%s%llu frames refused: write queue full",
                      r.error[0] ? "; " : "", static_cast<unsigned long long>(r.overflow));
    v.record_error.append(words, static_cast<std::size_t>(std::clamp(n, 0, 95)));
  }
  if (was_recording_ && !v.recording && !r.finishing && r.frames_written > 0 && r.error[0] == '\0')
    remember_last_take(r);
  was_recording_ = v.recording || r.finishing;
  v.last_take = last_take_;
  v.last_take_saved = last_take_saved_;
}

void LiveSource::remember_last_take(const RecorderStatus& r) {
  last_take_.assign(r.path.data());
  viewer::SavedTake& saved = last_take_saved_;
  saved = viewer::SavedTake{};
  std::uint32_t avatars_seen = 0;  // a bit per avatar
  for (std::uint32_t i = 0; i < r.take_count; ++i) {
    const TakeStatus& t = r.takes[i];
    if (t.avatar < 32) avatars_seen |= 1u << t.avatar;
    if (t.avatar != 0) continue;
    saved.frames += t.frames_on_disk;
    saved.seconds += static_cast<double>(t.frames_on_disk) * t.frame_time;
    if (t.part == 1) {
      saved.hz = t.frame_time > 0.0 ? 1.0 / t.frame_time : 0.0;
      saved.rate_measured = t.rate_measured;
    }
  }
  saved.avatars = std::popcount(avatars_seen);
}

bool LiveSource::wait_for_frames(viewer::Scene& scene, const viewer::ViewerSettings& settings,
                                 viewer::ConnectionView& view, double settle_s, double timeout_s) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto seconds_since = [](Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  };
  std::optional<Clock::time_point> first;
  while (seconds_since(start) < timeout_s) {
    if (update(scene, settings, view) > 0 && !first) first = Clock::now();
    if (first && seconds_since(*first) >= settle_s) {
      // Every avatar the sender announced has a frame in the scene?
      const ClientStatus& s = client_->status();
      bool all = true;
      for (std::size_t a = 0; a < kMaxAvatars; ++a)
        all = all && (!s.avatars[a].seen || live_scene_.health(a) != nullptr);
      if (all) return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return first.has_value();
}

}  // namespace mocap::app
#endif  // MOCAP_HAVE_VIEWER
