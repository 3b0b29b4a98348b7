// The viewer's logic in-process on a real OSMesa context: picking against the drawn solids,
// the camera's orientation conventions, joint sides from names, the --panels list.
#include <glm/geometric.hpp>

#include "offscreen_viewer.h"
#include "stream/model/neuron_skeleton.h"
#include "test_support.h"
#include "viewer/camera/orbit_camera.h"
#include "viewer/input/picking.h"
#include "viewer/render/render_backend.h"
#include "viewer/viewer.h"

using namespace mocap;
using namespace mocap::viewer;

using mocap::test::OffscreenViewer;

TEST_CASE("picking a joint or a bone in the rendered T-pose selects its joint") {
  OffscreenViewer v;
  v.frame();
  // A joint's own sphere wins over the bone that ends in it (the bone tapers there).
  for (const char* name : {"LeftHand", "RightHand", "Head", "LeftFoot", "Hips"}) {
    const auto hit = v.view->pick_at(v.view->project(v.position(name)));
    REQUIRE_MESSAGE(hit, name);
    CHECK_MESSAGE(hit->joint == v.joint(name), name);
  }
  // Middle of the upper arm: the bone LeftArm -> LeftForeArm belongs to LeftArm.
  const glm::vec3 mid = (v.position("LeftArm") + v.position("LeftForeArm")) * 0.5f;
  const auto arm = v.view->pick_at(v.view->project(mid));
  REQUIRE(arm);
  CHECK(arm->joint == v.joint("LeftArm"));
  // Empty space above the head.
  CHECK_FALSE(v.view->pick_at(v.view->project(v.position("Head") + glm::vec3(0, 60, 0))));
}

TEST_CASE("picking in a hand close-up reaches each phalanx") {
  ViewerSettings s;
  s.camera = CameraPreset::LeftHand;
  OffscreenViewer v(s);
  v.frame();
  for (const char* name : {"LeftHandIndex1", "LeftHandIndex2", "LeftHandIndex3", "LeftHandPinky2",
                           "LeftHandThumb3", "LeftInHandMiddle"}) {
    const auto hit = v.view->pick_at(v.view->project(v.position(name)));
    REQUIRE_MESSAGE(hit, name);
    CHECK_MESSAGE(hit->joint == v.joint(name), name);
  }
}

TEST_CASE("front view: the actor faces the camera, its left hand on the image's right") {
  OffscreenViewer v;
  v.frame();
  const glm::vec2 left = v.view->project(v.position("LeftHand"));
  const glm::vec2 right = v.view->project(v.position("RightHand"));
  const glm::vec2 head = v.view->project(v.position("Head"));
  const glm::vec2 foot = v.view->project(v.position("LeftFoot"));
  CHECK(left.x > 240.0f);
  CHECK(right.x < 240.0f);
  CHECK(head.y < foot.y);  // upright: the head is higher on screen
  // The camera sits on +Z (in front of the actor, who faces +Z).
  CHECK(v.view->camera().eye().z > v.view->camera().target.z + 10.0f);
  // Framed: every joint inside the view.
  const Avatar& av = v.scene.avatars[0];
  for (std::size_t j = 0; j < av.skeleton.joints.size(); ++j) {
    const glm::vec2 p = v.view->project(av.joint_position(j));
    CHECK(p.x > 0.0f);
    CHECK(p.x < 480.0f);
    CHECK(p.y > 0.0f);
    CHECK(p.y < 270.0f);
  }
}

TEST_CASE("orbit camera presets and controls") {
  OrbitCamera c;
  c.set_angles(90.0f, 0.0f);  // side: camera on +X
  CHECK(c.eye().x > c.target.x + 1.0f);
  c.set_angles(0.0f, 89.0f);  // top
  CHECK(c.eye().y > c.target.y + 0.9f * c.distance);
  const float d = c.distance;
  c.zoom(1.0f);
  CHECK(c.distance < d);
  const glm::vec3 t = c.target;
  c.set_angles(0.0f, 0.0f);
  c.pan(100.0f, 0.0f, 500.0f);  // drag right: the scene follows the mouse, the target moves left
  CHECK(c.target.x < t.x);
  c.look_along(glm::vec3(0, -1, -1));
  CHECK(glm::length(c.forward() - glm::normalize(glm::vec3(0, -1, -1))) < 1e-3f);
}

TEST_CASE("joint sides and fingers from names") {
  CHECK(side_from_name("LeftArm") == Side::Left);
  CHECK(side_from_name("mixamorig:RightHandIndex1") == Side::Right);
  CHECK(side_from_name("LThigh") == Side::Left);
  CHECK(side_from_name("r_hip") == Side::Right);
  CHECK(side_from_name("hand.L") == Side::Left);
  CHECK(side_from_name("Hips") == Side::Centre);
  CHECK(side_from_name("Lumbar") == Side::Centre);  // "Lu": not a side prefix
  CHECK(side_from_name("Root") == Side::Centre);
  CHECK(finger_from_name("mixamorig:LeftHandPinky2"));
  CHECK_FALSE(finger_from_name("LeftHand"));
}

TEST_CASE("Neuron joints get stream index, bone ID, sensor and side") {
  Avatar av;
  av.set_skeleton(neuron_skeleton({NeuronVariant::AxisNeuron, true, true}));  // with reference
  REQUIRE(av.neuron);
  CHECK(av.row_count() == 59);
  const int rh = av.joint_of_row(16);
  REQUIRE(rh >= 0);
  const JointInfo& ji = av.joints[static_cast<std::size_t>(rh)];
  CHECK(ji.bone_id == 10);
  CHECK(ji.sensor_label == "0B");
  CHECK(ji.side == Side::Right);
  CHECK(av.joints[static_cast<std::size_t>(av.joint_of_row(40))].sensor_label == "-");
  CHECK(av.joints[static_cast<std::size_t>(av.neuron->reference_joint)].hidden);
  // Finger bones are far thinner than thighs, and never thinner than the floor.
  CHECK(av.bone_radius(3.0f) < av.bone_radius(48.0f) / 4.0f);
  CHECK(av.bone_radius(0.1f) > 0.2f);
}

TEST_CASE("--panels lists") {
  PanelSet p;
  std::string error;
  CHECK(parse_panels("all", p, error));
  CHECK((p.connection && p.settings && p.bones && p.status && p.help));
  CHECK(parse_panels("bones,status", p, error));
  CHECK((p.bones && p.status && !p.help && !p.connection));
  CHECK(parse_panels("none", p, error));
  CHECK_FALSE(p.bones);
  CHECK_FALSE(parse_panels("bones,nope", p, error));
  CHECK(error.find("nope") != std::string::npos);
}
