// The bone table reads right: a paused take shows its frame's values exactly as the file
// writes them (not a blend under the frame's number), fixed point at the chosen precision;
// a generic file's lengths in the units the setting says; and the table, the Open dialog and
// the cut-short question as golden images (OSMesa, in process and through the binary).
#include <sys/wait.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "app/session/playback_source.h"
#include "generated_takes.h"
#include "golden_semantics.h"
#include "image_compare.h"
#include "stream/bvh/bvh_reader.h"
#include "stream/bvh/bvh_writer.h"
#include "stream/model/demo_clip.h"
#include "test_support.h"
#include "viewer/number_format.h"
#include "viewer/render/render_backend.h"
#include "viewer/viewer.h"

using namespace mocap;
using mocap::test::output_dir;
namespace fs = std::filesystem;

namespace {

// A take of the demo motion written with exactly two decimals per value, as Axis Neuron
// exports write them (the table's default precision): 240 frames at 60 Hz.
fs::path two_decimal_take() {
  const Clip demo = make_demo_clip(4.0, 60.0);
  std::string text = bvh_header_text(demo.skeleton) +
                     "Frames: " + std::to_string(demo.frame_count) + "\nFrame Time: 0.016667\n";
  char buf[32];
  for (std::size_t f = 0; f < demo.frame_count; ++f) {
    for (std::size_t v = 0; v < demo.skeleton.values_per_frame; ++v) {
      std::snprintf(buf, sizeof buf, v ? " %.2f" : "%.2f", static_cast<double>(demo.frame(f)[v]));
      text += buf;
    }
    text += '\n';
  }
  const fs::path path = output_dir() / "table-two-decimals.bvh";
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

// The whitespace-separated values of motion line `frame` of a .bvh file, as written.
std::vector<std::string> file_tokens(const fs::path& path, std::size_t frame) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  while (std::getline(in, line) && line.rfind("Frame Time", 0) != 0) {
  }
  for (std::size_t f = 0; f <= frame && std::getline(in, line); ++f) {
  }
  std::istringstream words(line);
  std::vector<std::string> out;
  for (std::string w; words >> w;) out.push_back(w);
  return out;
}

std::string fixed(float v, int decimals) {
  char buf[viewer::kFixedTextSize];
  return std::string(viewer::format_fixed(v, decimals, buf));
}

struct Take {
  viewer::Scene scene;
  app::PlaybackSource playback;
  explicit Take(const fs::path& path) {
    app::install_clip(scene, playback, read_bvh_file(path), path.string());
  }
  viewer::Avatar& avatar() { return scene.avatars[0]; }
};

}  // namespace

TEST_CASE("paused on a frame, the table shows that frame exactly as the file writes it") {
  const fs::path path = two_decimal_take();  // values written with 2 decimals
  Take t(path);
  const Clip& clip = t.playback.clip();
  REQUIRE(clip.frame_count == 240);
  // Playing, the clock stops between frames 150 and 151; Space pauses there.
  t.playback.clock().seek_frame(150);
  t.playback.clock().play();
  t.playback.advance(0.4 * clip.frame_time);
  REQUIRE(t.playback.clock().fraction() > 0.3);
  t.playback.update_avatar(t.avatar());
  // While playing: the frame the clock stands on (the status line's), not the blend.
  CHECK(t.avatar().values == std::vector<float>(clip.frame(150).begin(), clip.frame(150).end()));
  viewer::UiRequests pause;
  pause.toggle_pause = true;
  t.playback.apply(pause);
  CHECK_FALSE(t.playback.clock().playing());
  CHECK(t.playback.clock().position() == 150.0);  // on the frame it names
  t.playback.update_avatar(t.avatar());
  t.playback.describe(t.scene);
  CHECK(t.scene.playback.frame == 150);
  // Every value's text at the default precision is the file's own text.
  const std::vector<std::string> tokens = file_tokens(path, 150);
  REQUIRE(tokens.size() == clip.skeleton.values_per_frame);
  std::size_t same = 0;
  for (std::size_t k = 0; k < tokens.size(); ++k) {
    const std::string shown = fixed(t.avatar().values[k], viewer::ViewerSettings{}.decimals);
    const std::string written = tokens[k] == "-0.00" ? "0.00" : tokens[k];
    CHECK_MESSAGE(shown == written, "value " << k << ": table " << shown << ", file " << tokens[k]);
    same += shown == written;
  }
  CHECK(same == tokens.size());
  // And the pose is that frame's.
  Pose pose(clip.skeleton);
  evaluate_pose(clip.skeleton, clip.frame(150), pose);
  for (std::size_t j = 0; j < clip.skeleton.joints.size(); ++j)
    REQUIRE(t.avatar().pose.joint_global[j] == pose.joint_global[j]);
}

TEST_CASE("the table's positions as drawn: centimetres as the file writes them, metres / 100") {
  // The right column dragged wide (as a splitter does), so that the position columns show.
  const fs::path path = two_decimal_take();
  const mocap::test::BvhText file = mocap::test::read_bvh_text(path);
  for (const bool metres : {false, true}) {
    CAPTURE(metres);
    Take t(path);
    t.playback.clock().seek_frame(150);
    t.playback.update_avatar(t.avatar());
    t.playback.describe(t.scene);
    mocap::test::InProcessRender r;
    std::string error;
    r.backend = viewer::make_offscreen_backend(2400, 1160, error);  // every row, every column
    REQUIRE_MESSAGE(r.backend, error);
    viewer::ViewerSettings settings;
    settings.deterministic = true;
    REQUIRE(viewer::parse_panels("bones", settings.panels, error));
    settings.units = metres ? viewer::Units::Metres : viewer::Units::Centimetres;
    r.view = std::make_unique<viewer::Viewer>(*r.backend, settings);
    REQUIRE_MESSAGE(r.view->init(error), error);
    r.view->layout().sizes().right = 1000.0f;
    for (int i = 0; i < 3; ++i) r.view->frame(t.scene, {}, 1.0f / 60.0f);
    mocap::test::capture_frame(r);
    const std::vector<std::string> lines = r.lines_in("Bones");
    mocap::test::TableExpect expect;
    expect.metres = metres;
    expect.min_rows = 59;
    expect.must_show = "Hips";
    mocap::test::check_table_matches_file(lines, file, 150, expect);
    // Every row drawn shows all six values: its three rotations and its three positions.
    std::size_t rows = 0;
    for (const mocap::test::TableRow& row : mocap::test::table_rows(lines)) {
      CAPTURE(row.index);
      CHECK(mocap::test::row_values(row, mocap::test::TableLayout::Neuron).size() == 6);
      ++rows;
    }
    CHECK(rows == 59);
  }
}

TEST_CASE("--time between two frames, paused: on the frame it names") {
  Take t(mocap::test::source_dir() / "assets" / "demo.bvh");
  app::ViewerOptions o;
  o.time = 1.2345;
  o.pause = true;
  std::string error;
  REQUIRE(app::apply_start_options(t.playback, o, false, error));
  CHECK(t.playback.clock().fraction() == 0.0);
  CHECK(t.playback.clock().frame() == 74);  // 1.2345 s at 60 fps
}

TEST_CASE("a generic file's units: inches and metres drawn at their real size") {
  Take t(mocap::test::generated_take("generic-zxy-19j-crlf").path);
  viewer::Avatar& av = t.avatar();
  REQUIRE_FALSE(av.neuron);
  t.playback.clock().seek_frame(100);
  t.playback.update_avatar(av);
  std::vector<glm::vec3> cm;
  for (std::size_t j = 0; j < av.skeleton.joints.size(); ++j) cm.push_back(av.joint_position(j));
  const float height = av.scale;
  const std::vector<float> values = av.values;
  av.set_unit_scale(viewer::centimetres_per(viewer::FileUnits::Inches));
  t.playback.update_avatar(av);
  for (std::size_t j = 0; j < cm.size(); ++j) {
    CHECK(av.joint_position(j).x == doctest::Approx(cm[j].x * 2.54f).epsilon(1e-4));
    CHECK(av.joint_position(j).y == doctest::Approx(cm[j].y * 2.54f).epsilon(1e-4));
    CHECK(av.joint_position(j).z == doctest::Approx(cm[j].z * 2.54f).epsilon(1e-4));
  }
  CHECK(av.scale == doctest::Approx(height * 2.54f));
  CHECK(av.values == values);  // the table still shows the file's numbers
  av.set_unit_scale(viewer::centimetres_per(viewer::FileUnits::Metres));
  CHECK(av.scale == doctest::Approx(height * 100.0f));
  // A Neuron skeleton is in centimetres whatever the setting for generic files says.
  Take neuron(mocap::test::source_dir() / "assets" / "demo.bvh");
  neuron.avatar().set_unit_scale(2.54f);
  CHECK(neuron.avatar().unit_scale == 1.0f);
}

namespace {

struct Screen {
  mocap::test::InProcessRender r;  // the viewer, and what its last frame drew
  viewer::Scene scene;
  viewer::ConnectionView connection;
  Screen(int w, int h, const char* panels) {
    std::string error;
    r.backend = viewer::make_offscreen_backend(w, h, error);
    REQUIRE_MESSAGE(r.backend, error);
    viewer::ViewerSettings settings;
    settings.deterministic = true;
    REQUIRE(viewer::parse_panels(panels, settings.panels, error));
    r.view = std::make_unique<viewer::Viewer>(*r.backend, settings);
    REQUIRE_MESSAGE(r.view->init(error), error);
    scene.avatars.emplace_back();
    scene.avatars.back().set_skeleton(neuron_skeleton({}));
  }
  viewer::Viewer& view() { return *r.view; }
  // Three frames (ImGui settles on the second), the last one checked against its baseline.
  void golden(const std::string& name) {
    for (int i = 0; i < 3; ++i) r.view->frame(scene, connection, 1.0f / 60.0f);
    mocap::test::capture_frame(r);
    const fs::path png = output_dir() / (name + ".png");
    std::string error;
    REQUIRE_MESSAGE(viewer::write_png(png, r.image.rgba, {r.image.width, r.image.height}, error),
                    error);
    mocap::test::check_golden(name, png);
  }
};

}  // namespace

TEST_CASE("the Open dialog: a folder's subfolders then its .bvh files, the path field ready") {
  // A fixed path: the dialog prints the folder it shows, and the image must not depend on
  // where the build tree is.
  const fs::path folder = "/tmp/mocap-viewer-open-dialog-golden";
  fs::create_directories(folder / "takes 2026");
  fs::create_directories(folder / "calibration");
  fs::create_directories(folder / ".hidden");
  for (const char* name : {"boxing.bvh", "wave-right-hand.bvh", "notes.txt", "T-pose.BVH"})
    std::ofstream(folder / name) << "HIERARCHY\n";
  Screen s(800, 500, "status,menu");
  s.view().open_file_dialog(folder.string());
  s.golden("open_dialog");
  // What the folder holds, listed here: its visible subfolders ("name/"), then its files
  // ending in .bvh in any case, each group in byte order.
  std::vector<std::string> dirs, files;
  for (const fs::directory_entry& e : fs::directory_iterator(folder)) {
    const std::string name = e.path().filename().string();
    std::string ext = e.path().extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (name[0] == '.') continue;
    if (e.is_directory())
      dirs.push_back(name + "/");
    else if (ext == ".bvh")
      files.push_back(name);
  }
  std::sort(dirs.begin(), dirs.end());
  std::sort(files.begin(), files.end());
  std::vector<std::string> want = dirs;
  want.insert(want.end(), files.begin(), files.end());
  REQUIRE(want.size() == 5);
  // The dialog as drawn: the folder line (the "up" button after it, its "p" cut at the
  // button's edge), then the list, then the Cancel line.
  const std::vector<std::string> lines = s.r.lines_in("Open a BVH file");
  const auto in = std::find(lines.begin(), lines.end(), "in " + folder.string() + " u?");
  REQUIRE_MESSAGE(in != lines.end(), "the folder line is not drawn");
  const auto cancel = std::find_if(lines.begin(), lines.end(),
                                   [](const std::string& l) { return l.rfind("Cancel", 0) == 0; });
  REQUIRE(cancel > in);
  CHECK(std::vector<std::string>(in + 1, cancel) == want);
}

TEST_CASE("a file cut short asks whether to open its readable frames") {
  Screen s(800, 500, "status,menu");
  const std::string lost =
      "/takes/session-3.bvh: dropped a partial last line 1041 (147 of 354 values)";
  const std::string ends = "/takes/session-3.bvh: the file ends after 1033 of 1034 declared frames";
  s.scene.file.cut_short = lost + "\n" + ends + "\n";
  s.scene.file.cut_short_frames = 1033;
  s.scene.file.cut_short_serial = 1;
  s.golden("cut_short_question");
  // The question as drawn: the reader's two lines, and the frame count on the button.
  const std::vector<std::string> lines = s.r.lines_in("File cut short");
  mocap::test::check_shows(lines, lost);
  mocap::test::check_shows(lines, ends);
  mocap::test::check_shows(lines, "Open the 1033 readable frames");
}
