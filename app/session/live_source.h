// Live data in the viewer. LiveScene turns received frames into the Scene (a live frame is
// one BVH motion line of the header its layout stands for) and runs the sensor health check;
// LiveSource drives a StreamClient (and the --demo sender) from the UI and fills the
// Connection panel's view. Everything here runs on the render thread.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "stream/analysis/sensor_health.h"
#include "stream/model/frame.h"
#include "stream/model/neuron_skeleton.h"
#include "stream/net/stream_client.h"
#include "stream/net/stream_server.h"
#include "viewer/scene.h"
#include "viewer/viewer_types.h"

namespace mocap::app {

// Frames -> Scene, without a socket (the live path and the tests share it).
class LiveScene {
 public:
  explicit LiveScene(const SensorHealthOptions& health = {});

  // Applies one received frame to scene.avatars[frame.avatar_index] (the list grows to
  // hold it). The skeleton is rebuilt only when the value count, `order` or `variant`
  // changes; otherwise this evaluates the pose and feeds the health check without
  // allocating. False (frame ignored) for an avatar index >= kMaxAvatars or a value count
  // that is no Neuron layout.
  bool apply(const Frame& frame, viewer::Scene& scene, NeuronVariant variant, EulerOrder order);
  // Side by side along X (centred on the origin, 1.2x the skeleton's size apart) or all
  // in place.
  static void arrange(viewer::Scene& scene, bool side_by_side);
  // The flagged sensors of every avatar, into view.sensor_flags (no allocation once the
  // list has had its size). `now_s` on the receive-time clock (seconds).
  void fill_flags(viewer::ConnectionView& view, double now_s) const;
  // The health check of a stream avatar (nullptr before its first Neuron frame).
  const SensorHealth* health(std::size_t avatar) const;
  // Forgets every avatar's health history and layout (after a reconnect): the next frame
  // rebuilds.
  void reset();

 private:
  struct Slot {
    bool built = false;
    std::uint32_t value_count = 0;
    NeuronVariant variant = NeuronVariant::AxisNeuron;
    EulerOrder order = EulerOrder::YXZ;
    std::optional<SensorHealth> health;
    std::string name;
  };
  std::array<Slot, kMaxAvatars> slots_{};
  SensorHealthOptions health_options_;
};

// Frames per second of each stream avatar, from the client's per-avatar frame counts
// sampled every half second (the client's own rate counts every avatar's frames together).
class AvatarRates {
 public:
  void update(const std::array<AvatarInfo, kMaxAvatars>& avatars, std::int64_t now_ns);
  double hz(std::size_t avatar) const { return avatar < hz_.size() ? hz_[avatar] : 0.0; }

 private:
  std::array<std::uint64_t, kMaxAvatars> frames_{};
  std::array<double, kMaxAvatars> hz_{};
  std::int64_t since_ns_ = 0;
};

struct LiveOptions {
  ClientConfig config;
  bool connect_on_start = false;  // --connect / --demo
  int demo_avatars = 0;           // > 0: start the in-process demo sender and connect to it
  SensorHealthOptions health;
  // Where a take goes when the Connection panel names no file: a new timestamped name in
  // this folder (created on the first take). Empty: the current folder.
  std::filesystem::path takes_dir;
  bool overwrite = false;         // --overwrite: a named take may replace an existing file
  double assumed_rate_hz = 60.0;  // written into a take whose rate cannot be measured
};

class LiveSource {
 public:
  // Throws std::runtime_error when the demo sender cannot start.
  explicit LiveSource(const LiveOptions& options);
  ~LiveSource();
  LiveSource(const LiveSource&) = delete;
  LiveSource& operator=(const LiveSource&) = delete;

  // Every render frame: takes the newest frame of every avatar into the scene (when the
  // live source drives it), and refreshes `view` from the client's status. Returns the
  // number of new frames applied.
  int update(viewer::Scene& scene, const viewer::ViewerSettings& settings,
             viewer::ConnectionView& view);
  // Acts on the user's requests: host/port/UDP edits, connect, disconnect, record
  // start/stop. Connect makes the live source drive the scene again.
  void handle(const viewer::UiRequests& requests, const viewer::ViewerSettings& settings);
  // Stops driving the scene (a file was opened); the connection stays as it is.
  void release_scene() { drives_scene_ = false; }
  // Once its first frame has replaced what the scene showed: until then a file keeps
  // playing while the sender is connected to or retried.
  bool drives_scene() const { return drives_scene_ && !take_over_; }
  bool demo() const { return demo_ != nullptr; }
  // "live HOST:PORT" or "demo": the status line's source.
  std::string source_text() const;
  // Waits (sleeping, taking frames) until every avatar the status lists has sent a frame
  // and `settle_s` passed since the first, or `timeout_s` pass. False if no frame came.
  bool wait_for_frames(viewer::Scene& scene, const viewer::ViewerSettings& settings,
                       viewer::ConnectionView& view, double settle_s, double timeout_s);

  StreamClient& client() { return *client_; }
  const ClientConfig& config() const { return config_; }
  StreamServer* demo_server() { return demo_.get(); }

  // Where the next take without a name goes (the Connection panel's takes folder).
  void set_takes_dir(std::filesystem::path dir) { takes_dir_ = std::move(dir); }

 private:
  void fill_view(const ClientStatus& status, viewer::ConnectionView& view);
  void fill_stream_view(const ClientStatus& status, viewer::ConnectionView& view);
  void fill_avatar_rows(const ClientStatus& status, viewer::ConnectionView& view) const;
  static void fill_network_view(const ClientStatus& status, viewer::ConnectionView& view);
  void fill_recording_view(const RecorderStatus& recorder, viewer::ConnectionView& view);
  void name_target(const ClientStatus& status, std::string& out) const;
  void connect_now();

  std::unique_ptr<StreamServer> demo_;
  std::unique_ptr<StreamClient> client_;
  ClientConfig config_;  // what connect() uses; the panel edits it
  std::filesystem::path takes_dir_;
  bool overwrite_ = false;
  double assumed_rate_hz_ = 60.0;
  LiveScene live_scene_;
  AvatarRates rates_;
  bool drives_scene_ = false;
  bool take_over_ = false;  // the next frame replaces whatever the scene showed
  std::size_t scene_avatars_ = 0;
  bool side_by_side_ = true;
  std::uint64_t last_snapshot_ = ~std::uint64_t{0};
  std::uint64_t connects_seen_ = 0;
  std::uint32_t layout_count_ = ~std::uint32_t{0};
  bool was_recording_ = false;
  void remember_last_take(const RecorderStatus& r);
  std::string last_take_;
  viewer::SavedTake last_take_saved_;
};

}  // namespace mocap::app
