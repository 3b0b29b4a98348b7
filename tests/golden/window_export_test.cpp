// File > Export of a clip or a contact sheet from a window session (app/export/window_export.h): the
// real Session asks the real mocap-viewer to run the headless export beside it. The output
// is the headless command's, byte for byte, with the session's view options on it; Cancel
// leaves neither the file nor its part file; a failure is reported in the window's state.
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>

#include "app/session/session.h"
#include "test_support.h"

using namespace mocap;
using mocap::test::output_dir;
namespace fs = std::filesystem;

namespace {

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A window's session on the demo clip (no settings file, as a screenshot has none).
struct WindowSession {
  app::ViewerOptions options;
  app::Session session{std::nullopt, options};
  viewer::ViewerSettings& settings = options.view;
  WindowSession() {
    options.file = (mocap::test::source_dir() / "assets" / "demo.bvh").string();
    session.set_export_program(MOCAP_VIEWER_EXE);
    REQUIRE(session.open_start_scene(options, settings) == 0);
    for (int i = 0; i < 200 && !session.playback().has_clip(); ++i) {
      session.update(1.0 / 60.0, settings);
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    REQUIRE(session.playback().has_clip());
  }
  void ask(const viewer::UiRequests& req) { session.apply(req, settings); }
  // Frames of the window until the export is over; the progress seen on the way.
  std::vector<float> run(double timeout_s = 240.0) {
    std::vector<float> seen;
    const auto start = std::chrono::steady_clock::now();
    while (session.scene().export_job.running &&
           std::chrono::steady_clock::now() - start < std::chrono::duration<double>(timeout_s)) {
      session.update(1.0 / 60.0, settings);
      seen.push_back(session.scene().export_job.progress);
      std::this_thread::sleep_for(std::chrono::milliseconds(15));
    }
    return seen;
  }
};

}  // namespace

TEST_CASE(
    "File > Export: a contact sheet from the window is the headless command's, view included") {
  WindowSession w;
  w.settings.camera = viewer::CameraPreset::Side;
  w.settings.overlay = viewer::OverlayMode::Name;
  const fs::path out = output_dir() / "window-export-sheet.png";
  fs::remove(out);
  viewer::UiRequests req;
  req.export_clip =
      viewer::UiRequests::ClipExport{out.string(), true, 0.0, 4, false, 160, 90, std::nullopt};
  w.ask(req);
  REQUIRE(w.session.scene().export_job.running);
  const std::vector<float> progress = w.run();
  const viewer::ExportView& job = w.session.scene().export_job;
  INFO("error: " << job.error << "; message: " << w.session.scene().file.message);
  CHECK_FALSE(job.running);
  CHECK(job.error.empty());
  CHECK(job.progress == 1.0f);
  CHECK(progress.size() > 1);  // the window kept drawing frames while it ran
  REQUIRE(fs::exists(out));
  CHECK(w.session.scene().file.message.starts_with("wrote " + out.string()));
  // The same sheet from the command line, the options written by hand.
  const fs::path by_hand = output_dir() / "window-export-sheet-cli.png";
  const std::string command = "'" + std::string(MOCAP_VIEWER_EXE) +
                              "' --headless --contact-sheet '" + by_hand.string() +
                              "' --count 4 --size 160x90 --camera side " + "--overlay name '" +
                              w.options.file + "' > /dev/null 2>&1";
  REQUIRE(std::system(command.c_str()) == 0);
  CHECK(read_bytes(out) == read_bytes(by_hand));
}

TEST_CASE("File > Export: a freely orbited camera is exported where it is (--orbit)") {
  WindowSession w;
  const fs::path out = output_dir() / "window-export-orbit.png";
  fs::remove(out);
  viewer::UiRequests req;
  req.export_clip =
      viewer::UiRequests::ClipExport{out.string(), true, 0.0, 4, false, 160, 90, std::nullopt};
  req.export_clip->orbit = viewer::OrbitView{-60.0f, 30.0f, 250.0f, glm::vec3(0, 100, 0)};
  w.ask(req);
  w.run();
  INFO("error: " << w.session.scene().export_job.error);
  REQUIRE(fs::exists(out));
  auto sheet_by_hand = [&](const std::string& name, const std::string& camera) {
    const fs::path path = output_dir() / name;
    const std::string command =
        "'" + std::string(MOCAP_VIEWER_EXE) + "' --headless --contact-sheet '" + path.string() +
        "' --count 4 --size 160x90 " + camera + " '" + w.options.file + "' > /dev/null 2>&1";
    REQUIRE(std::system(command.c_str()) == 0);
    return read_bytes(path);
  };
  CHECK(read_bytes(out) ==
        sheet_by_hand("window-export-orbit-cli.png", "--orbit -60,30,250,0,100,0"));
  CHECK(read_bytes(out) != sheet_by_hand("window-export-front-cli.png", ""));
}

TEST_CASE("File > Export: Cancel stops a clip and leaves no file, not even the part file") {
  WindowSession w;
  const fs::path out = output_dir() / "window-export-cancel.mp4";
  fs::remove(out);
  viewer::UiRequests req;
  req.export_clip =
      viewer::UiRequests::ClipExport{out.string(), false, 0.0, 12, true, 640, 360, std::nullopt};
  w.ask(req);
  REQUIRE(w.session.scene().export_job.running);
  // Once it is under way (frames encoded), Cancel.
  const auto start = std::chrono::steady_clock::now();
  while (w.session.scene().export_job.progress <= 0.0f &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(120)) {
    w.session.update(1.0 / 60.0, w.settings);
    std::this_thread::sleep_for(std::chrono::milliseconds(15));
  }
  const float at = w.session.scene().export_job.progress;
  CHECK(at > 0.0f);
  CHECK(at < 1.0f);
  viewer::UiRequests cancel;
  cancel.cancel_export = true;
  w.ask(cancel);
  w.run(60.0);
  const viewer::ExportView& job = w.session.scene().export_job;
  CHECK_FALSE(job.running);
  CHECK(job.error.empty());
  CHECK(w.session.scene().file.message == "export cancelled: " + out.string() + " not written");
  CHECK_FALSE(fs::exists(out));
  CHECK_FALSE(fs::exists(out.string() + ".part"));
}

TEST_CASE("File > Export: a clip that cannot be written says why, in the window") {
  WindowSession w;
  const fs::path out = output_dir() / "no-such-folder" / "take.mp4";
  viewer::UiRequests req;
  req.export_clip =
      viewer::UiRequests::ClipExport{out.string(), false, 0.0, 12, false, 320, 180, std::nullopt};
  const int serial = w.session.scene().export_job.error_serial;
  w.ask(req);
  w.run(60.0);
  const viewer::ExportView& job = w.session.scene().export_job;
  INFO("error: " << job.error);
  CHECK_FALSE(job.running);
  CHECK(job.error_serial == serial + 1);
  CHECK(job.error.find("take.mp4") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
}
