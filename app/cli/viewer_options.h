// mocap-viewer's options table: every setting declared once, so the command line (CLI11, a
// contract scripts rely on), settings.ini, --help, the man page and the completion agree.
// A FIELD row declares and binds its member of ViewerOptions; a BOUND row binds a member of
// viewer::ViewerSettings (declared in viewer/, which must not include app/: the viewer's
// input is the table's storage, not a copy); a CUSTOM row binds one word to several
// members through a codec (--camera follow). Adding an option: one row, and its use.
#pragma once
#include <algorithm>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "stream/model/euler.h"
#include "stream/model/interpolation.h"
#include "stream/model/neuron_skeleton.h"
#include "stream/net/stream_client.h"
#include "viewer/viewer_types.h"

namespace CLI {
class App;
}

namespace mocap::app {

// Domain mini-language, ';' separated: "choices:a|b" (allowed words, in help order),
// "icase" (the command line also takes them in any case), "range:MIN..MAX", "positive",
// "nonneg", "nonempty", "list" (a comma list: items trimmed, empty ones dropped),
// "implicit:V" (the flag alone means V), "excludes:--other", "size" (WxH), "expect:WORDS"
// (what an error says a value of a CUSTOM row should be), "export" (File > Export passes
// it on to the headless child, in table order), "mode" (the default depends on the mode:
// mode_default()), "nodefault" (the default value means "not given": not shown).
// Help texts say what an option does; the default and the allowed words are added from
// the row (option_help), so the prose never repeats them.
// clang-format off
#define MOCAP_VIEWER_OPTIONS(FIELD, BOUND, CUSTOM)                                              \
  FIELD(file, std::string, "", "file", "", "", "a .bvh file to open")                          \
  /* One-shot commands. */                                                                     \
  FIELD(info, bool, false, "--info", "", "", "print a summary of FILE and exit")               \
  FIELD(export_positions, std::string, "", "--export-positions", "", "",                       \
        "write every joint's world position for every frame of FILE to a CSV")                 \
  FIELD(export_angles, std::string, "", "--export-angles", "", "",                             \
        "write the angle table of every frame of FILE to a CSV")                               \
  /* Live. */                                                                                  \
  FIELD(connect, std::string, "", "--connect", "", "implicit:127.0.0.1:7001",                  \
        "live: connect to a sender at HOST:PORT")                                              \
  FIELD(udp, bool, false, "--udp", "", "", "live: receive UDP datagrams on PORT instead of TCP") \
  FIELD(demo, bool, false, "--demo", "", "",                                                   \
        "start the built-in sender with the demo clip and connect to it")                      \
  FIELD(record, std::string, "", "--record", "", "",                                           \
        "record every received frame to OUT.bvh")                                              \
  FIELD(overwrite, bool, false, "--overwrite", "", "", "--record may replace existing files")  \
  FIELD(takes_dir, std::string, "~/mocap-takes", "--takes-dir", "takes_dir", "nonempty",      \
        "window: folder of new takes, each named take-DATE_TIME.bvh")                       \
  FIELD(assumed_rate, double, 60.0, "--assumed-rate", "assumed_rate", "range:1..1000",          \
        "recording: the rate (Hz) written into a take whose stream's rate cannot be measured "  \
        "(every frame in one burst; the summary says so)")                                     \
  FIELD(udp_from, std::string, "", "--udp-from", "", "",                                       \
        "--udp: accept datagrams only from HOST (an IP address)")                               \
  FIELD(duration, double, 0.0, "--duration", "", "nodefault",                                  \
        "stop after S seconds (headless live runs; a window closes by itself)")                \
  FIELD(demo_avatars, int, 1, "--demo-avatars", "", "range:1..8",                              \
        "--demo: the sender streams N avatars")                                                \
  FIELD(health_frozen_s, double, 1.0, "--health-frozen-s", "", "positive",                     \
        "sensor health: a sensor unchanged this many seconds is frozen")                     \
  FIELD(health_jump_dps, double, 1500.0, "--health-jump-dps", "", "positive",                  \
        "sensor health: a bone faster than this (deg/s) jumped")                              \
  /* Rendering and view. */                                                                    \
  FIELD(headless, bool, false, "--headless", "", "",                                           \
        "render offscreen through OSMesa (no window, no X server); with --screenshot")         \
  FIELD(screenshot, std::string, "", "--screenshot", "", "", "render to OUT.png and exit")     \
  CUSTOM(size, size, "--size", "", "size;mode", "image or window size WxH")                   \
  FIELD(frame, int, 0, "--frame", "", "", "frame to show or start playback at")                \
  CUSTOM(camera, camera, "--camera", "",                                                       \
         "choices:front|side|top|left-hand|right-hand|follow;export",                          \
         "the view: a preset, a hand close-up, or follow (the front view following the hips)") \
  CUSTOM(orbit, orbit, "--orbit", "",                                                         \
         "expect:YAW,PITCH,DISTANCE or YAW,PITCH,DISTANCE,X,Y,Z (numbers, DISTANCE > 0)",     \
         "a free camera YAW,PITCH,DISTANCE[,X,Y,Z] (degrees, cm; X,Y,Z: the point it turns "  \
         "about, else the framed skeleton's centre), as File > Export passes it")              \
  CUSTOM(camera_facing, camera_facing, "--camera-facing", "", "choices:actor|world;export",   \
         "front/side/top and the hand close-ups turn with the actor's facing (actor) or stay " \
         "fixed in the world (world)")                                                         \
  BOUND(overlay, overlay, "--overlay", "overlay", "choices:sensor|id|name|none;export",        \
        "labels over the joints")                                                              \
  CUSTOM(overlay_parts, overlay_parts, "--overlay-parts", "overlay_parts",                     \
         "choices:all|body|hands;export", "which joints get labels")                           \
  FIELD(panels, std::string, "", "--panels", "panels", "list;mode",                            \
        "panels: comma list of connection,settings,bones,status,help,timeline,curves,"         \
        "menu, or all, none")                                                                  \
  BOUND(order, order, "--order", "rotation_order",                                             \
        "choices:XYZ|XZY|YXZ|YZX|ZXY|ZYX;icase;export", "rotation order of the live stream")   \
  BOUND(variant, variant, "--variant", "variant", "choices:axis-neuron|axis-studio;export",     \
        "skeleton names of the live stream")                                                   \
  FIELD(select, std::string, "", "--select", "", "", "selected bone, by name or stream index") \
  BOUND(units, units, "--units", "units", "choices:cm|m;export", "display units")              \
  BOUND(file_units, file_units, "--file-units", "file_units", "choices:cm|m|in;export",        \
        "the length units of a generic (non-Neuron) file")                                     \
  BOUND(decimals, decimals, "--decimals", "decimals", "range:0..6;export",                     \
        "bone table: digits after the point for degrees and cm (m get 2 more)")                \
  CUSTOM(avatars, avatars, "--avatars", "", "choices:side-by-side|in-place;export",            \
         "how several avatars are placed")                                                     \
  /* Clips and contact sheets (app/export/frame_export.h). */                                         \
  FIELD(video, std::string, "", "--video", "", "",                                             \
        "render every frame of FILE (or --range) to OUT.mp4 (H.264), OUT.gif or OUT.webm "     \
        "(VP9) and exit; with --connect/--demo and --duration S, the live view")               \
  FIELD(fps, double, 0.0, "--fps", "", "range:1..240",                                         \
        "--video: frames per second; without it the take's or stream's rate")                  \
  FIELD(contact_sheet, std::string, "", "--contact-sheet", "", "",                             \
        "render frames of FILE in a grid with frame numbers and times to OUT.png, exit")       \
  FIELD(every, int, 0, "--every", "", "positive", "--contact-sheet: a tile every N frames")    \
  FIELD(count, int, 12, "--count", "", "range:1..400;excludes:--every",                        \
        "--contact-sheet: K tiles evenly spaced")                                              \
  /* File playback. */                                                                         \
  FIELD(interp, InterpolationMode, InterpolationMode::Linear, "--interp", "interpolation",     \
        "choices:nearest|linear;export", "between frames")                                     \
  FIELD(speed, double, 1.0, "--speed", "playback_speed", "range:0.1..4;export", "playback speed") \
  FIELD(loop, bool, true, "--loop,!--no-loop", "loop", "",                                     \
        "loop playback or stop at the out frame")                                              \
  FIELD(range, std::string, "", "--range", "", "", "play only frames IN:OUT (inclusive)")      \
  FIELD(root_in_place, bool, false, "--root-in-place", "", "",                                 \
        "keep the root's horizontal position at 0")                                            \
  FIELD(time, double, -1.0, "--time", "", "nonneg", "start time in seconds (instead of --frame)") \
  FIELD(play, bool, false, "--play", "", "mode", "start playing")                              \
  FIELD(pause, bool, false, "--pause", "", "excludes:--play;mode", "start paused")             \
  FIELD(trail, std::string, "", "--trail", "", "",                                             \
        "draw a fading trail behind JOINT (name or stream index)")                             \
  FIELD(trail_seconds, double, 2.0, "--trail-seconds", "", "range:0.05..60;export",            \
        "trail length in seconds")                                                             \
  BOUND(curves_seconds, curves_seconds, "--curves-seconds", "", "range:1..10",                \
        "live curves: how far back the plot reaches, in seconds")                              \
  /* Settings file (window mode only; screenshots never read it). */                           \
  FIELD(config, std::string, "", "--config", "", "", "settings file to read and save")         \
  FIELD(no_config, bool, false, "--no-config", "", "excludes:--config",                        \
        "neither read nor save the settings file")                                             \
  /* settings.ini only: the Connection panel's fields, and File > Recent. */                   \
  FIELD(host, std::string, "127.0.0.1", "", "host", "nonempty", "the Connection panel's host") \
  FIELD(port, int, 7001, "", "port", "range:1..65535", "the Connection panel's port")          \
  FIELD(protocol, Transport, Transport::Tcp, "", "protocol", "choices:tcp|udp",                \
        "the Connection panel's protocol")                                                     \
  BOUND(recent, recent_files, "", "recent", "list",                                            \
        "File > Recent, most recent first (recent.0, recent.1, ...)")
// clang-format on

struct ViewerOptions {
#define MOCAP_DECLARE_FIELD(id, Type, def, ...) Type id = def;
#define MOCAP_NO_FIELD(...)
  MOCAP_VIEWER_OPTIONS(MOCAP_DECLARE_FIELD, MOCAP_NO_FIELD, MOCAP_NO_FIELD)
#undef MOCAP_DECLARE_FIELD
#undef MOCAP_NO_FIELD
  // --size WxH (the CUSTOM row "size").
  int width = 1280, height = 720;
  // The view's settings: BOUND and CUSTOM rows write into it (see above).
  viewer::ViewerSettings view;

  // Long names (without "--") of the options given on the command line: those win over
  // the settings file.
  std::vector<std::string> given;
  bool was_given(std::string_view name) const {
    return std::find(given.begin(), given.end(), name) != given.end();
  }
  // Renders to a file and exits: a screenshot, a clip or a contact sheet.
  bool renders_to_file() const {
    return !screenshot.empty() || !video.empty() || !contact_sheet.empty();
  }
};

inline constexpr std::size_t kMaxRecentFiles = 10;

// One row of the table, as data.
struct OptionInfo {
  std::string name;        // long flag without "--", the positional's name, or the ini key
  std::string long_flag;   // "--overlay-parts"; empty: settings.ini only
  std::string short_flag;  // "-o"; empty: none
  std::string negation;    // "--no-loop" for a negatable flag
  std::string flags;       // as CLI11 takes them: "--loop,!--no-loop"
  std::string ini_key;     // empty: not persisted
  std::string help;
  std::string value_name;  // "TEXT", "INT", "FLOAT"; empty for a flag
  bool positional = false, flag = false;
  // The domain, parsed.
  std::vector<std::string> choices;
  bool ignore_case = false, positive = false, nonneg = false, nonempty = false, list = false;
  bool size = false;
  std::optional<double> min, max;
  std::string implicit_value, excludes;
  std::string expect;         // "expect:WORDS": what an error says the value should be
  bool exported = false;      // "export": File > Export passes it to its child
  bool mode_default = false;  // "mode": mode_default() says what the default is
  bool no_default = false;    // "nodefault"
  bool persists() const { return !ini_key.empty(); }
  bool on_command_line() const { return !flags.empty(); }
};

// Every row, in table order (the --help order).
const std::vector<OptionInfo>& option_table();
// The row's help as --help and the man page print it: its text and "(default ...)", the
// default read from `defaults` (a default-constructed ViewerOptions: FIELD rows' own
// defaults, BOUND rows' viewer::ViewerSettings ones), or mode_default() for a "mode" row.
std::string option_help(const OptionInfo& row, const ViewerOptions& defaults = {});

// The panels a window starts with; a render to a file starts with none. The bone table
// joins them from kBonesPanelMinWidth px wide: narrower, it leaves the 3D view too little
// room beside the left column.
inline constexpr std::string_view kWindowPanels = "connection,settings,status,timeline,menu";
inline constexpr int kBonesPanelMinWidth = 1600;
// A contact sheet's tile size when --size does not say.
inline constexpr int kContactSheetTileWidth = 320, kContactSheetTileHeight = 180;
// The panel list a run starts with when --panels (and settings.ini) did not say.
std::string default_panels(const ViewerOptions& options);
// What the default of a "mode" row is, in words ("in a window"); empty for other rows.
std::string mode_default(std::string_view name);
const OptionInfo* find_option(std::string_view name);  // by name, flag ("--x") or ini key
// The value as text ("side-by-side", "0.25", "true"; a list comma-joined); nullopt for an
// unknown name.
std::optional<std::string> get_option(const ViewerOptions& options, std::string_view name);
// Sets an option from text, checked against its domain (as settings.ini is read); false
// with `error` ("must be a|b") on an unknown name or a bad value, the option unchanged.
bool set_option(ViewerOptions& options, std::string_view name, std::string_view text,
                std::string& error);

// Declares every command-line row on `cli`, bound to `options`. After a successful
// cli.parse(), call finish_command_line to record what was given.
void add_command_line(CLI::App& cli, ViewerOptions& options);
void finish_command_line(const CLI::App& cli, ViewerOptions& options);

// Puts `path` first in `recent`, removing an earlier entry of it and the oldest beyond
// kMaxRecentFiles.
void add_recent_file(std::vector<std::string>& recent, const std::string& path);

// The dispatch targets, one file each (viewer_<command>.cpp).
int run_info(const ViewerOptions& options);
int run_export_positions(const ViewerOptions& options);
int run_export_angles(const ViewerOptions& options);
int run_headless_record(const ViewerOptions& options);
int run_viewer(const ViewerOptions& options);  // window or --headless --screenshot

}  // namespace mocap::app
