// The options table (app/cli/viewer_options.h): every row is complete and unique, every allowed
// value survives set -> get, a bad value is refused and changes nothing, and the command
// line fills the same storage as set_option.
#include <doctest/doctest.h>

#include <CLI/CLI.hpp>
#include <set>
#include <string>
#include <vector>

#include "app/cli/viewer_options.h"

using mocap::app::ViewerOptions;
namespace app = mocap::app;

TEST_CASE("options table: names unique, every row has help and a way in") {
  std::set<std::string> names, flags, keys;
  for (const app::OptionInfo& r : app::option_table()) {
    CAPTURE(r.name);
    CHECK_FALSE(r.name.empty());
    CHECK_FALSE(r.help.empty());
    CHECK((r.on_command_line() || r.persists()));
    CHECK(names.insert(r.name).second);
    if (!r.long_flag.empty()) CHECK(flags.insert(r.long_flag).second);
    if (r.persists()) CHECK(keys.insert(r.ini_key).second);
    CHECK(app::find_option(r.name) == &r);
    CHECK(app::get_option(ViewerOptions{}, r.name).has_value());
  }
  CHECK(app::option_table().size() >= 40);
  CHECK(app::find_option("--overlay-parts")->ini_key == "overlay_parts");
  CHECK(app::find_option("rotation_order")->name == "order");
  CHECK(app::find_option("loop")->negation == "--no-loop");
  CHECK(app::find_option("no-such-option") == nullptr);
}

TEST_CASE("options table: every allowed word survives set then get") {
  for (const app::OptionInfo& r : app::option_table()) {
    for (const std::string& word : r.choices) {
      CAPTURE(r.name);
      CAPTURE(word);
      ViewerOptions o;
      std::string error;
      REQUIRE_MESSAGE(app::set_option(o, r.name, word, error), error);
      CHECK(app::get_option(o, r.name) == word);
    }
  }
}

TEST_CASE("options table: a bad value is refused and changes nothing") {
  ViewerOptions o;
  std::string error;
  CHECK_FALSE(app::set_option(o, "camera", "back", error));
  CHECK(error == "camera must be front|side|top|left-hand|right-hand|follow");
  CHECK_FALSE(app::set_option(o, "speed", "5", error));
  CHECK(error == "playback_speed must be 0.1..4");
  CHECK_FALSE(app::set_option(o, "size", "0x10", error));
  CHECK(o.width == 1280);
  CHECK_FALSE(app::set_option(o, "host", "", error));
  CHECK(error == "empty host");
  CHECK_FALSE(app::set_option(o, "nope", "1", error));
  CHECK(app::get_option(o, "camera") == "front");
  // Case-insensitive where the command line is.
  REQUIRE(app::set_option(o, "order", "zxy", error));
  CHECK(o.view.order == mocap::EulerOrder::ZXY);
  // A comma list is trimmed.
  REQUIRE(app::set_option(o, "panels", " bones , timeline,", error));
  CHECK(o.panels == "bones,timeline");
}

TEST_CASE("options table: --orbit YAW,PITCH,DISTANCE[,X,Y,Z] reads and writes the same floats") {
  ViewerOptions o;
  std::string error;
  CHECK(app::get_option(o, "orbit") == "");
  REQUIRE_MESSAGE(app::set_option(o, "orbit", "35,-20.5,300", error), error);
  REQUIRE(o.view.orbit.has_value());
  CHECK(o.view.orbit->yaw_deg == 35.0f);
  CHECK(o.view.orbit->pitch_deg == -20.5f);
  CHECK(o.view.orbit->distance == 300.0f);
  CHECK_FALSE(o.view.orbit->target.has_value());
  CHECK(app::get_option(o, "orbit") == "35,-20.5,300");
  REQUIRE_MESSAGE(app::set_option(o, "orbit", "-60,30,250.25,0.1,100,-2", error), error);
  REQUIRE(o.view.orbit->target.has_value());
  CHECK(o.view.orbit->target->x == 0.1f);
  CHECK(app::get_option(o, "orbit") == "-60,30,250.25,0.1,100,-2");
  for (const char* bad : {"35,20", "35,20,0", "35,20,-3", "a,b,c", "1,2,3,4", "1,2,3,4,5",
                          "1,2,3,4,5,6,7", "1,2,3,", ",1,2,3", "1,2,nan", "1,2,inf", ""}) {
    CAPTURE(bad);
    CHECK_FALSE(app::set_option(o, "orbit", bad, error));
    CHECK(error ==
          "orbit must be YAW,PITCH,DISTANCE or YAW,PITCH,DISTANCE,X,Y,Z (numbers, DISTANCE > 0)");
  }
  CHECK(app::get_option(o, "orbit") == "-60,30,250.25,0.1,100,-2");  // unchanged
}

TEST_CASE("options table: the command line lands in the same storage") {
  ViewerOptions o;
  CLI::App cli;
  app::add_command_line(cli, o);
  std::vector<std::string> args = {
      "--camera", "follow", "--overlay-parts", "body",      "--order",  "zyx",     "--no-loop",
      "--size",   "64x48",  "--connect",       "--avatars", "in-place", "take.bvh"};
  std::reverse(args.begin(), args.end());  // CLI11 takes them last first
  cli.parse(args);
  app::finish_command_line(cli, o);
  CHECK(o.view.follow_hips);
  CHECK(o.view.camera == mocap::viewer::CameraPreset::Front);
  CHECK(o.view.overlay_body);
  CHECK_FALSE(o.view.overlay_hands);
  CHECK(o.view.order == mocap::EulerOrder::ZYX);
  CHECK_FALSE(o.loop);
  CHECK(o.width == 64);
  CHECK(o.height == 48);
  CHECK(o.connect == "127.0.0.1:7001");
  CHECK_FALSE(o.view.avatars_side_by_side);
  CHECK(o.file == "take.bvh");
  CHECK(o.was_given("no-loop"));
  CHECK(o.was_given("loop"));
  CHECK_FALSE(o.was_given("speed"));
  CHECK(app::get_option(o, "overlay-parts") == "body");
  CHECK(app::get_option(o, "camera") == "follow");
}
