// The viewer's live path in-process (app/live_source.*): frames -> Scene with several
// avatars and sensor health (golden images), and LiveSource against a real StreamServer on
// loopback: connect / disconnect / reconnect and recording through UiRequests, the demo
// sender, a stream with one frozen and one jumping sensor.
#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <new>
#include <span>
#include <thread>
#include <vector>

#include "app/cli/settings.h"
#include "app/session/demo_source.h"
#include "app/session/live_source.h"
#include "app/session/session.h"
#include "golden_semantics.h"
#include "image_compare.h"
#include "stream/bvh/bvh_reader.h"
#include "stream/net/stream_server.h"
#include "support/allocation_counter.h"
#include "test_support.h"
#include "viewer/render/render_backend.h"
#include "viewer/viewer.h"

using namespace mocap;
using mocap::app::LiveOptions;
using mocap::app::LiveScene;
using mocap::app::LiveSource;

// The test's render loop counts its own operator new calls (tests/support/counting_new.cpp),
// to check that the live path allocates nothing per frame in steady state.

namespace {

// The demo clip served on a free port, in a loop at 120 Hz (as a sender serves a suit).
ServerOptions looping_120hz() {
  ServerOptions so;
  so.port = 0;
  so.loop = true;
  so.rate_hz = 120.0;
  return so;
}

// Frame k of a clip as the decoder would hand it over for `avatar`, received at `t` s.
Frame frame_of(const Clip& clip, std::size_t k, std::uint32_t avatar, double t) {
  Frame f;
  f.avatar_index = avatar;
  std::snprintf(f.avatar_name.data(), f.avatar_name.size(), "Demo%02u", avatar);
  f.format = WireFormat::Text;
  const auto values = clip.frame(k);
  f.value_count = static_cast<std::uint32_t>(values.size());
  std::copy(values.begin(), values.end(), f.values.begin());
  f.receive_time_ns = static_cast<std::int64_t>(t * 1e9);
  return f;
}

// Pumps the live source (as the render loop does) until `done` or `seconds` pass.
bool pump_until(LiveSource& live, viewer::Scene& scene, const viewer::ViewerSettings& settings,
                viewer::ConnectionView& view, const std::function<bool()>& done,
                double seconds = 10.0) {
  const auto end = std::chrono::steady_clock::now() +
                   std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                       std::chrono::duration<double>(seconds));
  while (std::chrono::steady_clock::now() < end) {
    live.update(scene, settings, view);
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(4));
  }
  live.update(scene, settings, view);
  return done();
}

// Renders the golden in process, checks it against its baseline and what it means (each
// joint on its colour); returns the render for more checks (the table's text).
mocap::test::InProcessRender render_golden(const std::string& name, viewer::Scene& scene,
                                           viewer::ViewerSettings settings, int w, int h,
                                           const viewer::ConnectionView& connection = {}) {
  auto r = mocap::test::render_in_process(scene, settings, w, h, connection);
  std::string error;
  const auto png = mocap::test::output_dir() / (name + ".png");
  REQUIRE_MESSAGE(viewer::write_png(png, r.image.rgba, {r.image.width, r.image.height}, error),
                  error);
  mocap::test::check_golden(name, png);
  mocap::test::check_joint_colours(r, scene, r.image);
  return r;
}

// Rotation value indices of a bone in the demo layout (displacement: 6 values a bone,
// X/Y/Z position then Y X Z rotation).
constexpr std::size_t rotation_value(std::size_t bone, std::size_t k) {
  return bone * 6 + 3 + k;
}

}  // namespace

TEST_CASE("two live avatars side by side, each in its own colour (golden)") {
  const Clip clip = app::demo_clip();
  REQUIRE(clip.skeleton.values_per_frame == 354);
  viewer::Scene scene;
  LiveScene live;
  // Avatar 1 half a loop later, as the demo sender offsets it.
  const std::size_t shift = clip.frame_count / 2;
  for (std::size_t k = 0; k < 3; ++k) {
    REQUIRE(live.apply(frame_of(clip, 100 + k, 0, k / 60.0), scene, NeuronVariant::AxisNeuron,
                       EulerOrder::YXZ));
    REQUIRE(live.apply(frame_of(clip, 100 + shift + k, 1, k / 60.0), scene,
                       NeuronVariant::AxisNeuron, EulerOrder::YXZ));
  }
  LiveScene::arrange(scene, true);
  REQUIRE(scene.avatars.size() == 2);
  CHECK(scene.avatars[0].name == "Demo00");
  CHECK(scene.avatars[1].name == "Demo01");
  CHECK(scene.avatars[0].colour != scene.avatars[1].colour);
  const float apart = scene.avatars[1].offset.x - scene.avatars[0].offset.x;
  CHECK(apart == doctest::Approx(1.2f * scene.avatars[0].scale));
  CHECK(scene.avatars[0].offset.x == doctest::Approx(-scene.avatars[1].offset.x));
  // The frames are one BVH motion line each of the 354-value header.
  CHECK(scene.avatars[0].values.size() == 354);
  CHECK(scene.avatars[1].values[rotation_value(16, 0)] ==
        clip.frame(100 + shift + 2)[rotation_value(16, 0)]);
  viewer::ViewerSettings settings;
  render_golden("live_two_avatars", scene, settings, 960, 540);

  // In place: both at the origin.
  LiveScene::arrange(scene, false);
  CHECK(scene.avatars[1].offset == glm::vec3(0.0f));
}

TEST_CASE("a jumping sensor is red in the 3D view and its row in the bone table (golden)") {
  const Clip clip = app::demo_clip();
  viewer::Scene scene;
  LiveScene live;
  const std::size_t jumping = 15;  // RightForeArm, sensor 0x0A
  for (std::size_t k = 0; k < 20; ++k) {
    for (std::uint32_t a = 0; a < 2; ++a) {
      Frame f = frame_of(clip, 60 + k, a, k / 60.0);
      if (a == 1 && k == 19) f.values[rotation_value(jumping, 1)] += 90.0f;  // 5400 deg/s
      REQUIRE(live.apply(f, scene, NeuronVariant::AxisNeuron, EulerOrder::YXZ));
    }
  }
  LiveScene::arrange(scene, true);
  const SensorHealth* h1 = live.health(1);
  REQUIRE(h1);
  REQUIRE(h1->flagged().size() == 1);
  CHECK(h1->flagged()[0] == jumping);
  CHECK(live.health(0)->flagged().empty());
  const viewer::Avatar& av = scene.avatars[1];
  for (std::size_t j = 0; j < av.alerts.size(); ++j)
    CHECK(av.alerts[j] == (j == jumping ? viewer::JointAlert::Jump : viewer::JointAlert::None));
  viewer::ConnectionView view;
  live.fill_flags(view, 20 / 60.0);
  REQUIRE(view.sensor_flags.size() == 1);
  CHECK(view.sensor_flags[0].avatar == 1);
  CHECK(view.sensor_flags[0].label == "0x0A");
  CHECK(view.sensor_flags[0].jump);

  scene.selected_avatar = 1;  // the panels show the selected avatar
  viewer::ViewerSettings settings;
  settings.panels.bones = settings.panels.settings = true;
  render_golden("live_jump_bone_table", scene, settings, 1280, 720);

  // The table's text is the demo file's frame 79 (as assets/demo.bvh writes it), with the
  // jump added; in metres the positions are a hundredth. (The bone table alone at 1920 px,
  // its widest, so that its value columns show.)
  mocap::test::BvhText file =
      mocap::test::read_bvh_text(mocap::test::source_dir() / "assets" / "demo.bvh");
  REQUIRE(file.rows.size() > 79);
  file.rows[79][rotation_value(jumping, 1)] += 90.0f;
  settings.panels.settings = false;
  const auto cm = mocap::test::render_in_process(scene, settings, 1920, 1080);
  mocap::test::TableExpect expect;
  expect.min_rows = 20;
  expect.must_show = "RightForeArm";
  mocap::test::check_table_matches_file(cm.lines_in("Bones"), file, 79, expect);
  settings.units = viewer::Units::Metres;
  const auto m = mocap::test::render_in_process(scene, settings, 1920, 1080);
  expect.metres = true;
  mocap::test::check_table_matches_file(m.lines_in("Bones"), file, 79, expect);
}

TEST_CASE("connect, disconnect and reconnect through the panel's requests") {
  StreamServer server(app::demo_clip(), looping_120hz());
  server.start();

  LiveOptions lo;  // not connected at start, as a window opens
  LiveSource live(lo);
  viewer::Scene scene;
  scene.avatars.emplace_back();
  scene.avatars[0].set_skeleton(neuron_skeleton({}));
  scene.source = "T-pose";
  viewer::ViewerSettings settings;
  viewer::ConnectionView view;
  CHECK_FALSE(live.drives_scene());
  live.update(scene, settings, view);
  CHECK(view.available);
  CHECK(view.state == viewer::ConnectionView::State::Disconnected);

  viewer::UiRequests req;
  req.host = "127.0.0.1";
  req.port = server.port();
  req.connect = true;
  const auto asked = std::chrono::steady_clock::now();
  live.handle(req, settings);
  REQUIRE(pump_until(live, scene, settings, view, [&] {
    return view.state == viewer::ConnectionView::State::Connected && view.frames_total > 20;
  }));
  const double since_asked_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - asked).count();
  CHECK(scene.source == "live 127.0.0.1:" + std::to_string(server.port()));
  REQUIRE(scene.avatars.size() == 1);
  CHECK(scene.avatars[0].values.size() == 354);
  CHECK(view.layout == "354 values: displacement, no reference");
  CHECK(view.format == "text");
  CHECK(view.sensor_health);
  // The last frame came after the connect was asked for (no tighter wall-clock bound: a
  // loaded machine may deschedule this loop for a while).
  CHECK(view.since_last_frame_s <= since_asked_s);
  // Arrivals: the plot has data and a median (the rate itself is checked against the
  // sender's own send stamps in the net suite's 240 Hz test, not against the wall clock).
  REQUIRE(
      pump_until(live, scene, settings, view, [&] { return view.inter_arrival_ms.size() > 30; }));
  // On a loaded machine frames come in bursts (many in one read, 0 ms apart), so the median
  // may be 0; the intervals plotted are not all 0.
  // No interval is longer than the whole time since the connect was asked for (a unit or
  // clock mix-up would be): that bound holds however loaded the machine.
  const double connected_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - asked).count();
  const float longest =
      *std::max_element(view.inter_arrival_ms.begin(), view.inter_arrival_ms.end());
  CHECK(longest > 0.0f);
  CHECK(longest <= connected_ms);
  CHECK(view.median_inter_arrival_ms <= connected_ms);

  req.clear();
  req.disconnect = true;
  live.handle(req, settings);
  REQUIRE(pump_until(live, scene, settings, view,
                     [&] { return view.state == viewer::ConnectionView::State::Disconnected; }));
  const std::vector<float> pose = scene.avatars[0].values;  // the last pose stays shown
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  live.update(scene, settings, view);
  CHECK(scene.avatars[0].values == pose);
  CHECK(view.since_last_frame_s > 0.15);

  req.clear();
  req.connect = true;
  live.handle(req, settings);
  const std::uint64_t before = view.frames_total;
  REQUIRE(pump_until(live, scene, settings, view, [&] {
    return view.state == viewer::ConnectionView::State::Connected &&
           scene.avatars[0].values != pose;
  }));
  CHECK(live.client().status().connects == 2);
  CHECK(view.frames_total >= before);
  CHECK(server.clients_accepted() == 2);
}

TEST_CASE("a sender that is not there: retrying, with the reason and a countdown") {
  // A port nobody listens on: bind one, then close it.
  std::uint16_t port = 0;
  {
    ServerOptions so;
    so.port = 0;
    StreamServer probe(app::demo_clip(), so);
    probe.start();
    port = probe.port();
  }
  LiveOptions lo;
  lo.config.port = port;
  lo.connect_on_start = true;
  LiveSource live(lo);
  viewer::Scene scene;
  viewer::ViewerSettings settings;
  viewer::ConnectionView view;
  REQUIRE(pump_until(live, scene, settings, view, [&] {
    return view.state == viewer::ConnectionView::State::Retrying && view.retry_in_s > 0.0;
  }));
  CHECK_FALSE(view.reason.empty());
  CHECK(view.since_last_frame_s < 0.0);
  CHECK(scene.avatars.empty());  // nothing replaced the scene without a frame
}

TEST_CASE("recording from the panel: start, elapsed and frames, stop, the take to open") {
  StreamServer server(app::demo_clip(), looping_120hz());
  server.start();
  LiveOptions lo;
  lo.config.port = server.port();
  lo.connect_on_start = true;
  LiveSource live(lo);
  viewer::Scene scene;
  viewer::ViewerSettings settings;
  viewer::ConnectionView view;
  REQUIRE(pump_until(live, scene, settings, view, [&] { return view.frames_total > 5; }));

  const auto path = mocap::test::output_dir() / "live_panel_take.bvh";
  std::filesystem::remove(path);
  viewer::UiRequests req;
  req.record_start = true;
  req.record_path = path.string();
  live.handle(req, settings);
  REQUIRE(pump_until(live, scene, settings, view,
                     [&] { return view.recording && view.record_frames >= 60; }));
  CHECK(view.record_elapsed_s > 0.2);
  CHECK(view.last_take.empty());
  req.clear();
  req.record_stop = true;
  live.handle(req, settings);
  REQUIRE(pump_until(live, scene, settings, view, [&] { return !view.last_take.empty(); }));
  CHECK_FALSE(view.recording);
  CHECK(view.last_take == path.string());
  const Clip take = read_bvh_file(path);
  CHECK(take.skeleton.values_per_frame == 354);
  CHECK(take.frame_count == view.record_frames);
  CHECK(take.frame_count >= 60);
}

TEST_CASE("the takes folder set in the window: the next take goes there, and it is saved") {
  StreamServer server(app::demo_clip(), looping_120hz());
  server.start();
  const auto dir = mocap::test::output_dir() / "takes_folder";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto ini = dir / "settings.ini";
  app::ViewerOptions options;
  options.takes_dir = (dir / "first").string();
  options.connect = "127.0.0.1:" + std::to_string(server.port());
  app::Session session{ini, options};
  viewer::ViewerSettings& settings = options.view;
  REQUIRE(session.open_start_scene(options, settings) == 0);
  REQUIRE(session.start_live(options, settings) == 0);  // as the window does
  CHECK(session.connection().takes_dir == (dir / "first").string());
  viewer::UiRequests req;
  req.takes_dir = (dir / "second").string();  // what the panel's field sends
  session.apply(req, settings);
  CHECK(session.connection().takes_dir == (dir / "second").string());
  req.clear();
  req.record_start = true;  // no name: a new take in the takes folder
  session.apply(req, settings);
  for (int i = 0; i < 500 && session.connection().record_frames < 30; ++i) {
    session.update(1.0 / 60.0, settings);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  CHECK(session.connection().record_frames >= 30);
  req.clear();
  req.record_stop = true;
  session.apply(req, settings);
  for (int i = 0; i < 500 && session.connection().last_take.empty(); ++i) {
    session.update(1.0 / 60.0, settings);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  const std::filesystem::path take = session.connection().last_take;
  CHECK(take.parent_path() == dir / "second");
  CHECK(std::filesystem::exists(take));
  CHECK_FALSE(std::filesystem::exists(dir / "first"));
  session.save(settings);
  app::ViewerOptions again;
  CHECK(mocap::load_settings(ini, again).warnings.empty());
  CHECK(again.takes_dir == (dir / "second").string());
}

TEST_CASE("--demo in-process: two avatars over real TCP, side by side, moving") {
  LiveOptions lo;
  lo.demo_avatars = 2;
  LiveSource live(lo);
  REQUIRE(live.demo());
  viewer::Scene scene;
  viewer::ViewerSettings settings;
  viewer::ConnectionView view;
  REQUIRE(live.wait_for_frames(scene, settings, view, 0.1, 5.0));
  CHECK(scene.source == "demo");
  REQUIRE(scene.avatars.size() == 2);
  CHECK(scene.avatars[0].offset.x < 0.0f);
  CHECK(scene.avatars[1].offset.x > 0.0f);
  const std::vector<float> first = scene.avatars[0].values;
  REQUIRE(pump_until(live, scene, settings, view,
                     [&] { return view.frames_total > 90 && scene.avatars[0].values != first; }));
  CHECK(scene.avatars[0].values != scene.avatars[1].values);  // offset in time
  CHECK(view.avatars.size() == 2);

  // A rotation order change rebuilds the header the stream stands for.
  settings.order = EulerOrder::ZXY;
  REQUIRE(pump_until(live, scene, settings, view, [&] {
    return scene.avatars[0].skeleton.rotation_order(0) == EulerOrder::ZXY;
  }));
}

TEST_CASE("sensor health over loopback: exactly the frozen and the jumping sensor flagged") {
  const std::size_t frozen = 15;  // RightForeArm, sensor 0x0A
  const std::size_t jumping = 5;  // LeftLeg, sensor 0x06
  ServerOptions so;
  so.port = 0;
  so.loop = true;
  so.rate_hz = 60.0;
  std::array<float, 3> held{};
  bool have_held = false;
  so.before_encode = [&](std::uint32_t, std::uint64_t k, std::span<float> v) {
    if (!have_held) {
      for (std::size_t c = 0; c < 3; ++c) held[c] = v[rotation_value(frozen, c)];
      have_held = true;
    }
    for (std::size_t c = 0; c < 3; ++c) v[rotation_value(frozen, c)] = held[c];
    // A sensor losing its reference: its angle steps by 120 degrees and back every 10 frames
    // (7200 deg/s in one frame). A step, not a one-frame spike: the render thread takes
    // only the newest frame, and a step shows in whichever frame it takes next.
    if ((k / 10) % 2 == 1) v[rotation_value(jumping, 1)] += 120.0f;
  };
  StreamServer server(app::demo_clip(), so);
  server.start();
  LiveOptions lo;
  lo.config.port = server.port();
  lo.connect_on_start = true;
  lo.health.freeze_seconds = 0.5;
  LiveSource live(lo);
  viewer::Scene scene;
  viewer::ViewerSettings settings;
  viewer::ConnectionView view;
  auto flagged_as_wanted = [&] {
    if (view.sensor_flags.size() != 2) return false;
    const auto& f = view.sensor_flags;
    return f[0].bone == static_cast<int>(jumping) && f[0].jump &&
           f[1].bone == static_cast<int>(frozen) && !f[1].jump;
  };
  REQUIRE(pump_until(live, scene, settings, view,
                     [&] { return view.frames_total > 90 && flagged_as_wanted(); }));
  // ...and it stays that way (nothing else gets flagged while the demo moves).
  for (int i = 0; i < 40; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(25));
    live.update(scene, settings, view);
    std::string flags;
    for (const auto& f : view.sensor_flags)
      flags += f.label + (f.jump ? " jump " : " frozen ") + std::to_string(f.for_s) + "; ";
    INFO("flags: " << flags);
    REQUIRE(flagged_as_wanted());
  }
  CHECK(view.sensor_flags[0].label == "0x06");
  CHECK(view.sensor_flags[1].label == "0x0A");
  CHECK(view.sensor_flags[1].for_s >= 0.5);
  REQUIRE(scene.avatars.size() == 1);
  const viewer::Avatar& av = scene.avatars[0];
  REQUIRE(av.health_checked);
  for (std::size_t j = 0; j < av.alerts.size(); ++j) {
    const viewer::JointAlert want = j == jumping  ? viewer::JointAlert::Jump
                                    : j == frozen ? viewer::JointAlert::Frozen
                                                  : viewer::JointAlert::None;
    CHECK_MESSAGE(av.alerts[j] == want, "joint " << j);
  }
}

TEST_CASE("steady state: taking live frames into the scene and the panel allocates nothing") {
  LiveOptions lo;
  lo.demo_avatars = 2;
  LiveSource live(lo);
  viewer::Scene scene;
  viewer::ViewerSettings settings;
  viewer::ConnectionView view;
  REQUIRE(live.wait_for_frames(scene, settings, view, 1.0, 6.0));
  int applied = 0;
  std::uint64_t snapshots = 0, last_snapshot = live.client().status().snapshot;
  const std::uint64_t allocations_before = mocap::test::counted_allocations();
  mocap::test::count_this_thread(true);
  for (int i = 0; i < 150; ++i) {
    applied += live.update(scene, settings, view);
    const std::uint64_t s = live.client().status().snapshot;
    snapshots += s != last_snapshot;
    last_snapshot = s;
    std::this_thread::sleep_for(std::chrono::milliseconds(4));
  }
  mocap::test::count_this_thread(false);
  MESSAGE("frames applied " << applied << ", status snapshots " << snapshots << ", allocations "
                            << mocap::test::counted_allocations() - allocations_before);
  CHECK(applied > 40);
  CHECK(snapshots > 3);
  CHECK(mocap::test::counted_allocations() - allocations_before == 0);
}
