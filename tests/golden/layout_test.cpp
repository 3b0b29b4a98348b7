// The docked layout: at 800x600, 1280x720 and 1920x1080 with every panel open the 3D view is
// the area no panel covers, the skeleton is framed inside it (every joint and end site
// projected and compared with the rectangle), the real binary prints that rectangle as
// "view: X Y W H", and at 1280x720 the view keeps at least a third of the window; what the
// image shows (joint colours, the table's rows, the timeline's frame) is checked through an
// in-process twin of the same command line.
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "command_line_twin.h"
#include "golden_semantics.h"
#include "image_compare.h"
#include "stream/bvh/bvh_reader.h"
#include "test_support.h"
#include "viewer/render/render_backend.h"
#include "viewer/viewer.h"

namespace {

using namespace mocap;
namespace fs = std::filesystem;

struct Shot {
  int exit_code = -1;
  std::string output;
  glm::vec4 view{-1};
};

// The real binary's screenshot and the view line it prints.
Shot run_screenshot(const fs::path& png, const std::string& args) {
  const fs::path log = png.string() + ".log";
  const std::string command = "'" + std::string(MOCAP_VIEWER_EXE) + "' --headless --screenshot '" +
                              png.string() + "' " + args + " > '" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  Shot s;
  s.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  s.output.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  const std::size_t at = s.output.find("\nview: ");
  if (at != std::string::npos)
    std::sscanf(s.output.c_str() + at, "\nview: %f %f %f %f", &s.view.x, &s.view.y, &s.view.z,
                &s.view.w);
  return s;
}

const char* kBoxing = "pn-354-boxing-176f.bvh";

}  // namespace

TEST_CASE("docked layout at three window sizes: every joint inside the 3D view (golden)") {
  const fs::path file = test::shared_data_dir() / "bvh" / kBoxing;
  if (!fs::exists(file)) {
    MESSAGE("SKIPPED: " << file.string() << " is not there");
    return;
  }
  const test::BvhText boxing = test::read_bvh_text(file);
  const struct { int w, h; } sizes[] = {{800, 600}, {1280, 720}, {1920, 1080}};
  for (const auto& size : sizes) {
    const std::string name =
        "layout_all_panels_" + std::to_string(size.w) + "x" + std::to_string(size.h);
    CAPTURE(name);
    const fs::path png = test::output_dir() / (name + ".png");
    const std::string args = "--size " + std::to_string(size.w) + "x" + std::to_string(size.h) +
                             " --panels all --overlay sensor --frame 60 --select RightForeArm '" +
                             file.string() + "'";
    const Shot shot = run_screenshot(png, args);
    INFO("mocap-viewer said: " << shot.output);
    REQUIRE(shot.exit_code == 0);
    test::check_golden(name, png);

    // The same command line in-process (checked to render the same image): its view
    // rectangle is the one printed, and every joint and end site projects inside it; every
    // joint not under a label is on its colour; the bone table's rows are the file's joints,
    // at 1920 px with the file's values of frame 60 (narrower, the value columns are beyond
    // the panel's edge), and the timeline and
    // status line stand on frame 60 of the file's 176, the range the whole take.
    const test::Image img = test::load_png(png);
    auto t = test::twin_of(img, args);
    viewer::Scene& scene = t.scene();
    const auto& twin = t.render;
    // (At frame 60 the left little finger's tip is behind the selected right forearm.)
    test::check_joint_colours(twin, scene, img, 1);
    test::TableExpect table;
    table.min_rows = size.h >= 720 ? 8 : 4;
    table.must_show = "RightForeArm";
    table.values_shown = size.w >= 1920;
    test::check_table_matches_file(twin.lines_in("Bones"), boxing, 60, table);
    test::check_timeline(twin, 60, boxing.frames, boxing.frame_time, 0, boxing.frames - 1);
    const viewer::Viewer& view = *twin.view;
    const glm::vec4 r = view.view_rect();
    CHECK(r == shot.view);
    const viewer::Avatar& av = scene.avatars[0];
    int outside = 0;
    auto check_inside = [&](const glm::vec3& world) {
      const glm::vec2 p = view.project(world);
      const bool inside = p.x >= r.x && p.y >= r.y && p.x <= r.x + r.z && p.y <= r.y + r.w;
      if (!inside) ++outside;
    };
    for (std::size_t j = 0; j < av.skeleton.joints.size(); ++j) check_inside(av.joint_position(j));
    for (const glm::vec3& e : av.pose.end_site_position) check_inside(e + av.offset);
    CHECK(outside == 0);
    // No panel covers the view: it starts right of the left column and ends left of the
    // right column and above the bottom strip, and stays inside the window.
    CHECK(r.x > 0);
    CHECK(r.x + r.z < static_cast<float>(size.w));
    CHECK(r.y + r.w < static_cast<float>(size.h));
    if (size.w == 1280) CHECK(r.z * r.w >= static_cast<float>(size.w * size.h) / 3.0f);
  }
}
