// mocap-viewer's command line: every user-visible setting, so that any screenshot or run
// is reproducible from one command line. This is a contract scripts rely on.
#pragma once
#include <algorithm>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mocap::app {

struct ViewerOptions {
  std::string file;  // FILE.bvh (positional), empty: none

  // One-shot commands.
  bool info = false;             // --info FILE: summary, exit
  std::string export_positions;  // --export-positions OUT.csv FILE
  std::string export_angles;     // --export-angles OUT.csv FILE: the angle table, every frame

  // Live.
  std::string connect;    // --connect HOST:PORT ("" = not live; default 127.0.0.1:7001)
  bool udp = false;       // --udp: receive UDP datagrams on PORT instead of TCP
  bool demo = false;      // --demo: in-process emulator with the demo clip
  std::string record;     // --record OUT.bvh
  double duration = 0.0;  // --duration S (headless live runs)
  int demo_avatars = 1;   // --demo-avatars N: the demo sender streams N avatars
  std::string avatars = "side-by-side";  // --avatars side-by-side|in-place (several avatars)
  double health_frozen_s = 1.0;          // --health-frozen-s S: no change this long = frozen sensor
  double health_jump_dps = 1500.0;       // --health-jump-dps D: faster than this = jump

  // Rendering and view.
  bool headless = false;                // --headless: OSMesa, no window
  std::string screenshot;               // --screenshot OUT.png
  int width = 1280, height = 720;       // --size WxH
  int frame = 0;                        // --frame N (file playback start frame)
  std::string camera = "front";         // --camera front|side|top|left-hand|right-hand|follow
  std::string camera_facing = "actor";  // --camera-facing actor|world
  std::string overlay = "none";         // --overlay sensor|id|name|none
  std::string overlay_parts = "all";    // --overlay-parts all|body|hands
  std::string panels = "";    // --panels LIST: comma list of connection,settings,bones,status,...
  std::string order = "YXZ";  // --order: rotation order applied to the live stream
  std::string variant = "axis-neuron";  // --variant axis-neuron|axis-studio
  std::string select;                   // --select BONE: selected bone (name or stream index)
  std::string units = "cm";             // --units cm|m

  // File playback.
  double speed = 1.0;                // --speed X (0.1 .. 4)
  bool loop = true;                  // --loop / --no-loop
  std::string range;                 // --range IN:OUT (frames, inclusive)
  std::string interp = "linear";     // --interp nearest|linear
  bool root_in_place = false;        // --root-in-place
  double time = -1.0;                // --time T: start time in seconds (< 0: use --frame)
  bool play = false, pause = false;  // --play / --pause (window default: play; screenshot: pause)
  std::string trail;                 // --trail JOINT: a fading trail behind this joint
  double trail_seconds = 2.0;        // --trail-seconds S

  // Settings file (window mode only; screenshots never read it).
  std::string config;      // --config PATH instead of the default settings.ini
  bool no_config = false;  // --no-config: neither read nor write settings

  // Long names (without "--") of the options given on the command line: those win over
  // the settings file.
  std::vector<std::string> given;
  bool was_given(std::string_view name) const {
    return std::find(given.begin(), given.end(), name) != given.end();
  }
};

// The dispatch targets, one file each (viewer_<command>.cpp).
int run_info(const ViewerOptions& options);
int run_export_positions(const ViewerOptions& options);
int run_export_angles(const ViewerOptions& options);
int run_headless_record(const ViewerOptions& options);
int run_viewer(const ViewerOptions& options);  // window or --headless --screenshot

}  // namespace mocap::app
