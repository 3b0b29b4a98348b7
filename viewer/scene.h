// What the app hands the viewer every frame: avatars (skeleton, pose, raw values), the
// selection and the source description. Plain data; the viewer knows nothing of sockets.
#pragma once
#include <cstdint>
#include <glm/vec3.hpp>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "stream/analysis/angle_history.h"
#include "stream/analysis/trail.h"
#include "stream/model/interpolation.h"
#include "stream/model/neuron_skeleton.h"
#include "stream/model/pose.h"
#include "stream/model/skeleton.h"

namespace mocap::viewer {

enum class Side : std::uint8_t { Centre, Left, Right };

// Per-joint facts for colouring, labels and the bone table, worked out once per skeleton.
struct JointInfo {
  Side side = Side::Centre;
  bool finger = false;         // a finger or in-hand bone (labels: "hands")
  int neuron_index = -1;       // stream index when the skeleton is a Neuron one
  int bone_id = -1;            // vendor Bone ID (Neuron) or the joint index
  std::uint8_t sensor_id = 0;  // 0: no sensor on this bone
  std::string short_name;      // "RHI1", or the name without a "namespace:" prefix
  std::string sensor_label;    // "2B", or "-" without a sensor
  std::string id_label;        // bone ID as text
  bool hidden = false;         // not drawn: the Neuron "Reference" root
};

// Side from a joint name: "Left..."/"Right...", "mixamorig:LeftArm", "LThigh", "l_hip", "hand.L".
Side side_from_name(std::string_view name);
bool finger_from_name(std::string_view name);
std::vector<JointInfo> describe_joints(const Skeleton& skeleton,
                                       const std::optional<NeuronMatch>& m);

// What the sensor health check says of a joint's bone (set by the app; drawn in colour).
enum class JointAlert : std::uint8_t { None, Frozen, Jump };

// One performer: its skeleton and the current frame. The app owns it and calls set_values()
// with each new frame; that evaluates the pose without allocating (sizes are fixed per skeleton).
struct Avatar {
  std::string name;
  Skeleton skeleton;
  std::optional<NeuronMatch> neuron;
  std::vector<JointInfo> joints;
  Pose pose;
  std::vector<float> values;              // the current frame as received (empty: rest pose)
  glm::vec3 colour{0.82f, 0.82f, 0.80f};  // centre-line colour; sides stay warm/cool
  glm::vec3 offset{0.0f};                 // drawn displaced by this (side-by-side avatars)
  // Per joint, sized by set_skeleton; `health_checked` when the app runs the check (the bone
  // table then shows a health column).
  std::vector<JointAlert> alerts;
  bool health_checked = false;
  // Sizes worked out from the rest pose in set_skeleton(), so they do not flicker per frame.
  float scale = 170.0f;  // largest extent of the rest pose (data units)
  double rate_hz = 0.0;  // live: the frames per second this avatar receives (0: not live)
  std::uint32_t skeleton_version = 0;  // bumped by set_skeleton (the camera frames anew)
  // Centimetres per unit of the data: 1 for a Neuron skeleton and centimetre files, 2.54 for
  // a generic file in inches, 100 in metres. The pose is in centimetres (the grid's units);
  // `values` stay as in the file.
  float unit_scale = 1.0f;
  // Resizes and re-poses the avatar; a Neuron skeleton stays at 1 whatever is asked.
  void set_unit_scale(float centimetres_per_unit);
  std::vector<float> joint_radius;        // sphere radius of every joint
  float bone_radius(float length) const;  // radius of a bone this long (floor and cap)

  void set_skeleton(Skeleton s);
  void set_values(std::span<const float> frame);  // copies, then evaluates the pose
  // `frame` kept as the values (the bone table shows them: the file's frame the clock
  // stands on), the pose evaluated from `posed` (between two frames, root in place).
  void set_values(std::span<const float> frame, std::span<const float> posed);
  void set_rest_pose();
  // The table rows: for a Neuron skeleton its 59 bones in stream order, else every joint.
  std::size_t row_count() const;
  int joint_of_row(std::size_t row) const;
  glm::vec3 joint_position(std::size_t j) const { return pose.joint_position(j) + offset; }

 private:
  void evaluate(std::span<const float> frame);  // the pose, scaled to centimetres
  void size_from_rest_pose();
};

enum class OverlayMode : std::uint8_t { None, Sensor, Id, Name };

// File playback as the timeline panel shows it (filled by the app; frame_count 0: no clip).
struct PlaybackView {
  std::size_t frame = 0, frame_count = 0, in_frame = 0, out_frame = 0;
  double position = 0.0;  // in frames, with the fraction between two frames
  double time = 0.0, duration = 0.0, frame_time = 0.0, speed = 1.0;
  bool playing = false, loop = true, root_in_place = false;
  InterpolationMode interpolation = InterpolationMode::Linear;
};

// A file opening in the background and the outcome of the last file action (filled by the app).
struct FileView {
  std::string path;  // the open take, as opened (empty: none); exports are named after it
  bool loading = false;
  float progress = 0.0f;  // 0..1 of the file read
  std::string loading_path;
  std::string error;     // a failed open ("file:line:col: ..."): shown once in a popup
  std::string message;   // "wrote x.csv", "cannot write ...": shown in the status line
  int error_serial = 0;  // bumped by the app on every new error, so the popup opens once each
  // A file cut short (a recording whose writer died), from any entry point: what is wrong
  // and how many frames are readable. The viewer asks whether to open them
  // (UiRequests::open_cut_short); a new one bumps the serial.
  std::string cut_short;
  std::size_t cut_short_frames = 0;
  int cut_short_serial = 0;
};

// File > Export of a clip or a contact sheet, running beside the window (filled by the app).
struct ExportView {
  bool running = false;
  float progress = 0.0f;  // 0..1 of the frames
  std::string output;     // the file being written
  std::string status;     // "120/500 frames  31.0 frames/s  12.4 s left"
  std::string error;      // a failed export: shown once in a popup
  int error_serial = 0;
};

// A fading trail behind one joint (stream/trail.h); joint -1: off.
struct TrailView {
  int avatar = 0, joint = -1;
  Trail trail{2048, 2.0};
};

struct Scene {
  std::vector<Avatar> avatars;
  int selected_avatar = 0;
  int selected_joint = -1;        // joint index in the selected avatar's skeleton, -1: none
  std::string source = "T-pose";  // status line: "live 127.0.0.1:7001", "file x.bvh", "demo"
  std::size_t frame_index = 0, frame_count = 0;
  bool playing = false;

  PlaybackView playback;
  FileView file;
  ExportView export_job;
  // False in a build without a video encoder: File > Export offers no clips there.
  bool can_export_clips = true;
  // The clip behind avatar 0 during file playback (the curves panel plots the selected
  // bone over it); null when live or without a file.
  const Clip* clip = nullptr;
  // The bone the curves show: the selected one, kept when the selection is cleared (a click
  // in empty space).
  int curve_avatar = 0, curve_joint = -1;
  // Live curves: the curve bone's angles over the last seconds. Whoever sets an avatar's
  // values calls record_live_samples(time) after it (it follows the curve bone by itself).
  AngleHistory angle_history{4096, 10.0};
  int history_avatar = -1, history_joint = -1;  // whose angles angle_history holds
  // Bones pinned in the curves panel: shown whatever is selected, each with its own live
  // history (kept through selection changes), in the order they were pinned.
  struct PinnedCurve {
    int avatar = 0, joint = -1;
    AngleHistory history{4096, 10.0};
  };
  static constexpr std::size_t kMaxPinnedCurves = 6;
  std::vector<PinnedCurve> pinned_curves;
  TrailView trail;

  // The curve bone follows a new selection (see curve_joint).
  void update_curve_bone();
  // Pins a bone (its live curve so far goes with it); false when already pinned or full.
  bool pin_curve(int avatar, int joint);
  void unpin_curve(int avatar, int joint);
  bool curve_pinned(int avatar, int joint) const;
  // Pushes the curve bone's and the pinned bones' angles into their histories and the
  // trail joint's position into
  // the trail, at `time` seconds (receive time or clip time). Allocation-free.
  void record_live_samples(double time);
};

}  // namespace mocap::viewer
