// The options table (app/cli/viewer_options.h): every row is complete and unique, every allowed
// value survives set -> get, a bad value is refused and changes nothing, the command line
// fills the same storage as set_option, and --help, the man page and the completion take
// each row's default and words from the row.
#include <doctest/doctest.h>

#include <CLI/CLI.hpp>
#include <set>
#include <string>
#include <vector>

#include "app/cli/command_docs.h"
#include "app/cli/exit_codes.h"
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

namespace {

bool has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// --help as the program prints it, and its man page, from the same table.
struct Docs {
  ViewerOptions options;
  CLI::App cli;
  std::string help, man, completion;
  Docs() {
    app::add_command_line(cli, options);
    cli.footer(app::exit_status_help());
    help = cli.help();
    man = app::man_page(app::viewer_command_doc(cli), "0");
    completion = app::bash_completion(app::viewer_command_doc(cli));
  }
};

}  // namespace

TEST_CASE("options table: no help text types a default or a list of the row's words") {
  for (const app::OptionInfo& r : app::option_table()) {
    CAPTURE(r.name);
    CHECK_FALSE(has(r.help, "default"));
    if (r.choices.size() > 1) {
      std::string words;
      for (const std::string& c : r.choices) words += (words.empty() ? "" : "|") + c;
      CHECK_FALSE(has(r.help, words));
      CHECK_FALSE(has(r.help, r.choices[0] + "|" + r.choices[1]));
    }
  }
}

TEST_CASE("options table: a row's default is in --help and the man page, read from the row") {
  const Docs d;
  // A FIELD row, a BOUND row (viewer::ViewerSettings' default), a CUSTOM row, a negatable flag.
  for (const char* row : {"health-jump-dps", "order", "camera", "overlay", "loop", "count"}) {
    CAPTURE(row);
    const app::OptionInfo& r = *app::find_option(row);
    const std::string help = app::option_help(r);
    CHECK(help != r.help);
    CHECK(has(d.help, help));
    std::string roff;  // the man page escapes '-'
    for (char c : help) roff += c == '-' ? std::string("\\-") : std::string(1, c);
    CHECK(has(d.man, roff));
  }
  CHECK(has(d.help, "jumped (default 1500)"));
  CHECK(has(d.help, "rotation order of the live stream (default YXZ)"));
  CHECK(has(d.help, "(default --loop)"));
  CHECK(has(d.help, "(default front)"));
  // No default shown where the default means "not given".
  CHECK(app::option_help(*app::find_option("fps")) == app::find_option("fps")->help);
  CHECK(app::option_help(*app::find_option("duration")) == app::find_option("duration")->help);
  CHECK(app::option_help(*app::find_option("record")) == app::find_option("record")->help);
  // Words: CLI11 shows them in --help, the man page and the completion from the row.
  CHECK(has(d.help, "TEXT:{side-by-side,in-place}"));
  CHECK(has(d.man, "(side\\-by\\-side|in\\-place)"));
  CHECK(has(d.completion, "compgen -W \"side-by-side in-place\""));
  CHECK(has(d.man, "(0.1..4)"));  // --speed's range
}

TEST_CASE("options table: changing a row's default changes its help") {
  ViewerOptions changed;
  changed.health_jump_dps = 900;
  changed.view.order = mocap::EulerOrder::ZXY;
  changed.view.avatars_side_by_side = false;
  changed.loop = false;
  CHECK(has(app::option_help(*app::find_option("health-jump-dps"), changed), "(default 900)"));
  CHECK(has(app::option_help(*app::find_option("order"), changed), "(default ZXY)"));
  CHECK(has(app::option_help(*app::find_option("avatars"), changed), "(default in-place)"));
  CHECK(has(app::option_help(*app::find_option("loop"), changed), "(default --no-loop)"));
  CHECK_FALSE(has(app::option_help(*app::find_option("health-jump-dps"), changed), "1500"));
}

TEST_CASE("options table: mode-dependent defaults come from the constants the code uses") {
  const Docs d;
  ViewerOptions o;
  CHECK(app::default_panels(o) == app::kWindowPanels);
  o.width = app::kBonesPanelMinWidth;
  CHECK(app::default_panels(o) == std::string(app::kWindowPanels) + ",bones");
  o.screenshot = "x.png";
  CHECK(app::default_panels(o) == "none");
  const std::string panels = app::option_help(*app::find_option("panels"));
  CHECK(has(panels, std::string(app::kWindowPanels)));
  CHECK(has(panels, std::to_string(app::kBonesPanelMinWidth)));
  CHECK(has(d.help, panels));
  CHECK(has(app::option_help(*app::find_option("size")),
            "(default 1280x720; a --contact-sheet "
            "tile 320x180)"));
  CHECK(has(app::option_help(*app::find_option("play")), "(default in a window)"));
  CHECK(has(app::option_help(*app::find_option("pause")), "(default when rendering to a file)"));
}

TEST_CASE("options table: File > Export passes on the rows marked export, in table order") {
  std::vector<std::string> exported;
  for (const app::OptionInfo& r : app::option_table())
    if (r.exported) exported.push_back(r.long_flag);
  // The export child's command line, as the window has always written it.
  CHECK(exported == std::vector<std::string>{"--camera", "--camera-facing", "--overlay",
                                             "--overlay-parts", "--order", "--variant", "--units",
                                             "--file-units", "--decimals", "--avatars", "--interp",
                                             "--speed", "--trail-seconds"});
}

TEST_CASE("exit codes: one table, in --help and the man page") {
  const Docs d;
  CHECK(has(d.help, "EXIT STATUS:\n"));
  CHECK(has(d.man, ".SH EXIT STATUS\n"));
  std::set<int> codes;
  for (const app::ExitCode& e : app::kExitCodes) {
    CAPTURE(e.code);
    CHECK(codes.insert(e.code).second);
    CHECK(has(d.help, "  " + std::to_string(e.code) + " "));
    CHECK(has(d.man, ".B " + std::to_string(e.code) + "\n"));
    CHECK(has(app::exit_codes_list(), std::to_string(e.code) + " " + std::string(e.name) + "\n"));
  }
  CHECK(codes ==
        std::set<int>{app::kExitDone, app::kExitFailed, app::kExitUsage, app::kExitInterrupted});
}
