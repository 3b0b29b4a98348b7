// mocap-viewer entry point: parses the command line and dispatches to one command.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "app/viewer_options.h"

using mocap::app::ViewerOptions;

int main(int argc, char** argv) {
  ViewerOptions o;
  CLI::App cli{"mocap-viewer: live Perception Neuron viewer and BVH player"};
  cli.add_option("file", o.file, "a .bvh file to open");
  cli.add_flag("--info", o.info, "print a summary of FILE and exit");
  cli.add_option("--export-positions", o.export_positions,
                 "write every joint's world position for every frame of FILE to a CSV");
  cli.add_option("--export-angles", o.export_angles,
                 "write the angle table of every frame of FILE to a CSV");
  cli.add_option("--connect", o.connect, "live: connect to a sender at HOST:PORT")
      ->expected(0, 1)
      ->default_str("127.0.0.1:7001");
  cli.add_flag("--udp", o.udp, "live: receive UDP datagrams on PORT instead of TCP");
  cli.add_flag("--demo", o.demo, "start the built-in sender with the demo clip and connect to it");
  cli.add_option("--record", o.record, "record every received frame to OUT.bvh");
  cli.add_option("--duration", o.duration,
                 "stop after S seconds (headless live runs; a window closes by itself)");
  cli.add_option("--demo-avatars", o.demo_avatars, "--demo: the sender streams N avatars (1-8)")
      ->check(CLI::Range(1, 8));
  cli.add_option("--avatars", o.avatars, "several avatars: side-by-side|in-place")
      ->check(CLI::IsMember({"side-by-side", "in-place"}));
  cli.add_option("--health-frozen-s", o.health_frozen_s,
                 "sensor health: a sensor unchanged this many seconds is frozen (default 1)")
      ->check(CLI::PositiveNumber);
  cli.add_option("--health-jump-dps", o.health_jump_dps,
                 "sensor health: a bone faster than this (deg/s) jumped (default 1500)")
      ->check(CLI::PositiveNumber);
  cli.add_flag("--headless", o.headless,
               "render offscreen through OSMesa (no window, no X server); with --screenshot");
  cli.add_option("--screenshot", o.screenshot, "render to OUT.png and exit");
  cli.add_option_function<std::string>(
      "--size",
      [&](const std::string& s) {
        if (std::sscanf(s.c_str(), "%dx%d", &o.width, &o.height) != 2 || o.width <= 0 ||
            o.height <= 0 || o.width > 16384 || o.height > 16384)
          throw CLI::ValidationError("--size", "expected WxH, e.g. 1280x720");
      },
      "image or window size WxH (default 1280x720)");
  cli.add_option("--frame", o.frame, "frame to show or start playback at");
  cli.add_option("--camera", o.camera, "front|side|top|left-hand|right-hand|follow")
      ->check(CLI::IsMember({"front", "side", "top", "left-hand", "right-hand", "follow"}));
  cli.add_option("--camera-facing", o.camera_facing,
                 "front/side/top and the hand close-ups turn with the actor's facing (actor, "
                 "the default) or stay fixed in the world (world)")
      ->check(CLI::IsMember({"actor", "world"}));
  cli.add_option("--overlay", o.overlay, "labels over the joints: sensor|id|name|none")
      ->check(CLI::IsMember({"sensor", "id", "name", "none"}));
  cli.add_option("--overlay-parts", o.overlay_parts, "which labels: all|body|hands")
      ->check(CLI::IsMember({"all", "body", "hands"}));
  cli.add_option("--panels", o.panels,
                 "panels: comma list of connection,settings,bones,status,help,timeline,curves,"
                 "menu, or all, none (default: none in a --screenshot; in a window connection, "
                 "settings, status, timeline, menu, and bones from 1600 px wide)");
  cli.add_option("--order", o.order, "rotation order of the live stream (default YXZ)")
      ->check(CLI::IsMember({"XYZ", "XZY", "YXZ", "YZX", "ZXY", "ZYX"}, CLI::ignore_case));
  cli.add_option("--variant", o.variant, "skeleton names of the live stream")
      ->check(CLI::IsMember({"axis-neuron", "axis-studio"}));
  cli.add_option("--select", o.select, "selected bone, by name or stream index");
  cli.add_option("--units", o.units, "display units: cm|m")->check(CLI::IsMember({"cm", "m"}));
  cli.add_option("--speed", o.speed, "playback speed, 0.1 .. 4 (default 1)")
      ->check(CLI::Range(0.1, 4.0));
  cli.add_flag("--loop,!--no-loop", o.loop, "loop playback (default) or stop at the out frame");
  cli.add_option("--range", o.range, "play only frames IN:OUT (inclusive)");
  cli.add_option("--interp", o.interp, "between frames: nearest|linear (default linear)")
      ->check(CLI::IsMember({"nearest", "linear"}));
  cli.add_flag("--root-in-place", o.root_in_place, "keep the root's horizontal position at 0");
  cli.add_option("--time", o.time, "start time in seconds (instead of --frame)")
      ->check(CLI::NonNegativeNumber);
  auto* play = cli.add_flag("--play", o.play, "start playing (default in a window)");
  cli.add_flag("--pause", o.pause, "start paused (default in a --screenshot)")->excludes(play);
  cli.add_option("--trail", o.trail, "draw a fading trail behind JOINT (name or stream index)");
  cli.add_option("--trail-seconds", o.trail_seconds, "trail length in seconds (default 2)")
      ->check(CLI::Range(0.05, 60.0));
  auto* config = cli.add_option("--config", o.config, "settings file to read and save");
  cli.add_flag("--no-config", o.no_config, "neither read nor save the settings file")
      ->excludes(config);
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e);
  }
  for (const CLI::Option* opt : cli.get_options())
    if (opt->count() > 0)
      for (const std::string& name : opt->get_lnames()) o.given.push_back(name);
  if (cli.count("--connect") && o.connect.empty()) o.connect = "127.0.0.1:7001";

  if (o.info) return mocap::app::run_info(o);
  if (!o.export_positions.empty()) return mocap::app::run_export_positions(o);
  if (!o.export_angles.empty()) return mocap::app::run_export_angles(o);
  if (o.headless && o.screenshot.empty() && (!o.connect.empty() || o.demo))
    return mocap::app::run_headless_record(o);
  return mocap::app::run_viewer(o);
}
