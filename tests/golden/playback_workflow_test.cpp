// The file/playback workflow through the app-level code (app/session/playback_source.h,
// app/cli/settings.h) on real files and a real OSMesa viewer: the clock and
// interpolation as PlaybackSource drives avatar 0, a large file opened in the background
// while frames keep rendering, CSV export as File > Export does it, the settings round trip
// through load / apply / save, and the timeline and curves panels as golden images.
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "app/session/playback_source.h"
#include "app/cli/settings.h"
#include "command_line_twin.h"
#include "image_compare.h"
#include "stream/bvh/bvh_reader.h"
#include "stream/bvh/bvh_writer.h"
#include "stream/bvh/csv_export.h"
#include "stream/model/demo_clip.h"
#include "stream/model/interpolation.h"
#include "test_support.h"
#include "viewer/frame_label.h"
#include "viewer/render/render_backend.h"
#include "viewer/viewer.h"

using namespace mocap;
using mocap::test::output_dir;
namespace fs = std::filesystem;

namespace {

fs::path demo_path() {
  return mocap::test::source_dir() / "assets" / "demo.bvh";
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

int run_viewer(const std::string& args, const std::string& log_name,
               const std::string& env_prefix = "") {
  const auto log = output_dir() / (log_name + ".log");
  const std::string command = env_prefix + "'" + std::string(MOCAP_VIEWER_EXE) + "' " + args +
                              " > '" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct Loaded {
  viewer::Scene scene;
  app::PlaybackSource playback;
  Loaded() { app::install_clip(scene, playback, read_bvh_file(demo_path()), demo_path().string()); }
  const viewer::Avatar& avatar() const { return scene.avatars[0]; }
};

}  // namespace

TEST_CASE("PlaybackSource: start options, clock, requests and interpolation on avatar 0") {
  Loaded l;
  app::PlaybackSource& p = l.playback;
  const Clip& clip = p.clip();
  REQUIRE(clip.frame_count == 480);
  REQUIRE(l.scene.clip == &clip);
  CHECK(l.scene.playback.frame_count == 480);

  app::ViewerOptions o;
  o.range = "100:200";
  o.speed = 2.0;
  o.frame = 150;
  o.interp = InterpolationMode::Nearest;
  std::string error;
  REQUIRE_MESSAGE(app::apply_start_options(p, o, true, error), error);
  CHECK(p.clock().playing());
  CHECK(p.clock().frame() == 150);
  CHECK(p.clock().in_frame() == 100);
  CHECK(p.clock().out_frame() == 200);
  CHECK(p.interpolation == InterpolationMode::Nearest);

  // Two real seconds at 2x = 240 frames at 60 fps: past the out frame, wrapped into the range.
  p.advance(1.0);
  CHECK(p.clock().frame() >= 100);
  CHECK(p.clock().frame() <= 200);
  // Speed 2, one tenth of a second = 12 frames.
  p.clock().seek_frame(110);
  p.advance(0.1);
  CHECK(p.clock().frame() == 122);

  // Requests: pause, step, seek, range, speed, loop, interpolation, root in place.
  viewer::UiRequests r;
  r.toggle_pause = true;
  p.apply(r);
  CHECK_FALSE(p.clock().playing());
  r = {};
  r.step_frames = 1;
  CHECK(p.apply(r));
  CHECK(p.clock().frame() == 123);
  r = {};
  r.seek_frame = 300.0;  // outside the range: clamped to it
  p.apply(r);
  CHECK(p.clock().frame() == 200);
  r = {};
  r.range = {0, 479};
  r.speed = 9.0;  // clamped to 4
  r.loop = false;
  r.interpolation = InterpolationMode::Linear;
  p.apply(r);
  CHECK(p.clock().speed() == doctest::Approx(4.0));
  CHECK_FALSE(p.clock().loop());
  CHECK(p.interpolation == InterpolationMode::Linear);

  // Linear: half way between two frames, avatar 0 is posed exactly from interpolate_frame's
  // values, while its values (the bone table's) stay the file's frame the clock stands on.
  p.clock().seek_frame(10);
  p.clock().set_speed(1.0);
  p.clock().play();
  p.advance(0.5 * clip.frame_time);
  CHECK(p.clock().frame() == 10);
  CHECK(p.clock().fraction() == doctest::Approx(0.5));
  viewer::Avatar& av = l.scene.avatars[0];
  p.update_avatar(av);
  std::vector<float> expected(clip.skeleton.values_per_frame);
  interpolate_frame(clip.skeleton, clip.frame(10), clip.frame(11), 0.5f, InterpolationMode::Linear,
                    expected);
  const std::vector<float> frame10(clip.frame(10).begin(), clip.frame(10).end());
  CHECK(av.values == frame10);
  auto posed_from = [&](std::span<const float> values) {
    Pose pose(clip.skeleton);
    evaluate_pose(clip.skeleton, values, pose);
    return pose;
  };
  auto same_pose = [&](const Pose& pose) {
    for (std::size_t j = 0; j < clip.skeleton.joints.size(); ++j)
      if (av.pose.joint_global[j] != pose.joint_global[j]) return false;
    return true;
  };
  CHECK(same_pose(posed_from(expected)));
  // The blend differs from both neighbours somewhere (the demo moves every frame).
  CHECK_FALSE(same_pose(posed_from(frame10)));
  // Nearest at 0.5 draws frame 11.
  p.interpolation = InterpolationMode::Nearest;
  p.update_avatar(av);
  CHECK(same_pose(posed_from(clip.frame(11))));
  CHECK(av.values == frame10);

  // Root in place: the hips drawn at X = Z = 0, the height kept; the values as in the file.
  r = {};
  r.root_in_place = true;
  CHECK(p.apply(r));
  p.update_avatar(av);
  CHECK(av.joint_position(0).x == doctest::Approx(0.0f));
  CHECK(av.joint_position(0).z == doctest::Approx(0.0f));
  CHECK(av.values == frame10);

  // Not looping: playing past the out frame stops there, paused.
  p.clock().seek_frame(470);
  p.clock().play();
  p.advance(1.0);
  CHECK(p.clock().frame() == 479);
  CHECK_FALSE(p.clock().playing());
  p.describe(l.scene);
  CHECK(l.scene.playback.frame == 479);
  CHECK(l.scene.frame_index == 479);
  CHECK_FALSE(l.scene.playback.playing);
}

TEST_CASE("start options: bad --range, --frame and --time are errors - --time seeks") {
  Loaded l;
  app::ViewerOptions o;
  std::string error;
  o.range = "10-20";
  CHECK_FALSE(app::apply_start_options(l.playback, o, false, error));
  CHECK(error.find("IN:OUT") != std::string::npos);
  o.range = "10:999";
  CHECK_FALSE(app::apply_start_options(l.playback, o, false, error));
  CHECK(error.find("480 frames") != std::string::npos);
  o.range = "20:10";
  CHECK_FALSE(app::apply_start_options(l.playback, o, false, error));
  o = {};
  o.time = 99.0;
  CHECK_FALSE(app::apply_start_options(l.playback, o, false, error));
  o.time = 2.0;
  REQUIRE(app::apply_start_options(l.playback, o, false, error));
  CHECK(l.playback.clock().frame() == 120);
  CHECK_FALSE(l.playback.clock().playing());
  o = {};
  o.play = true;
  REQUIRE(app::apply_start_options(l.playback, o, false, error));
  CHECK(l.playback.clock().playing());
  o = {};
  o.pause = true;
  REQUIRE(app::apply_start_options(l.playback, o, true, error));
  CHECK_FALSE(l.playback.clock().playing());
}

TEST_CASE("trail: primed from the clip, then pushed as playback moves") {
  Loaded l;
  l.scene.trail.joint = l.avatar().skeleton.find("RightHand");
  REQUIRE(l.scene.trail.joint >= 0);
  l.scene.trail.trail.set_length(1.0);
  l.playback.clock().seek_frame(200);
  l.playback.update_avatar(l.scene.avatars[0]);
  l.playback.prime_trail(l.scene);
  // One second at 60 fps: frames 140..200.
  CHECK(l.scene.trail.trail.size() == 61);
  CHECK(
      l.scene.trail.trail.newest().position.x ==
      doctest::Approx(l.avatar().joint_position(static_cast<std::size_t>(l.scene.trail.joint)).x));
  l.playback.clock().play();
  l.playback.advance(1.0 / 60.0);
  l.playback.update_avatar(l.scene.avatars[0]);
  l.scene.record_live_samples(l.playback.clock().time());
  CHECK(l.scene.trail.trail.size() == 61);  // one in, the oldest out
  CHECK(l.scene.trail.trail.newest().time == doctest::Approx(201.0 / 60.0));
}

TEST_CASE("trail at the chosen joint: every point is that joint's FK position") {
  Loaded l;
  const Clip& clip = *l.scene.clip;
  Pose pose(clip.skeleton);
  // The forearm's own joint (the elbow) and the end of the forearm (the wrist): each trail
  // runs exactly where forward kinematics puts the joint chosen, frame by frame.
  for (const char* name : {"RightForeArm", "RightHand"}) {
    const int joint = clip.skeleton.find(name);
    REQUIRE(joint >= 0);
    l.scene.trail.joint = joint;
    l.scene.trail.trail.set_length(0.5);
    l.playback.clock().seek_frame(240);
    l.playback.update_avatar(l.scene.avatars[0]);
    l.playback.prime_trail(l.scene);
    l.playback.clock().play();
    for (int step = 0; step < 20; ++step) {
      l.playback.advance(1.0 / 60.0);
      l.playback.update_avatar(l.scene.avatars[0]);
      l.scene.record_live_samples(l.playback.clock().time());
    }
    l.playback.clock().pause();
    const Trail& trail = l.scene.trail.trail;
    REQUIRE(trail.size() > 20);
    float worst = 0.0f;
    for (std::size_t i = 0; i < trail.size(); ++i) {
      const double f = trail[i].time / clip.frame_time;
      REQUIRE(std::abs(f - std::round(f)) < 1e-6);  // 60 fps steps land on frames
      evaluate_pose(clip.skeleton, clip.frame(static_cast<std::size_t>(std::lround(f))), pose);
      worst = std::max(worst, glm::length(trail[i].position -
                                          pose.joint_position(static_cast<std::size_t>(joint))));
    }
    INFO(name);
    CHECK(worst < 1e-3f);
  }
  // The two trails are not the same line: the wrist moves where the elbow does not.
  CHECK(glm::length(
            l.avatar().joint_position(static_cast<std::size_t>(clip.skeleton.find("RightHand"))) -
            l.avatar().joint_position(
                static_cast<std::size_t>(clip.skeleton.find("RightForeArm")))) > 10.0f);
}

TEST_CASE("curves keep their bone when the selection is cleared, and several bones stay pinned") {
  viewer::Scene scene;
  scene.avatars.emplace_back();
  scene.avatars[0].set_skeleton(neuron_skeleton({}));
  const Clip demo = make_demo_clip(1.0, 60.0, StreamLayout{});
  const int fore = scene.avatars[0].skeleton.find("RightForeArm");
  const int knee = scene.avatars[0].skeleton.find("LeftLeg");
  scene.selected_joint = fore;
  for (std::size_t f = 0; f < 10; ++f) {
    scene.avatars[0].set_values(demo.frame(f));
    scene.record_live_samples(static_cast<double>(f) / 60.0);
  }
  scene.selected_joint = -1;  // a click in empty space
  for (std::size_t f = 10; f < 20; ++f) {
    scene.avatars[0].set_values(demo.frame(f));
    scene.record_live_samples(static_cast<double>(f) / 60.0);
  }
  CHECK(scene.curve_joint == fore);
  CHECK(scene.angle_history.size() == 20);  // the curve went on through the cleared selection
  // Pin the forearm (its curve so far goes with it), then the knee: both stay, each with its
  // own history, while the selection moves on to a third bone.
  CHECK(scene.pin_curve(0, fore));
  CHECK_FALSE(scene.pin_curve(0, fore));  // once
  scene.selected_joint = knee;
  scene.update_curve_bone();
  CHECK(scene.curve_joint == knee);
  CHECK(scene.pin_curve(0, knee));
  const int head = scene.avatars[0].skeleton.find("Head");
  scene.selected_joint = head;
  for (std::size_t f = 20; f < 30; ++f) {
    scene.avatars[0].set_values(demo.frame(f));
    scene.record_live_samples(static_cast<double>(f) / 60.0);
  }
  REQUIRE(scene.pinned_curves.size() == 2);
  CHECK(scene.pinned_curves[0].joint == fore);
  CHECK(scene.pinned_curves[0].history.size() == 30);  // 20 before the pin, 10 after
  CHECK(scene.pinned_curves[1].joint == knee);
  CHECK(scene.pinned_curves[1].history.size() == 10);  // pinned from another bone's history
  const Joint& jk = scene.avatars[0].skeleton.joints[static_cast<std::size_t>(knee)];
  CHECK(scene.pinned_curves[1].history.newest().angles ==
        joint_rotation_angles(jk, demo.frame(29)));
  CHECK(scene.curve_joint == head);
  CHECK(scene.angle_history.size() == 10);
  // At most kMaxPinnedCurves; unpinning frees a place.
  for (int j = 1; j < 10; ++j) scene.pin_curve(0, j);
  CHECK(scene.pinned_curves.size() == viewer::Scene::kMaxPinnedCurves);
  scene.unpin_curve(0, fore);
  CHECK_FALSE(scene.curve_pinned(0, fore));
  CHECK(scene.pinned_curves.size() == viewer::Scene::kMaxPinnedCurves - 1);
}

TEST_CASE("one frame-count convention: from 0, with the clip's frame count") {
  char text[64];
  viewer::format_frame_label(text, sizeof text, 60, 501);
  CHECK(std::string(text) == "frame 60 of 501");
  viewer::format_frame_label(text, sizeof text, 500, 501);
  CHECK(std::string(text) == "frame 500 of 501");  // the last frame
}

TEST_CASE("live curves: record_live_samples follows the selected bone") {
  viewer::Scene scene;
  scene.avatars.emplace_back();
  scene.avatars[0].set_skeleton(neuron_skeleton({}));
  const Clip demo = make_demo_clip(1.0, 60.0, StreamLayout{});
  scene.selected_joint = scene.avatars[0].skeleton.find("RightForeArm");
  REQUIRE(scene.selected_joint >= 0);
  for (std::size_t f = 0; f < 30; ++f) {
    scene.avatars[0].set_values(demo.frame(f));
    scene.record_live_samples(static_cast<double>(f) / 60.0);
  }
  CHECK(scene.angle_history.size() == 30);
  const Joint& j = scene.avatars[0].skeleton.joints[static_cast<std::size_t>(scene.selected_joint)];
  CHECK(scene.angle_history.newest().angles == joint_rotation_angles(j, demo.frame(29)));
  scene.selected_joint = 0;  // another bone: its curve starts over
  scene.record_live_samples(0.6);
  CHECK(scene.angle_history.size() == 1);
  CHECK(scene.history_joint == 0);
}

TEST_CASE("a large file opens in the background while frames keep rendering") {
  // About 50 MB of motion: long enough to be seen half-read.
  const fs::path big = output_dir() / "background_big.bvh";
  const Clip source = make_demo_clip(120.0, 120.0);
  if (!fs::exists(big) || fs::file_size(big) < 40'000'000) write_bvh_file(source, big);
  std::string error;
  auto backend = viewer::make_offscreen_backend(320, 180, error);
  REQUIRE_MESSAGE(backend, error);
  viewer::ViewerSettings settings;
  settings.panels.timeline = true;
  viewer::Viewer view(*backend, settings);
  REQUIRE_MESSAGE(view.init(error), error);
  viewer::Scene scene;
  scene.avatars.emplace_back();
  scene.avatars[0].set_skeleton(neuron_skeleton({}));
  viewer::ConnectionView connection;

  // Warm up first: llvmpipe compiles the shaders on the first draw (hundreds of ms).
  for (int i = 0; i < 2; ++i) view.frame(scene, connection, 1.0f / 60.0f);

  app::BackgroundLoad loader;
  loader.start(big);
  CHECK(loader.active());
  std::vector<double> seen;
  int frames_while_loading = 0;
  std::optional<Clip> clip;
  std::string load_error;
  const auto t0 = std::chrono::steady_clock::now();
  double longest_frame_ms = 0;
  while (!loader.poll(clip, load_error)) {
    scene.file.loading = true;
    scene.file.progress = static_cast<float>(loader.progress());
    seen.push_back(loader.progress());
    const auto f0 = std::chrono::steady_clock::now();
    view.frame(scene, connection, 1.0f / 60.0f);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - f0).count();
    if (frames_while_loading > 0)
      longest_frame_ms = std::max(longest_frame_ms, ms);  // after GL warm-up
    ++frames_while_loading;
    REQUIRE(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(120));
  }
  REQUIRE_MESSAGE(clip, load_error);
  const double load_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  MESSAGE("frames rendered while loading: " << frames_while_loading << " in " << load_ms
                                            << " ms, longest frame " << longest_frame_ms
                                            << " ms, file " << fs::file_size(big) / 1e6 << " MB");
  CHECK(clip->frame_count == source.frame_count);
  CHECK(clip->values == source.values);
  CHECK(loader.progress() == 1.0);
  CHECK_FALSE(loader.active());
  // Rendering went on, and the progress was seen part way and never went back.
  CHECK(frames_while_loading >= 3);
  CHECK(std::is_sorted(seen.begin(), seen.end()));
  CHECK(std::any_of(seen.begin(), seen.end(), [](double f) { return f > 0.0 && f < 1.0; }));

  // Cancelled: poll reports "cancelled" and no clip.
  loader.start(big);
  loader.cancel();
  while (!loader.poll(clip, load_error)) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  CHECK_FALSE(clip);
  CHECK(load_error == "cancelled");

  // A bad file: the reader's file:line:col message.
  const fs::path bad =
      mocap::test::source_dir() / "tests" / "corpus" / "bad_bvh" / "root-name-missing.bvh";
  loader.start(bad);
  while (!loader.poll(clip, load_error)) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  CHECK_FALSE(clip);
  CHECK(load_error.find("root-name-missing.bvh:2:5: expected a joint name after ROOT") !=
        std::string::npos);
}

TEST_CASE("File > Export > CSV: the current frame and the whole clip") {
  Loaded l;
  l.playback.clock().seek_frame(42);
  l.playback.update_avatar(l.scene.avatars[0]);
  const fs::path frame_csv = output_dir() / "export_frame_angles.csv";
  const fs::path clip_csv = output_dir() / "export_clip_angles.csv";
  const fs::path clip_pos = output_dir() / "export_clip_positions.csv";
  std::string message;
  REQUIRE(app::export_csv(l.scene, l.playback, {frame_csv.string(), false, false}, message));
  CHECK(message == "wrote 1 frame to " + frame_csv.string());
  std::ostringstream expected_frame;
  write_angles_csv_frame(l.playback.clip().skeleton, 42, 42.0 / 60.0, l.playback.clip().frame(42),
                         expected_frame);
  CHECK(read_text(frame_csv) == expected_frame.str());

  REQUIRE(app::export_csv(l.scene, l.playback, {clip_csv.string(), true, false}, message));
  CHECK(message == "wrote 480 frames to " + clip_csv.string());
  std::ostringstream expected_clip;
  write_angles_csv(l.playback.clip(), expected_clip);
  CHECK(read_text(clip_csv) == expected_clip.str());
  const std::string text = read_text(clip_csv);
  CHECK(std::count(text.begin(), text.end(), '\n') == 481);

  REQUIRE(app::export_csv(l.scene, l.playback, {clip_pos.string(), true, true}, message));
  CHECK(read_text(clip_pos).rfind("frame,time,Hips.x,Hips.y,Hips.z", 0) == 0);

  // Failures are messages, not crashes.
  CHECK_FALSE(
      app::export_csv(l.scene, l.playback, {"/nonexistent-dir/x.csv", false, false}, message));
  CHECK(message == "cannot write /nonexistent-dir/x.csv");
  app::PlaybackSource none;
  CHECK_FALSE(app::export_csv(l.scene, none, {clip_csv.string(), true, false}, message));
}

TEST_CASE("settings: load under the command line, session, save, load again") {
  const fs::path dir = output_dir() / "session_settings";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path path = dir / "settings.ini";
  {
    app::ViewerOptions s;
    s.view.order = EulerOrder::ZXY;
    s.view.overlay = viewer::OverlayMode::Name;
    s.view.units = viewer::Units::Metres;
    s.panels = "bones,timeline";
    s.speed = 0.5;
    s.loop = false;
    s.interp = InterpolationMode::Nearest;
    s.host = "10.0.0.7";
    s.port = 7003;
    s.view.recent_files = {"/a.bvh", "/b.bvh"};
    REQUIRE(save_settings(s, path));
  }
  // Which file: the given --config in a window; none for screenshots or --no-config.
  app::ViewerOptions o;
  o.config = path.string();
  o.given = {"config", "units", "speed"};
  o.view.units = viewer::Units::Centimetres;
  o.speed = 2.0;
  REQUIRE(settings_path_for(o) == path);
  app::ViewerOptions shot = o;
  shot.screenshot = "x.png";
  CHECK_FALSE(settings_path_for(shot));
  shot = o;
  shot.headless = true;
  CHECK_FALSE(settings_path_for(shot));
  shot = o;
  shot.no_config = true;
  CHECK_FALSE(settings_path_for(shot));

  CHECK(load_settings(path, o).warnings.empty());
  CHECK(o.view.order == EulerOrder::ZXY);
  CHECK(o.view.overlay == viewer::OverlayMode::Name);
  CHECK(o.panels == "bones,timeline");
  CHECK(o.loop == false);
  CHECK(o.interp == InterpolationMode::Nearest);
  CHECK(o.view.units == viewer::Units::Centimetres);  // given on the command line: it wins
  CHECK(o.speed == 2.0);
  CHECK(o.host == "10.0.0.7");
  CHECK(o.port == 7003);

  // The session changes a few things; saving and loading gives them back.
  o.view.order = EulerOrder::XYZ;
  o.view.overlay = viewer::OverlayMode::Sensor;
  o.view.overlay_hands = false;
  o.view.units = viewer::Units::Metres;
  o.view.panels.curves = o.view.panels.menu = true;
  o.panels = viewer::panels_to_list(o.view.panels);
  o.view.recent_files = {"/c.bvh", "/a.bvh"};
  o.speed = 3.0;
  o.loop = true;
  o.protocol = Transport::Udp;
  REQUIRE(save_settings(o, path));
  app::ViewerOptions again;
  CHECK(load_settings(path, again).warnings.empty());
  CHECK(settings_text(again) == settings_text(o));
  CHECK(again.view.order == EulerOrder::XYZ);
  CHECK(again.view.overlay == viewer::OverlayMode::Sensor);
  CHECK(app::get_option(again, "overlay-parts") == "body");
  CHECK(again.view.units == viewer::Units::Metres);
  CHECK(again.panels == "curves,menu");
  CHECK(again.speed == 3.0);
  CHECK(again.loop);
  CHECK(again.view.recent_files == std::vector<std::string>{"/c.bvh", "/a.bvh"});
  CHECK(again.protocol == Transport::Udp);
  CHECK(again.host == "10.0.0.7");
  viewer::PanelSet panels;
  std::string error;
  REQUIRE(viewer::parse_panels(again.panels, panels, error));
  CHECK(panels.curves);
  CHECK(panels.menu);
  CHECK_FALSE(panels.bones);
}

TEST_CASE("a screenshot never reads the user's settings.ini") {
  const fs::path config = output_dir() / "screenshot_config" / "mocap-viewer";
  fs::create_directories(config);
  std::ofstream(config / "settings.ini") << "panels = all\noverlay = name\n";
  const fs::path a = output_dir() / "no_settings_a.png", b = output_dir() / "no_settings_b.png";
  const std::string args = " --size 320x180 " + demo_path().string();
  REQUIRE(run_viewer("--headless --screenshot '" + a.string() + "'" + args, "no_settings_a") == 0);
  REQUIRE(run_viewer("--headless --screenshot '" + b.string() + "'" + args, "no_settings_b",
                     "env XDG_CONFIG_HOME='" + config.parent_path().string() + "' ") == 0);
  CHECK(read_text(a) == read_text(b));
}

TEST_CASE("command line: playback options are checked") {
  const std::string shot = "--headless --screenshot '" + (output_dir() / "opt.png").string() + "' ";
  const std::string demo = " '" + demo_path().string() + "'";
  CHECK(run_viewer(shot + "--range 5:1" + demo, "bad_range") == 2);
  CHECK(run_viewer(shot + "--range 0:480" + demo, "range_past_end") == 2);
  CHECK(run_viewer(shot + "--time 9" + demo, "time_past_end") == 2);
  CHECK(run_viewer(shot + "--speed 5" + demo, "speed_too_fast") != 0);
  CHECK(run_viewer(shot + "--interp cubic" + demo, "bad_interp") != 0);
  CHECK(run_viewer(shot + "--trail NoSuchJoint" + demo, "bad_trail") == 2);
  CHECK(run_viewer(shot + "--play --pause" + demo, "play_and_pause") != 0);
  CHECK(run_viewer(shot +
                       "--panels timeline,curves,menu --range 10:300 --time 1.5 --speed 0.5 "
                       "--no-loop --interp nearest --root-in-place --trail RightHand "
                       "--trail-seconds 0.5 --play" +
                       demo,
                   "all_playback_options") == 0);
}

namespace {
// The golden `name`, and its in-process twin (checked to render the same image) for what the
// image means: every joint on its colour, the timeline on `frame` with the range first..last,
// the selected RightForeArm's curve through the file's value at the playhead.
void golden(const std::string& name, const std::string& args, const fs::path& file,
            std::size_t frame, std::size_t first, std::size_t last) {
  const auto png = output_dir() / (name + ".png");
  fs::remove(png);
  const int code = run_viewer("--headless --screenshot '" + png.string() + "' " + args, name);
  INFO("mocap-viewer said: " << read_text(output_dir() / (name + ".log")));
  REQUIRE(code == 0);
  mocap::test::check_golden(name, png);
  const mocap::test::Image img = mocap::test::load_png(png);
  auto twin = mocap::test::twin_of(img, args);
  mocap::test::check_joint_colours(twin.render, twin.scene(), img);
  const mocap::test::BvhText text = mocap::test::read_bvh_text(file);
  mocap::test::check_timeline(twin.render, frame, text.frames, text.frame_time, first, last);
  mocap::test::check_curve_at_frame(twin.render, text, "RightForeArm", frame);
}
}  // namespace

TEST_CASE("golden: demo clip with the timeline, curves and a trail") {
  golden("demo_timeline_curves",
         "--size 960x540 --panels timeline,curves,status,menu --select RightForeArm --frame 200 "
         "--range 60:420 --trail RightHand --trail-seconds 1.5 '" +
             demo_path().string() + "'",
         demo_path(), 200, 60, 420);
}

TEST_CASE("golden: shared boxing clip with the timeline and curves") {
  if (!mocap::test::have_shared_data()) return;
  const fs::path boxing = mocap::test::shared_data_dir() / "bvh" / "pn-354-boxing-176f.bvh";
  golden("boxing_timeline_curves",
         "--size 960x540 --panels timeline,curves,status --select RightForeArm --frame 90 "
         "--trail RightHand '" +
             boxing.string() + "'",
         boxing, 90, 0, 175);
}

TEST_CASE("window session: settings.ini read at start, the command line wins, saved on exit") {
  if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0) {
    MESSAGE("SKIPPED: xvfb-run is not installed");
    return;
  }
  const fs::path dir = output_dir() / "window_session";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path ini = dir / "settings.ini";
  std::ofstream(ini) << "playback_speed = 0.5\nloop = true\noverlay = name\nunits = m\n";
  const int code = run_viewer("--config '" + ini.string() +
                                  "' --duration 1 --size 320x180 --speed 2 --no-loop '" +
                                  demo_path().string() + "'",
                              "window_session", std::string("timeout 60 ") + mocap::test::kXvfbRun);
  REQUIRE(code == 0);
  app::ViewerOptions saved;
  CHECK(load_settings(ini, saved).warnings.empty());
  CHECK(saved.speed == 2.0);  // given: wins, and is what the session ended with
  CHECK_FALSE(saved.loop);
  CHECK(saved.view.overlay == viewer::OverlayMode::Name);  // not given: from the file, kept
  CHECK(saved.view.units == viewer::Units::Metres);
  REQUIRE_FALSE(saved.view.recent_files.empty());
  CHECK(saved.view.recent_files[0] == fs::absolute(demo_path()).string());
  CHECK(fs::exists(dir / "imgui.ini"));  // the window layout, next to the settings
}
