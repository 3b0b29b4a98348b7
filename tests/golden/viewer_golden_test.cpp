// Golden images of the real mocap-viewer binary (--headless --screenshot through OSMesa),
// plus checks on what the images mean (which side the left hand is on) and on the command
// line's failure paths (no display, bad options).
#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "command_line_twin.h"
#include "golden_semantics.h"
#include "image_compare.h"
#include "stream/model/neuron_skeleton.h"
#include "test_support.h"

namespace {

using mocap::test::Image;
namespace viewer = mocap::viewer;
using mocap::test::output_dir;
using mocap::test::shared_data_dir;

struct RunResult {
  int exit_code = -1;
  std::string output;  // stdout + stderr
};

RunResult run_viewer(const std::string& args, const std::string& log_name,
                     const std::string& env_prefix = "") {
  const auto log = output_dir() / (log_name + ".log");
  const std::string command = env_prefix + "'" + std::string(MOCAP_VIEWER_EXE) + "' " + args +
                              " > '" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  RunResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  r.output.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return r;
}

// The window tests run under Xvfb (leak checking off there only; the OSMesa runs keep it).
constexpr const char* kXvfb = mocap::test::kXvfbRun;

// Renders `name` with `args` and checks it against its baseline; returns the image.
Image golden(const std::string& name, const std::string& args) {
  const auto png = output_dir() / (name + ".png");
  std::filesystem::remove(png);
  const RunResult r = run_viewer("--headless --screenshot '" + png.string() + "' " + args, name);
  INFO("mocap-viewer said: " << r.output);
  REQUIRE(r.exit_code == 0);
  mocap::test::check_golden(name, png);
  return mocap::test::load_png(png);
}

// The golden `name` and what it means: the binary's image, its in-process twin (checked to
// agree with it) and every joint on its colour in the binary's image (`hidden` of them may be
// behind other bones).
mocap::test::CommandLineTwin golden_with_twin(const std::string& name, const std::string& args,
                                              std::size_t hidden = 0) {
  const Image img = golden(name, args);
  REQUIRE(!img.empty());
  mocap::test::CommandLineTwin twin = mocap::test::twin_of(img, args);
  mocap::test::check_joint_colours(twin.render, twin.scene(), img, hidden);
  return twin;
}

// The joint names of `scene`'s avatar 0 as a file's (the T-pose has no file).
mocap::test::BvhText names_only(const viewer::Scene& scene) {
  mocap::test::BvhText t;
  for (const auto& j : scene.avatars[0].skeleton.joints) t.joints.push_back(j.name);
  return t;
}

std::string shared_file(const char* name) {
  return "'" + (shared_data_dir() / "bvh" / name).string() + "'";
}

// Pixels of the skeleton's side colours: cool blue (left side) and warm orange (right side).
// Green tells them from the grid's axis lines (red X: g == b; blue Z: g close to r).
bool is_left_colour(const unsigned char* p) {
  return p[2] > p[0] + 50 && p[1] > p[0] + 35 && p[2] > 100;
}
bool is_right_colour(const unsigned char* p) {
  return p[0] > p[2] + 50 && p[1] > p[2] + 20 && p[0] > 100;
}

struct SideCounts {
  std::size_t left_in_left_half = 0, left_in_right_half = 0;
  std::size_t right_in_left_half = 0, right_in_right_half = 0;
};
SideCounts count_sides(const Image& img) {
  SideCounts c;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      // A band down the middle is left out: the spine and the grid's blue Z axis are there.
      if (std::abs(x - img.width / 2) < img.width / 20) continue;
      const unsigned char* p = img.at(x, y);
      const bool right_half = x >= img.width / 2;
      if (is_left_colour(p)) (right_half ? c.left_in_right_half : c.left_in_left_half)++;
      if (is_right_colour(p)) (right_half ? c.right_in_right_half : c.right_in_left_half)++;
    }
  return c;
}

// The binary's T-pose screenshot rendered again in this process with the same settings: the
// two images must agree (so the in-process camera is the binary's), and every joint's
// projection must land on its colour in the binary's image.
void check_tpose_meaning(const Image& shot, viewer::ViewerSettings settings) {
  viewer::Scene scene;
  scene.avatars.emplace_back();
  scene.avatars[0].set_skeleton(mocap::neuron_skeleton({}));
  const auto twin = mocap::test::render_in_process(scene, settings, shot.width, shot.height);
  const mocap::test::GoldenTolerance tolerance;
  CHECK_MESSAGE(mocap::test::passes(
                    mocap::test::compare_images(shot, twin.image, tolerance.channel), tolerance),
                "the in-process twin renders another image than the binary");
  mocap::test::check_joint_colours(twin, scene, shot);
}

}  // namespace

TEST_CASE("T-pose from the front: upright, facing the camera, left side on the image's right") {
  const Image img = golden("tpose_front", "--size 640x360");
  REQUIRE(!img.empty());
  check_tpose_meaning(img, {});
  const SideCounts c = count_sides(img);
  MESSAGE("left-colour pixels: " << c.left_in_left_half << " | " << c.left_in_right_half
                                 << ", right-colour pixels: " << c.right_in_left_half << " | "
                                 << c.right_in_right_half);
  // The actor's left (blue) is on the image's right, its right (orange) on the image's left.
  CHECK(c.left_in_right_half > 200);
  CHECK(c.left_in_left_half < c.left_in_right_half / 20);
  CHECK(c.right_in_left_half > 200);
  CHECK(c.right_in_right_half < c.right_in_left_half / 20);
  // Upright: the arms (the widest coloured rows) are in the upper half, the feet low.
  int widest_row = 0;
  int widest = 0;
  for (int y = 0; y < img.height; ++y) {
    int first = -1, last = -1;
    for (int x = 0; x < img.width; ++x)
      if (is_left_colour(img.at(x, y)) || is_right_colour(img.at(x, y))) {
        if (first < 0) first = x;
        last = x;
      }
    if (first >= 0 && last - first > widest) {
      widest = last - first;
      widest_row = y;
    }
  }
  CHECK(widest > img.width / 3);
  CHECK(widest_row < img.height / 2);
}

TEST_CASE("left-hand close-up with sensor IDs") {
  const Image img =
      golden("left_hand_sensors", "--size 640x360 --camera left-hand --overlay sensor");
  REQUIRE(!img.empty());
  viewer::ViewerSettings settings;
  settings.camera = viewer::CameraPreset::LeftHand;
  settings.overlay = viewer::OverlayMode::Sensor;
  check_tpose_meaning(img, settings);
  const SideCounts c = count_sides(img);
  CHECK(c.left_in_left_half + c.left_in_right_half > 5000);  // the hand fills the view
  CHECK(c.right_in_left_half + c.right_in_right_half == 0);  // nothing of the right side
}

TEST_CASE("T-pose with every panel open") {
  auto twin = golden_with_twin(
      "tpose_all_panels", "--size 1280x720 --panels all --overlay sensor --select LeftHandIndex2");
  // The bone table's rows are the skeleton's joints in order (its value columns are beyond
  // the panel's edge), the selected one among them; the status line says the selection.
  mocap::test::TableExpect table;
  table.min_rows = 8;
  table.must_show = "LeftHandIndex2";
  table.values_shown = false;
  mocap::test::check_table_matches_file(twin.render.lines_in("Bones"), names_only(twin.scene()), 0,
                                        table);
  const auto status = twin.render.lines_in("##status");
  mocap::test::check_shows(status, "labels sensor ID");
  mocap::test::check_shows(status, "59 joints");
  mocap::test::check_shows(status, "selected LeftHandIndex2");
}

TEST_CASE("screenshots are deterministic: the same command gives the same bytes") {
  const auto a = output_dir() / "determinism_a.png", b = output_dir() / "determinism_b.png";
  const std::string args = " --size 320x180 --panels all --overlay sensor";
  REQUIRE(run_viewer("--headless --screenshot '" + a.string() + "'" + args, "det_a").exit_code ==
          0);
  REQUIRE(run_viewer("--headless --screenshot '" + b.string() + "'" + args, "det_b").exit_code ==
          0);
  std::ifstream fa(a, std::ios::binary), fb(b, std::ios::binary);
  const std::string da((std::istreambuf_iterator<char>(fa)), std::istreambuf_iterator<char>());
  const std::string db((std::istreambuf_iterator<char>(fb)), std::istreambuf_iterator<char>());
  CHECK(!da.empty());
  CHECK(da == db);
}

TEST_CASE("window mode without a display says so in one line and exits 1") {
  // A window start reads the user's settings.ini (a saved --demo or endpoint would change
  // what it does): an empty configuration home, so the run depends on nothing outside it.
  const auto home = output_dir() / "no_display_home";
  std::filesystem::remove_all(home);
  std::filesystem::create_directories(home);
  const RunResult r = run_viewer("", "no_display",
                                 "env -u DISPLAY -u WAYLAND_DISPLAY HOME='" + home.string() +
                                     "' XDG_CONFIG_HOME='" + home.string() + "/.config' ");
  CHECK(r.exit_code == 1);
  CHECK(r.output.find("--headless --screenshot OUT.png") != std::string::npos);
  CHECK(std::count(r.output.begin(), r.output.end(), '\n') == 1);
}

TEST_CASE("bad viewer options are clear errors") {
  CHECK(run_viewer("--headless --screenshot x.png --panels bogus", "bad_panels").exit_code == 2);
  CHECK(run_viewer("--headless --screenshot x.png --select NoSuchBone", "bad_select").exit_code ==
        2);
  CHECK(run_viewer("--headless", "headless_no_screenshot").exit_code == 2);
  const RunResult missing = run_viewer(
      "--headless --screenshot '" + (output_dir() / "missing.png").string() + "' /nonexistent.bvh",
      "missing_file");
  CHECK(missing.exit_code == 1);
  CHECK(missing.output.find("/nonexistent.bvh") != std::string::npos);
  // The project's own clip (480 frames): a frame beyond it is an error naming the count.
  const RunResult r =
      run_viewer("--headless --screenshot x.png --frame 9999 '" +
                     (mocap::test::source_dir() / "assets" / "demo.bvh").string() + "'",
                 "bad_frame");
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("480 frames") != std::string::npos);
}

TEST_CASE("the GLFW window path (under Xvfb) renders the same image as OSMesa") {
  if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0) {
    MESSAGE("SKIPPED: xvfb-run is not installed");
    return;
  }
  const auto window_png = output_dir() / "window_tpose.png";
  const auto headless_png = output_dir() / "window_tpose_headless.png";
  const std::string args = " --size 320x180 --overlay sensor --panels status";
  const RunResult w =
      run_viewer("--screenshot '" + window_png.string() + "'" + args, "window", kXvfb);
  INFO("window run said: " << w.output);
  REQUIRE(w.exit_code == 0);
  REQUIRE(run_viewer("--headless --screenshot '" + headless_png.string() + "'" + args,
                     "window_headless")
              .exit_code == 0);
  const Image a = mocap::test::load_png(window_png), b = mocap::test::load_png(headless_png);
  const mocap::test::GoldenTolerance tolerance;
  const auto r = mocap::test::compare_images(a, b, tolerance.channel);
  CHECK(r.same_size);
  CHECK(mocap::test::passes(r, tolerance));
}

// The real recordings of ../shared/data/ (an extra layer: the T-pose, demo and generated
// goldens cover the same views without it). One test case, so a clone without ../shared/
// reports one skip here.
TEST_CASE("real recordings (../shared/data): boxing and generic goldens, a window playing a clip") {
  if (!mocap::test::have_shared_data()) return;
  const auto boxing =
      mocap::test::read_bvh_text(shared_data_dir() / "bvh" / "pn-354-boxing-176f.bvh");
  const auto mixamo =
      mocap::test::read_bvh_text(shared_data_dir() / "bvh" / "generic-mixamo-55j-zyx.bvh");
  SUBCASE("boxing clip, frame 60, with the bone table") {
    // (The left little finger's tip is behind the selected right forearm, guarding the face.)
    auto twin = golden_with_twin("boxing_f60_bones",
                                 "--size 800x450 --frame 60 --panels bones --select RightForeArm " +
                                     shared_file("pn-354-boxing-176f.bvh"),
                                 1);
    // At 800 px the table shows #, ID, name, short name and sensor; its values are beyond
    // the panel's edge: the rows are the file's joints, RightForeArm among them.
    mocap::test::TableExpect table;
    table.min_rows = 20;
    table.must_show = "RightForeArm";
    table.values_shown = false;
    mocap::test::check_table_matches_file(twin.render.lines_in("Bones"), boxing, 60, table);
  }

  SUBCASE("boxing clip, frame 60, right-hand close-up with bone IDs") {
    // (The spine's joint is behind the right arm in this close-up.)
    golden_with_twin("boxing_f60_right_hand",
                     "--size 640x360 --frame 60 --camera right-hand --overlay id --overlay-parts "
                     "hands " +
                         shared_file("pn-354-boxing-176f.bvh"),
                     1);
  }

  SUBCASE("generic (non-Neuron) mixamo file with joint names") {
    const std::string args =
        "--size 640x360 --overlay name " + shared_file("generic-mixamo-55j-zyx.bvh");
    const Image img = golden("generic_mixamo_names", args);
    REQUIRE(!img.empty());
    const SideCounts c = count_sides(img);
    // Left/Right from the joint names ("mixamorig:LeftArm"): both sides coloured, left on the
    // right.
    CHECK(c.left_in_right_half > c.left_in_left_half);
    CHECK(c.right_in_left_half > c.right_in_right_half);
    auto twin = mocap::test::twin_of(img, args);
    mocap::test::check_joint_colours(twin.render, twin.scene(), img);
  }

  SUBCASE("bone table of a generic file: full names, no sensor column, fixed point") {
    // A generic file's row: #, the name (elided in the middle when long), the rotations in
    // the file's order: the file's values of frame 30.
    mocap::test::TableExpect table;
    table.layout = mocap::test::TableLayout::Generic;
    table.min_rows = 30;
    table.must_show = "mixamorig:Hips";
    auto wide = golden_with_twin("generic_bones_table",
                                 "--size 1280x720 --panels bones,settings "
                                 "--frame 30 " +
                                     shared_file("generic-mixamo-55j-zyx.bvh"));
    mocap::test::check_table_matches_file(wide.render.lines_in("Bones"), mixamo, 30, table);
    // Narrow: the names elided in the middle, both ends kept.
    auto narrow =
        golden_with_twin("generic_bones_narrow", "--size 800x450 --panels bones --frame 30 " +
                                                     shared_file("generic-mixamo-55j-zyx.bvh"));
    table.min_rows = 15;
    mocap::test::check_table_matches_file(narrow.render.lines_in("Bones"), mixamo, 30, table);
  }

  SUBCASE("the window plays a clip and closes after --duration") {
    if (std::system("command -v xvfb-run > /dev/null 2>&1") != 0) {
      MESSAGE("SKIPPED: xvfb-run is not installed");
      return;
    }
    const RunResult r =
        run_viewer("--duration 1.5 --size 640x360 " + shared_file("pn-354-boxing-176f.bvh"),
                   "window_play", std::string("timeout 30 ") + kXvfb);
    INFO("window run said: " << r.output);
    CHECK(r.exit_code == 0);
  }
}
