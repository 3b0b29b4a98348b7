// The cameras that follow, in-process on a real OSMesa context: a hand close-up keeps the
// waving hand of the demo clip in the 3D view every frame (a fixed camera loses it), front
// is relative to the actor's facing (a take turned 90 degrees gives the same image) unless
// fixed in the world, the status says "free" once the user orbits, and a new skeleton is
// framed inside the 3D view of a screen full of panels.
#include <glm/geometric.hpp>

#include <algorithm>
#include <cstdio>

#include "image_compare.h"
#include "offscreen_viewer.h"
#include "stream/bvh/bvh_reader.h"
#include "stream/model/demo_clip.h"
#include "viewer/camera/camera_rig.h"

using namespace mocap;
using namespace mocap::viewer;
using mocap::test::OffscreenViewer;

namespace {

// The hand joint and every joint and end site below it, as screen points this frame.
template <class F>
void for_each_hand_point(const OffscreenViewer& v, int hand, F&& f) {
  const Avatar& av = v.scene.avatars[0];
  std::vector<char> below(av.skeleton.joints.size(), 0);
  below[static_cast<std::size_t>(hand)] = 1;
  for (std::size_t j = 0; j < below.size(); ++j) {
    const int p = av.skeleton.joints[j].parent;
    if (p >= 0 && below[static_cast<std::size_t>(p)]) below[j] = 1;
    if (below[j]) f(v.view->project(av.joint_position(j)));
  }
  for (std::size_t e = 0; e < av.skeleton.end_sites.size(); ++e)
    if (below[static_cast<std::size_t>(av.skeleton.end_sites[e].parent)])
      f(v.view->project(av.pose.end_site_position[e] + av.offset));
}

bool inside(const glm::vec4& r, glm::vec2 p) {
  return p.x >= r.x && p.y >= r.y && p.x <= r.x + r.z && p.y <= r.y + r.w;
}

struct WaveRun {
  int frames = 0, frames_out = 0;
  float worst_off_centre = 0.0f;  // the hand's centroid from the view's centre (half heights)
};

// Plays the demo clip's whole wave under a right-hand close-up applied at frame 0 (the hand
// hanging); `fixed`: the camera then stays put (the user took it over).
WaveRun play_wave(bool fixed) {
  ViewerSettings s;
  s.camera = CameraPreset::RightHand;
  OffscreenViewer v(s);
  const Clip clip = make_demo_clip(10.0, 60.0);
  v.scene.avatars[0].set_skeleton(clip.skeleton);
  v.scene.avatars[0].set_values(clip.frame(0));
  v.frame();
  if (fixed) v.view->camera_rig().orbit(0.0f, 0.0f);
  const int hand = v.joint("RightHand");
  REQUIRE(hand >= 0);
  WaveRun run;
  for (std::size_t f = 0; f < clip.frame_count; ++f) {
    v.scene.avatars[0].set_values(clip.frame(f));
    v.frame();
    const glm::vec4 r = v.view->view_rect();
    bool out = false;
    glm::vec2 sum(0.0f);
    int n = 0;
    for_each_hand_point(v, hand, [&](glm::vec2 p) {
      out = out || !inside(r, p);
      sum += p;
      ++n;
    });
    const glm::vec2 centre(r.x + r.z * 0.5f, r.y + r.w * 0.5f);
    run.worst_off_centre =
        std::max(run.worst_off_centre, glm::length(sum / float(n) - centre) / (r.w * 0.5f));
    run.frames_out += out;
    ++run.frames;
    if (f == 300) {  // mid-wave, to look at
      mocap::test::Image img;
      glm::ivec2 size;
      v.view->read_pixels(img.rgba, size);
      img.width = size.x;
      img.height = size.y;
      mocap::test::save_png(
          mocap::test::output_dir() / (fixed ? "wave_hand_fixed.png" : "wave_hand_following.png"),
          img);
    }
  }
  return run;
}

// The demo clip turned by `yaw` degrees about the vertical: the hips' position turned, and
// the angle added to the hips' Yrotation (their order is Y first, so Ry(a) Ry(y) Rx Rz).
Clip turned(Clip clip, float yaw) {
  const Joint& hips = clip.skeleton.joints[0];
  REQUIRE(hips.channels.size() == 6);
  REQUIRE(hips.channels[0] == Channel::Xposition);
  REQUIRE(hips.channels[2] == Channel::Zposition);
  REQUIRE(hips.channels[3] == Channel::Yrotation);
  const float c = std::cos(glm::radians(yaw)), s = std::sin(glm::radians(yaw));
  for (std::size_t f = 0; f < clip.frame_count; ++f) {
    float* v = clip.values.data() + f * clip.skeleton.values_per_frame + hips.first_value;
    const float x = v[0], z = v[2];
    v[0] = x * c + z * s;
    v[2] = -x * s + z * c;
    v[3] += yaw;
  }
  return clip;
}

struct FrontShot {
  std::vector<glm::vec2> joints;  // every joint on screen
  mocap::test::Image image;
};
// The front view of `clip` at `frame` in a real viewer, handed to `f`.
template <class F>
auto with_front_view(const Clip& clip, std::size_t frame, bool world, F&& f) {
  ViewerSettings s;
  s.camera_world = world;
  OffscreenViewer v(s, 320, 400);
  v.scene.avatars[0].set_skeleton(clip.skeleton);
  v.scene.avatars[0].set_values(clip.frame(frame));
  for (int i = 0; i < 3; ++i) v.frame();
  return f(v);
}

FrontShot front_shot(const Clip& clip, std::size_t frame, bool world) {
  return with_front_view(clip, frame, world, [](OffscreenViewer& v) {
    FrontShot shot;
    const Avatar& av = v.scene.avatars[0];
    for (std::size_t j = 0; j < av.skeleton.joints.size(); ++j)
      shot.joints.push_back(v.view->project(av.joint_position(j)));
    glm::ivec2 size;
    v.view->read_pixels(shot.image.rgba, size);
    shot.image.width = size.x;
    shot.image.height = size.y;
    return shot;
  });
}

float worst_joint_difference(const FrontShot& a, const FrontShot& b) {
  float worst = 0.0f;
  for (std::size_t j = 0; j < a.joints.size(); ++j)
    worst = std::max(worst, glm::length(a.joints[j] - b.joints[j]));
  return worst;
}

}  // namespace

TEST_CASE("the right-hand close-up follows the hand through the demo's wave") {
  const WaveRun following = play_wave(false);
  const WaveRun fixed = play_wave(true);
  std::printf(
      "hand close-up over %d frames of the wave: following %d frames with part of the "
      "hand outside the view (its centroid at most %.2f half-heights from the centre); "
      "fixed camera %d frames (%.2f)\n",
      following.frames, following.frames_out, following.worst_off_centre, fixed.frames_out,
      fixed.worst_off_centre);
  CHECK(following.frames_out == 0);
  CHECK(following.worst_off_centre < 0.6f);
  // Without following, the hand leaves the view for most of the wave.
  CHECK(fixed.frames_out > fixed.frames / 4);
}

TEST_CASE("front is relative to the actor's facing: a take turned 90 degrees looks the same") {
  const Clip clip = make_demo_clip(10.0, 60.0);
  const Clip side = turned(clip, 90.0f);
  const FrontShot a = front_shot(clip, 120, false);
  const FrontShot b = front_shot(side, 120, false);
  const float joints = worst_joint_difference(a, b);
  const auto pixels = mocap::test::compare_images(a.image, b.image, 16);
  mocap::test::save_png(mocap::test::output_dir() / "front_facing_unturned.png", a.image);
  mocap::test::save_png(mocap::test::output_dir() / "front_facing_turned.png", b.image);
  std::printf(
      "front view, take turned 90 deg: joints differ by at most %.2f px, %.3f %% of "
      "the pixels differ\n",
      joints, 100.0 * pixels.fraction());
  CHECK(joints < 1.5f);
  // What differs is the world's axis lines on the ground: X (red) now runs where Z (blue) ran.
  CHECK(pixels.fraction() < 0.02);
  // Fixed in the world, the turned take shows the actor's side.
  const FrontShot w = front_shot(side, 120, true);
  mocap::test::save_png(mocap::test::output_dir() / "front_world_turned.png", w.image);
  CHECK(worst_joint_difference(a, w) > 20.0f);
}

namespace {

// How the actor is seen: the actor's right-to-left shoulder line and its forward (the
// hips' +z, the Neuron rest pose's forward: skeleton.md, "x the actor's left, z forward")
// in the camera's frame. Seen from the front, left is to the right on screen (x > 0) and
// forward points at the camera (+z in view space); seen side-on both are near 0.
struct Seen {
  float across = 0.0f;   // view-space x of the unit right->left shoulder line
  float towards = 0.0f;  // view-space z of the unit forward of the hips
};
Seen how_seen(const Clip& clip, std::size_t frame, bool world) {
  return with_front_view(clip, frame, world, [](OffscreenViewer& v) {
    const glm::mat3 view(v.view->camera().view());
    const Avatar& av = v.scene.avatars[0];
    const glm::vec3 line = v.position("LeftArm") - v.position("RightArm");
    const glm::vec3 forward =
        glm::mat3(av.pose.joint_global[static_cast<std::size_t>(v.joint("Hips"))]) *
        glm::vec3(0, 0, 1);
    return Seen{(view * glm::normalize(line)).x, (view * glm::normalize(forward)).z};
  });
}

}  // namespace

TEST_CASE("front shows the actor's front when the hips face sideways (real take, turned demo)") {
  // The real take: sitting down, recorded with the hips turned about 71 degrees from +z.
  const std::filesystem::path file =
      mocap::test::shared_data_dir() / "bvh" / "pn-354-sitting-down.bvh";
  if (mocap::test::have_shared_data()) {
    const Clip take = read_bvh_file(file, BvhReadOptions{});
    const Seen front = how_seen(take, 0, false), world = how_seen(take, 0, true);
    std::printf(
        "%s frame 0, front: shoulder line %.2f across, hips forward %.2f towards the "
        "camera; world-fixed front: %.2f, %.2f\n",
        file.filename().string().c_str(), front.across, front.towards, world.across, world.towards);
    CHECK(front.across > 0.9f);
    CHECK(front.towards > 0.9f);
    CHECK(std::abs(world.across) < 0.5f);  // fixed in the world: the actor's side
  }
  // The demo turned to face +x and -x: still seen from the front.
  for (float yaw : {90.0f, -90.0f}) {
    const Seen s = how_seen(turned(make_demo_clip(2.0, 60.0), yaw), 60, false);
    CAPTURE(yaw);
    CHECK(s.across > 0.9f);
    CHECK(s.towards > 0.9f);
  }
}

TEST_CASE("facing from the hips: the yaw of the hips' forward on the ground") {
  const Clip clip = make_demo_clip(10.0, 60.0);
  Avatar av;
  av.set_skeleton(clip.skeleton);
  av.set_values(clip.frame(0));
  const float straight = facing_yaw_deg(av);
  const Clip side = turned(clip, 90.0f);
  av.set_values(side.frame(0));
  CHECK(facing_yaw_deg(av) - straight == doctest::Approx(90.0f).epsilon(0.001));
  const Clip back = turned(clip, -150.0f);
  av.set_values(back.frame(0));
  CHECK(std::remainder(facing_yaw_deg(av) - straight + 150.0f, 360.0f) ==
        doctest::Approx(0.0f).epsilon(0.001));
}

TEST_CASE("the status says free once the user orbits, and a preset follows again") {
  OffscreenViewer v;
  v.frame();
  CameraRig& rig = v.view->camera_rig();
  CHECK(rig.mode_name() == "front");
  rig.zoom(1.0f);  // zooming keeps the view following
  CHECK(rig.mode_name() == "front");
  rig.orbit(40.0f, 0.0f);
  CHECK(rig.free());
  CHECK(rig.mode_name() == "free");
  v.view->settings().follow_hips = true;
  CHECK(rig.mode_name() == "free, follow hips");
  v.view->apply_camera_preset(CameraPreset::Side, v.scene);
  CHECK(rig.mode_name() == "side");
  v.view->settings().camera_world = true;
  CHECK(rig.mode_name() == "side (world)");
}

TEST_CASE("--orbit: the camera where it says at every framing, free, until the user moves it") {
  ViewerSettings s;
  s.orbit = mocap::viewer::OrbitView{-60.0f, 30.0f, 250.0f, glm::vec3(1.0f, 100.0f, -2.0f)};
  OffscreenViewer v(s);
  v.frame();
  CameraRig& rig = v.view->camera_rig();
  const auto at_orbit = [&] {
    const mocap::viewer::OrbitCamera& c = rig.camera();
    return c.yaw_deg == -60.0f && c.pitch_deg == 30.0f && c.distance == 250.0f &&
           c.target == glm::vec3(1.0f, 100.0f, -2.0f);
  };
  CHECK(at_orbit());
  CHECK(rig.mode_name() == "free");
  REQUIRE(rig.free_view().has_value());
  CHECK(rig.free_view()->yaw_deg == -60.0f);
  CHECK(rig.free_view()->target == glm::vec3(1.0f, 100.0f, -2.0f));
  // A new skeleton is framed through --orbit again (a file loaded after the first frame).
  v.scene.avatars[0].set_skeleton(mocap::make_demo_clip(1.0, 60.0).skeleton);
  v.frame();
  CHECK(at_orbit());
  // Without a target, the camera turns about the framed centre.
  v.view->settings().orbit->target.reset();
  v.scene.avatars[0].set_skeleton(mocap::neuron_skeleton({}));
  v.frame();
  CHECK(rig.camera().yaw_deg == -60.0f);
  CHECK(rig.camera().target != glm::vec3(1.0f, 100.0f, -2.0f));
  // The user's hands on the camera forget it: the next framing is the preset's.
  rig.orbit(10.0f, 0.0f);
  CHECK_FALSE(v.view->settings().orbit.has_value());
  v.view->apply_camera_preset(CameraPreset::Front, v.scene);
  CHECK_FALSE(rig.free_view().has_value());
}

TEST_CASE("a new skeleton, and F, frame every joint inside the 3D view of a full screen") {
  ViewerSettings s;
  std::string error;
  REQUIRE(parse_panels("all", s.panels, error));
  OffscreenViewer v(s, 1280, 720);
  v.frame();
  auto all_inside = [&] {
    const glm::vec4 r = v.view->view_rect();
    const Avatar& av = v.scene.avatars[0];
    int out = 0;
    for (std::size_t j = 0; j < av.skeleton.joints.size(); ++j)
      out += !av.joints[j].hidden && !inside(r, v.view->project(av.joint_position(j)));
    return out;
  };
  CHECK(all_inside() == 0);
  // A file that stands 5 m away from the origin: framed when its skeleton arrives.
  Clip clip = turned(make_demo_clip(1.0, 60.0), 0.0f);
  for (std::size_t f = 0; f < clip.frame_count; ++f)
    clip.values[f * clip.skeleton.values_per_frame] += 500.0f;
  v.scene.avatars[0].set_skeleton(clip.skeleton);
  v.scene.avatars[0].set_values(clip.frame(0));
  v.frame();
  CHECK(all_inside() == 0);
  // The user zooms right in and orbits; F frames it all again.
  v.view->camera_rig().zoom(12.0f);
  v.view->camera_rig().orbit(200.0f, 50.0f);
  v.frame();
  CHECK(all_inside() > 0);
  v.view->frame_all(v.scene);
  v.frame();
  CHECK(all_inside() == 0);
}

TEST_CASE("front turns with the actor when it turns round, not with the pelvis' sway") {
  const Clip clip = make_demo_clip(10.0, 60.0);
  const Clip round = turned(clip, 120.0f);
  OffscreenViewer v;
  v.scene.avatars[0].set_skeleton(clip.skeleton);
  v.scene.avatars[0].set_values(clip.frame(0));
  v.frame();
  const float start = v.view->camera().yaw_deg;
  float sway = 0.0f;
  for (std::size_t f = 0; f < 120; ++f) {  // two seconds of walking in place
    v.scene.avatars[0].set_values(clip.frame(f));
    v.frame();
    sway = std::max(sway, std::abs(std::remainder(v.view->camera().yaw_deg - start, 360.0f)));
  }
  CHECK(sway < 0.01f);
  for (std::size_t f = 0; f < 90; ++f) {  // turned round: 1.5 s later the camera is in front
    v.scene.avatars[0].set_values(round.frame(f));
    v.frame();
  }
  const float turn = std::remainder(v.view->camera().yaw_deg - start, 360.0f);
  CHECK(std::abs(turn - 120.0f) < 3.0f);
}
