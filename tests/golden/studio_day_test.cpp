// A studio day through the window's Session, with real files and real loopback senders: a
// take keeps playing while a dead sender is retried (connecting does not freeze it), and a
// Start refused for an existing file of the take says so where the Start button is.
#include <doctest/doctest.h>

#include <asio.hpp>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <thread>

#include "app/session/session.h"
#include "stream/bvh/bvh_writer.h"
#include "stream/model/demo_clip.h"
#include "test_support.h"

using namespace mocap;
namespace fs = std::filesystem;

namespace {

// Frames of the window's loop until `done`, for at most 20 s.
bool pump_until(app::Session& session, viewer::ViewerSettings& settings,
                const std::function<bool()>& done) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!done()) {
    if (std::chrono::steady_clock::now() > end) return false;
    session.update(1.0 / 60.0, settings);
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

std::uint16_t free_port() {  // bound, read, released: nothing listens on it now
  asio::io_context io;
  asio::ip::tcp::acceptor a(io, asio::ip::tcp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  return a.local_endpoint().port();
}

fs::path demo_take() {
  const fs::path path = test::output_dir() / "studio" / "review.bvh";
  fs::create_directories(path.parent_path());
  if (!fs::exists(path)) write_bvh_file(make_demo_clip(4.0, 60.0), path);
  return path;
}

}  // namespace

TEST_CASE("studio: a take plays on while a dead sender is retried, and its controls act") {
  app::ViewerOptions options;
  options.file = demo_take().string();
  options.play = true;
  options.connect = "127.0.0.1:" + std::to_string(free_port());  // nothing listens
  app::Session session{std::nullopt, options};
  viewer::ViewerSettings& settings = options.view;
  REQUIRE(session.open_start_scene(options, settings) == 0);
  REQUIRE(session.start_live(options, settings) == 0);
  const std::size_t first = session.scene().frame_index;
  for (int i = 0; i < 60; ++i) session.update(1.0 / 60.0, settings);
  CHECK(session.scene().frame_index >= first + 50);  // one second at 60 fps
  CHECK(session.scene().playing);
  // Space pauses it, the arrow steps it: the take's own controls, not the stream's.
  viewer::UiRequests req;
  req.toggle_pause = true;
  session.apply(req, settings);
  session.update(1.0 / 60.0, settings);
  CHECK_FALSE(session.scene().playing);
  const std::size_t paused_at = session.scene().frame_index;
  req.clear();
  req.step_frames = 1;
  session.apply(req, settings);
  session.update(1.0 / 60.0, settings);
  CHECK(session.scene().frame_index == paused_at + 1);
  // The dead sender is being retried all the while.
  REQUIRE(pump_until(session, settings, [&] {
    return session.connection().state == viewer::ConnectionView::State::Retrying;
  }));
  CHECK(session.scene().frame_count == 240);
}

TEST_CASE("studio: a Start refused for an existing file of the take is said beside Start") {
  const fs::path dir = test::output_dir() / "studio" / "refused";
  fs::remove_all(dir);
  fs::create_directories(dir);
  { std::ofstream(dir / "hero.avatar1.bvh") << "yesterday's avatar 1\n"; }
  app::ViewerOptions options;
  options.demo = true;
  options.takes_dir = dir.string();
  app::Session session{std::nullopt, options};
  viewer::ViewerSettings& settings = options.view;
  REQUIRE(session.open_start_scene(options, settings) == 0);
  REQUIRE(session.start_live(options, settings) == 0);
  viewer::UiRequests req;
  req.record_start = true;
  req.record_path = "hero";  // a bare name: into the takes folder, as hero.bvh
  session.apply(req, settings);
  REQUIRE(
      pump_until(session, settings, [&] { return !session.connection().record_refused.empty(); }));
  const std::string why = session.connection().record_refused;
  CHECK(why.find((dir / "hero.avatar1.bvh").string() + " exists") != std::string::npos);
  CHECK(session.connection().record_error.empty());
  CHECK_FALSE(session.connection().recording);
  CHECK_FALSE(fs::exists(dir / "hero.bvh"));
  // Another bare name records into the takes folder, and Stop says what was saved.
  req.record_path = "hero2";
  session.apply(req, settings);
  REQUIRE(pump_until(session, settings, [&] { return session.connection().record_frames >= 30; }));
  CHECK(session.connection().record_refused.empty());
  req.clear();
  req.record_stop = true;
  session.apply(req, settings);
  REQUIRE(pump_until(session, settings, [&] { return !session.connection().last_take.empty(); }));
  const viewer::ConnectionView& c = session.connection();
  CHECK(c.last_take == (dir / "hero2.bvh").string());
  CHECK(c.last_take_saved.frames >= 30);
  CHECK(c.last_take_saved.avatars == 1);
  CHECK(c.last_take_saved.hz == doctest::Approx(60.0).epsilon(0.005));  // the demo sends 60 Hz
  CHECK(c.last_take_saved.seconds ==
        doctest::Approx(c.last_take_saved.frames / 60.0).epsilon(0.01));
}
