// The plain structs between the app and the viewer: settings, what the connection panel
// shows (filled by the app; the viewer never sees a socket) and what the user asked for.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "stream/model/euler.h"
#include "stream/model/neuron_skeleton.h"
#include "viewer/camera/orbit_camera.h"
#include "viewer/scene.h"

namespace mocap::viewer {

enum class Units : std::uint8_t { Centimetres, Metres };
// What a generic (non-Neuron) file's lengths are in; a Neuron file is in centimetres.
enum class FileUnits : std::uint8_t { Centimetres, Metres, Inches };
constexpr float centimetres_per(FileUnits u) {
  return u == FileUnits::Metres ? 100.0f : u == FileUnits::Inches ? 2.54f : 1.0f;
}

struct PanelSet {
  bool connection = false, settings = false, bones = false, status = false, help = false;
  bool timeline = false, curves = false, menu = false;  // menu: the main menu bar (File)
};
// "connection,settings,bones,status,help,timeline,curves,menu", "all" or "none"; false on an
// unknown name.
bool parse_panels(std::string_view list, PanelSet& out, std::string& error);
// The shown panels as that list ("none" when none).
std::string panels_to_list(const PanelSet& panels);

// The viewer's input and view state, declared here because viewer/ must not include app/;
// mocap-viewer's options table (app/cli/viewer_options.h) binds its rows to these members.
// A free camera from the command line (--orbit), so an orbited view is reproducible; target
// nullopt: the centre the skeleton is framed on.
struct OrbitView {
  float yaw_deg = 0.0f, pitch_deg = 0.0f, distance = 400.0f;
  std::optional<glm::vec3> target;
};

struct ViewerSettings {
  EulerOrder order = EulerOrder::YXZ;
  NeuronVariant variant = NeuronVariant::AxisNeuron;
  Units units = Units::Centimetres;
  FileUnits file_units = FileUnits::Centimetres;  // generic files: the units they are in
  int decimals = 2;  // bone table: digits after the point (degrees, cm; metres get 2 more)
  OverlayMode overlay = OverlayMode::None;
  bool overlay_body = true, overlay_hands = true;
  PanelSet panels;
  CameraPreset camera = CameraPreset::Front;
  // Replaces the preset's angles and distance whenever the scene is framed, until the user
  // moves the camera or picks a preset (the camera is then free, or the preset's).
  std::optional<OrbitView> orbit;
  bool follow_hips = false;
  // Front, side, top and the hand close-ups: relative to the actor's facing (from the
  // hips), or fixed in the world (front looks along -Z).
  bool camera_world = false;
  int msaa_samples = 4;  // multisampling of the 3D view (0: off)
  // Screenshots: fixed frame time and no measured timings, so the image is reproducible.
  bool deterministic = false;
  // Several live avatars: side by side along X (the app offsets them) or all in place.
  bool avatars_side_by_side = true;
  // Window layout file for ImGui (imgui.ini); empty: layout not persisted (screenshots).
  std::string imgui_ini;
  std::vector<std::string> recent_files;  // File > Recent, most recent first
  double curves_seconds = 10.0;           // live curves: how far back the plot reaches
};

// What a finished recording saved: avatar 0's frames and duration, the rate written.
struct SavedTake {
  std::uint64_t frames = 0;
  double seconds = 0.0, hz = 0.0;
  bool rate_measured = true;
  int avatars = 0;
};

struct ConnectionView {
  enum class State : std::uint8_t { Disconnected, Connecting, Connected, Error, Retrying };
  State state = State::Disconnected;
  bool available = false;   // false until the app wires a client: the panel says so
  bool live_shown = false;  // the 3D view shows live data (the banner then always says how it is)
  std::string host = "127.0.0.1";
  int port = 7001;
  bool udp = false;
  std::string error;
  double frames_per_second = 0.0, bytes_per_second = 0.0;
  std::uint64_t frames_total = 0, bytes_total = 0;
  std::vector<std::pair<std::string, std::uint64_t>> bad_frames;  // kind, count
  std::string format;  // "text", "binary (current header)", ...
  std::string layout;  // describe(StreamLayout)
  std::vector<std::string> avatars;
  bool recording = false;
  std::string record_path;
  std::string takes_dir;  // where a take goes when "record to" is empty (as the user wrote it)

  // Live details, filled by the app from the client's status (app/session/live_source.cpp).
  std::string reason;                // the client's words: "connection refused", ...
  double retry_in_s = -1.0;          // Retrying: seconds to the next attempt
  double since_last_frame_s = -1.0;  // -1: no frame yet
  bool stalled = false;  // connected, but no frame for longer than the client's threshold
  std::uint64_t late_frames = 0, missing_frames = 0;
  double median_inter_arrival_ms = 0.0;
  std::vector<float> inter_arrival_ms;  // avatar 0's last frame intervals, oldest first
  bool record_waiting = false;          // asked, but no frame has told the layout yet
  double record_elapsed_s = 0.0;
  std::uint64_t record_frames = 0;
  std::string record_error;
  std::string record_refused;  // why the last Start did not start (an existing file, no folder)
  std::string last_take;       // the last finished recording: the panel offers to open it
  SavedTake last_take_saved;   // what it saved, said where the operator looks after Stop
  // Sensors the health check flags, so the operator sees at once which one to check.
  struct SensorFlag {
    int avatar = 0;
    int bone = 0;       // stream index
    std::string label;  // sensor ID ("0x24") or bone name
    bool jump = false;  // else frozen
    double for_s = 0.0;
  };
  std::vector<SensorFlag> sensor_flags;
  bool sensor_health = false;  // the check runs (live data with a Neuron layout)
};
std::string_view to_string(ConnectionView::State s);

// What the user asked for this frame. The app acts on it; the viewer changes nothing itself
// beyond its own view state (camera, panels, selection).
struct UiRequests {
  bool connect = false, disconnect = false;
  std::optional<std::string> host;
  std::optional<int> port;
  std::optional<bool> udp;
  std::optional<EulerOrder> order;
  std::optional<NeuronVariant> variant;
  bool record_start = false, record_stop = false;
  std::string record_path;
  std::optional<std::string> takes_dir;  // the takes folder as typed ("~/takes" allowed)
  std::optional<std::string> open_take;  // "Open take": play the file just recorded
  bool toggle_pause = false;
  int step_frames = 0;  // -1 / +1 from the arrow keys
  // File playback (timeline panel, keys).
  std::optional<double> seek_frame;  // scrubber, Home / End (a frame position)
  std::optional<double> speed;
  std::optional<bool> loop, root_in_place;
  std::optional<InterpolationMode> interpolation;
  std::optional<std::pair<std::size_t, std::size_t>> range;  // in, out (inclusive)
  // Files: File > Open / Recent, a file dropped on the window.
  std::optional<std::string> open_path;
  bool cancel_load = false;
  std::optional<bool> open_cut_short;  // a file cut short: true opens its readable frames
  struct CsvExport {
    std::string path;
    bool whole_clip = false;  // else the current frame
    bool positions = false;   // else the angle table
  };
  std::optional<CsvExport> export_csv;
  // File > Export of the open take as a clip (.mp4, .gif, .webm) or a contact sheet (.png),
  // with the view as it is: run beside the window, with a progress bar and Cancel.
  struct ClipExport {
    std::string path;
    bool contact_sheet = false;
    double fps = 0.0;     // 0: the take's rate
    int count = 12;       // contact sheet: tiles
    bool panels = false;  // with the panels shown (else the 3D view alone)
    int width = 1280, height = 720;
    std::optional<OrbitView> orbit;  // the window's camera when free (else its preset)
  };
  std::optional<ClipExport> export_clip;
  bool cancel_export = false;
  std::optional<int> trail_joint;  // joint of the selected avatar, -1: off
  std::optional<double> trail_seconds;
  bool quit = false;
  void clear() { *this = UiRequests{}; }
};

}  // namespace mocap::viewer
