// Files the same from every entry point (app/session/session.h): the command line of a window, File >
// Open, a recent file and a dropped file (those three are one request, open_path, read in the
// background) all end in one place. A bad file shows its file:line:col error and keeps the
// window; a file cut short gives the same warning from each and opens only when the user
// says so; headless one-shot commands keep their exit codes. Real files, the real Session.
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>

#include "app/session/session.h"
#include "stream/bvh/bvh_reader.h"
#include "test_support.h"

using namespace mocap;
using mocap::test::output_dir;
namespace fs = std::filesystem;

namespace {

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

fs::path demo_path() {
  return mocap::test::source_dir() / "assets" / "demo.bvh";
}

// The demo clip with its last frame line cut in the middle: a recording whose writer died.
// One file per test case: CTest runs the cases in parallel processes.
fs::path cut_short_file(const std::string& name) {
  const std::string text = read_text(demo_path());
  const fs::path path = output_dir() / ("cut-short-" + name + ".bvh");
  std::ofstream(path, std::ios::binary) << text.substr(0, text.size() - 300);
  return path;
}

fs::path bad_file(const std::string& name) {
  const fs::path path = output_dir() / ("bad-header-" + name + ".bvh");
  std::ofstream(path, std::ios::binary) << "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0\n}\n";
  return path;
}

struct WindowSession {
  app::Session session{std::nullopt, app::ViewerOptions{}};
  viewer::ViewerSettings settings;
  app::ViewerOptions options;  // a window: no --screenshot

  int open_from_command_line(const fs::path& file) {
    options.file = file.string();
    return session.open_start_scene(options, settings);
  }
  // File > Open, File > Recent and a drop are the same request.
  void open_from_ui(const fs::path& file) {
    viewer::UiRequests r;
    r.open_path = file.string();
    session.apply(r, settings);
    for (int i = 0; i < 2000 && (session.scene().file.loading || i == 0); ++i) {
      session.update(1.0 / 60.0, settings);
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    REQUIRE_FALSE(session.scene().file.loading);
  }
  void answer(bool open) {
    viewer::UiRequests r;
    r.open_cut_short = open;
    session.apply(r, settings);
    session.update(1.0 / 60.0, settings);  // the next frame shows it
  }
  const viewer::Scene& scene() { return session.scene(); }
};

int run_viewer(const std::string& args, std::string& output) {
  const auto log = output_dir() / "file_open_cli.log";
  const std::string command =
      "'" + std::string(MOCAP_VIEWER_EXE) + "' " + args + " > '" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  output = read_text(log);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST_CASE("a bad file on a window's command line opens the window and shows the error") {
  WindowSession w;
  const fs::path bad = bad_file("window");
  CHECK(w.open_from_command_line(bad) == 0);  // no exit: the window opens
  const viewer::Scene& scene = w.scene();
  CHECK(scene.file.error_serial == 1);
  CHECK(scene.file.error.find(bad.string() + ":5:1: ") == 0);  // file:line:col
  CHECK(scene.clip == nullptr);
  CHECK(scene.source.find("T-pose") == 0);
  // The same error from File > Open.
  WindowSession ui;
  ui.open_from_ui(bad);
  CHECK(ui.scene().file.error == scene.file.error);
  CHECK(ui.scene().file.error_serial == 1);
}

TEST_CASE("a file cut short: the same warning from every entry point, opened only if asked") {
  const fs::path cut = cut_short_file("entry-points");
  WindowSession cli, ui, declined;
  REQUIRE(cli.open_from_command_line(cut) == 0);
  ui.open_from_ui(cut);
  declined.open_from_ui(cut);
  for (WindowSession* w : {&cli, &ui, &declined}) {
    const viewer::FileView& f = w->scene().file;
    CHECK(f.cut_short_serial == 1);
    CHECK(f.cut_short_frames == 479);   // 480 declared, the last line cut
    CHECK(w->scene().clip == nullptr);  // nothing installed before the answer
    CHECK(f.error.empty());
  }
  const std::string& warning = cli.scene().file.cut_short;
  CHECK(warning.find(cut.string() + ": ") == 0);
  CHECK(warning.find("479 of 480 declared frames") != std::string::npos);
  CHECK(ui.scene().file.cut_short == warning);
  CHECK(declined.scene().file.cut_short == warning);

  cli.answer(true);
  ui.answer(true);
  declined.answer(false);
  CHECK(cli.scene().playback.frame_count == 479);
  CHECK(ui.scene().playback.frame_count == 479);
  CHECK(ui.scene().playback.playing);  // File > Open plays what it opened
  CHECK(declined.scene().clip == nullptr);
  CHECK(declined.scene().file.message.find("did not open") == 0);
  CHECK(cli.settings.recent_files.front() == fs::absolute(cut).string());
}

TEST_CASE("a file cut short on the command line keeps its start options until it opens") {
  WindowSession w;
  w.options.frame = 200;
  w.options.pause = true;
  w.options.select = "RightHand";
  REQUIRE(w.open_from_command_line(cut_short_file("start-options")) == 0);
  CHECK(w.scene().selected_joint == -1);
  w.answer(true);
  CHECK(w.scene().playback.frame == 200);
  CHECK_FALSE(w.scene().playback.playing);
  REQUIRE(w.scene().selected_joint >= 0);
  CHECK(w.scene()
            .avatars[0]
            .skeleton.joints[static_cast<std::size_t>(w.scene().selected_joint)]
            .name == "RightHand");
}

TEST_CASE("headless one-shot commands keep their exit codes on bad and cut-short files") {
  std::string out;
  CHECK(run_viewer("--info '" + bad_file("one-shot").string() + "'", out) == 1);
  CHECK(out.find(bad_file("one-shot").string() + ":5:1:") != std::string::npos);
  const std::string shot = "--headless --screenshot '" + (output_dir() / "no.png").string() + "' ";
  CHECK(run_viewer(shot + "'" + bad_file("one-shot").string() + "'", out) == 1);
  CHECK(out.find(":5:1:") != std::string::npos);
  CHECK(run_viewer(shot + "'" + cut_short_file("one-shot").string() + "'", out) == 1);
  CHECK(out.find("cut-short-one-shot.bvh:") != std::string::npos);
  CHECK(run_viewer("--info '" + cut_short_file("one-shot").string() + "'", out) == 1);
}
