// Every thread the app runs, without a window, so ThreadSanitizer sees them all (the tsan
// stage runs this suite): LiveSource consumed by a render-loop thread while a real loopback
// sender streams, connect / disconnect / reconnect / record while frames flow, the demo
// sender, a sender that goes away and comes back, and the background file loader polled by
// a render loop while it reads, is cancelled and restarted. Also the single-consumer rule
// of StreamClient::status()/take_frame(), which the client enforces.
#include <doctest/doctest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/session/demo_source.h"
#include "app/session/live_source.h"
#include "app/session/playback_source.h"
#include "stream/bvh/bvh_reader.h"
#include "stream/bvh/bvh_writer.h"
#include "stream/model/demo_clip.h"
#include "stream/net/stream_server.h"
#include "test_support.h"

using namespace mocap;
namespace fs = std::filesystem;
using State = viewer::ConnectionView::State;

namespace {

// A render loop on its own thread, as the window's main loop: every tick it runs `tick`
// (which owns the LiveSource or loader) until `tick` returns false or `seconds` pass.
// The calling thread only waits: nothing it does touches what the loop owns.
bool run_render_loop(const std::function<bool()>& tick, double seconds) {
  std::atomic<bool> finished{false};
  std::thread loop([&] {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (std::chrono::steady_clock::now() < end) {
      if (!tick()) {
        finished = true;
        return;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(4));
    }
  });
  loop.join();
  return finished;
}

ServerOptions paced_sender(double rate_hz, std::uint16_t port = 0) {
  ServerOptions so;
  so.port = port;
  so.loop = true;
  so.rate_hz = rate_hz;
  return so;
}

}  // namespace

TEST_CASE(
    "LiveSource on a render-loop thread: connect, record, disconnect, reconnect while frames "
    "flow") {
  StreamServer server(app::demo_clip(), paced_sender(240.0));
  server.start();
  const fs::path take = test::output_dir() / "threads_take.bvh";
  fs::remove(take);

  // The steps the operator takes, one after another, each once the previous one shows.
  enum class Step { Connect, Record, StopRecord, Disconnect, Reconnect, Done };
  Step step = Step::Connect;
  int connects_seen = 0;
  std::uint64_t frames_at_reconnect = 0;
  std::uint64_t recorded = 0;
  std::string last_take;

  app::LiveOptions lo;  // not connected at start, as a window opens
  std::optional<app::LiveSource> live;
  viewer::Scene scene;
  viewer::ViewerSettings settings;
  viewer::ConnectionView view;
  const bool done = run_render_loop(
      [&] {
        if (!live) live.emplace(lo);  // created on the render thread, as in the window
        live->update(scene, settings, view);
        viewer::UiRequests req;
        switch (step) {
          case Step::Connect:
            req.host = "127.0.0.1";
            req.port = server.port();
            req.connect = true;
            step = Step::Record;
            ++connects_seen;
            break;
          case Step::Record:
            if (view.state != State::Connected || view.frames_total < 30) break;
            req.record_start = true;
            req.record_path = take.string();
            step = Step::StopRecord;
            break;
          case Step::StopRecord:
            if (!view.recording || view.record_frames < 100) break;
            req.record_stop = true;
            step = Step::Disconnect;
            break;
          case Step::Disconnect:
            if (view.last_take.empty()) break;
            last_take = view.last_take;
            recorded = view.record_frames;
            req.disconnect = true;
            step = Step::Reconnect;
            break;
          case Step::Reconnect:
            if (view.state != State::Disconnected) break;
            frames_at_reconnect = view.frames_total;
            req.connect = true;
            ++connects_seen;
            step = Step::Done;
            break;
          case Step::Done:
            return !(view.state == State::Connected &&
                     view.frames_total > frames_at_reconnect + 30);
        }
        live->handle(req, settings);
        return true;
      },
      60.0);
  REQUIRE_MESSAGE(done, "stopped at step " << static_cast<int>(step));
  CHECK(connects_seen == 2);
  CHECK(server.clients_accepted() == 2);
  CHECK(scene.avatars.size() == 1);
  CHECK(scene.avatars[0].values.size() == 354);
  CHECK(last_take == take.string());
  const Clip back = read_bvh_file(take);
  CHECK(back.frame_count == recorded);
  CHECK(back.frame_count >= 100);
  live.reset();  // joins the network thread before the server goes
}

TEST_CASE(
    "the demo sender's two avatars consumed by a render-loop thread - the order changes "
    "mid-stream") {
  app::LiveOptions lo;
  lo.demo_avatars = 2;
  std::optional<app::LiveSource> live;
  viewer::Scene scene;
  viewer::ViewerSettings settings;
  viewer::ConnectionView view;
  int phase = 0;
  const bool done = run_render_loop(
      [&] {
        if (!live) live.emplace(lo);
        live->update(scene, settings, view);
        if (phase == 0 && scene.avatars.size() == 2 && view.frames_total > 60) {
          settings.order = EulerOrder::ZXY;  // the header the stream stands for is rebuilt
          phase = 1;
        }
        return !(phase == 1 && scene.avatars.size() == 2 &&
                 scene.avatars[0].skeleton.rotation_order(0) == EulerOrder::ZXY &&
                 scene.avatars[1].skeleton.rotation_order(0) == EulerOrder::ZXY);
      },
      30.0);
  CHECK(done);
  REQUIRE(scene.avatars.size() == 2);
  CHECK(scene.avatars[0].values != scene.avatars[1].values);
  CHECK(scene.source == "demo");
  live.reset();
}

TEST_CASE(
    "the sender goes away and comes back on its port: the render loop sees retrying, then frames") {
  auto server = std::make_unique<StreamServer>(app::demo_clip(), paced_sender(240.0));
  server->start();
  const std::uint16_t port = server->port();
  app::LiveOptions lo;
  lo.config.port = port;
  lo.connect_on_start = true;
  std::optional<app::LiveSource> live;
  viewer::Scene scene;
  viewer::ViewerSettings settings;
  viewer::ConnectionView view;
  std::atomic<int> phase{0};  // 0 connected? 1 (server gone) retrying? 2 (back) frames?
  std::uint64_t frames_before = 0;
  // The server is stopped and started from this thread while the render loop runs: the
  // two meet only through the socket.
  std::thread sender([&] {
    while (phase.load() == 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    server.reset();
    while (phase.load() == 1) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    server = std::make_unique<StreamServer>(app::demo_clip(), paced_sender(240.0, port));
    server->start();
  });
  const bool done = run_render_loop(
      [&] {
        if (!live) live.emplace(lo);
        live->update(scene, settings, view);
        if (phase == 0 && view.state == State::Connected && view.frames_total > 30) {
          frames_before = view.frames_total;
          phase = 1;
        } else if (phase == 1 && view.state == State::Retrying) {
          phase = 2;
        } else if (phase == 2 && view.state == State::Connected &&
                   view.frames_total > frames_before + 30) {
          return false;
        }
        return true;
      },
      60.0);
  if (phase.load() < 2) phase = 2;  // let the sender thread finish either way
  sender.join();
  CHECK_MESSAGE(done, "stopped in phase " << phase.load());
  live->client().release_consumer();  // the render loop is joined: this thread reads now
  CHECK(live->client().status().connects == 2);
  live.reset();
}

TEST_CASE("the background loader on a render loop: read, cancelled half-way, restarted, done") {
  const fs::path big = test::output_dir() / "threads_loader.bvh";
  const Clip source = make_demo_clip(20.0, 120.0);  // ~8 MB: a few ticks long even optimised
  write_bvh_file(source, big);
  app::BackgroundLoad loader;
  std::optional<Clip> clip;
  std::string error;
  int phase = 0, ticks_while_loading = 0;
  double progress_at_cancel = 0.0;
  const bool done = run_render_loop(
      [&] {
        switch (phase) {
          case 0:
            loader.start(big);
            phase = 1;
            return true;
          case 1:  // cancel once it has started reading
            if (loader.progress() > 0.0) {
              progress_at_cancel = loader.progress();
              loader.cancel();
              phase = 2;
            } else if (loader.poll(clip, error)) {
              phase = 2;  // finished before a cancel could land: restart all the same
            }
            return true;
          case 2:
            if (!loader.poll(clip, error)) return true;
            loader.start(big);  // and again, this time to the end
            phase = 3;
            return true;
          default:
            ++ticks_while_loading;
            return !loader.poll(clip, error);
        }
      },
      120.0);
  REQUIRE(done);
  REQUIRE_MESSAGE(clip, error);
  MESSAGE("progress at cancel " << progress_at_cancel << ", ticks while loading "
                                << ticks_while_loading);
  CHECK(clip->frame_count == source.frame_count);
  CHECK(clip->values == source.values);
  CHECK_FALSE(loader.active());

  // Restarting while a load runs cancels and joins the first (no second thread left over).
  loader.start(big);
  loader.start(big);
  while (!loader.poll(clip, error)) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  REQUIRE_MESSAGE(clip, error);
  CHECK(clip->frame_count == source.frame_count);
}

TEST_CASE("StreamClient::status() from a second consumer thread is refused at once") {
  // In a child process: the client aborts with a message, which is the point.
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    // The default action for the abort: the test framework's crash handler, inherited over
    // fork, would catch it (and under TSan report its own handler, exiting 66 instead).
    std::signal(SIGABRT, SIG_DFL);
    StreamClient::Options o;
    o.connect_on_start = false;
    StreamClient client(o);
    (void)client.status();  // this thread is the consumer now
    std::thread other([&] { (void)client.take_frame(0); });
    other.join();
    _exit(0);  // not reached when the rule is enforced
  }
  int status = 0;
  REQUIRE(waitpid(child, &status, 0) == child);
  CHECK(WIFSIGNALED(status));
  CHECK(WTERMSIG(status) == SIGABRT);
}

TEST_CASE("StreamClient: one consumer after another, not at once, is allowed") {
  StreamClient::Options o;
  o.connect_on_start = false;
  StreamClient client(o);
  std::thread first([&] { (void)client.status(); });
  first.join();
  // The first consumer is gone (joined); handing the client over is fine if it says so.
  client.release_consumer();
  CHECK(client.status().state == ConnectionState::Idle);
}

TEST_CASE("Start recording with no name: each take a new timestamped file in the takes folder") {
  StreamServer server(app::demo_clip(), paced_sender(240.0));
  server.start();
  const fs::path takes_dir = test::output_dir() / "threads_takes" / "not-yet";
  fs::remove_all(takes_dir.parent_path());  // the folder is created by the first take

  app::LiveOptions lo;
  lo.config.host = "127.0.0.1";
  lo.config.port = server.port();
  lo.connect_on_start = true;
  lo.takes_dir = takes_dir;
  std::optional<app::LiveSource> live;
  viewer::Scene scene;
  viewer::ViewerSettings settings;
  viewer::ConnectionView view;
  // Two takes back to back (within one second: the clock alone would give the same name).
  std::vector<std::string> takes;
  std::vector<std::uint64_t> counts;
  bool asked = false;
  const bool done = run_render_loop(
      [&] {
        if (!live) live.emplace(lo);
        live->update(scene, settings, view);
        viewer::UiRequests req;
        if (!view.recording && !asked && view.frames_total > 10) {
          req.record_start = true;  // record_path empty, as the panel's default
          asked = true;
        } else if (view.recording && view.record_frames >= 30) {
          req.record_stop = true;
        } else if (!view.recording && asked && !view.last_take.empty() &&
                   (takes.empty() || takes.back() != view.last_take)) {
          takes.push_back(view.last_take);
          counts.push_back(view.record_frames);
          if (takes.size() == 2) return false;
          asked = false;
        }
        live->handle(req, settings);
        return true;
      },
      60.0);
  REQUIRE(done);
  live.reset();
  REQUIRE(takes.size() == 2);
  CHECK(takes[0] != takes[1]);
  for (std::size_t i = 0; i < 2; ++i) {
    CAPTURE(takes[i]);
    const fs::path p(takes[i]);
    CHECK(p.parent_path() == takes_dir);
    const std::string name = p.filename().string();
    CHECK(name.starts_with("take-"));
    CHECK(name.ends_with(".bvh"));
    CHECK(read_bvh_file(p).frame_count == counts[i]);  // the second did not touch the first
  }
}
