// A window session's data side: the scene, the sources that fill it (PlaybackSource for a
// file, LiveSource for a stream, a BackgroundLoad for File > Open), the Connection panel's
// view and the user's settings file. Every frame it advances the sources (update) and then
// applies what the viewer asked for (apply); it never draws. The main loop in
// app/programs/viewer_window.cpp is the viewer and this, side by side.
#pragma once
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "app/cli/settings.h"
#include "app/cli/viewer_options.h"
#include "app/export/window_export.h"
#include "app/session/live_source.h"
#include "app/session/playback_source.h"
#include "viewer/scene.h"
#include "viewer/viewer_types.h"

namespace mocap::app {

class Session {
 public:
  // `settings_path`: the settings.ini this run reads and saves (none for screenshots);
  // `options` the run's options, settings.ini already read under the command line.
  Session(std::optional<std::filesystem::path> settings_path, ViewerOptions options);

  // Avatar 0 from FILE (or the Neuron T-pose), the start options, --select and --trail.
  // Returns 0, or the exit code after printing the error. In a window a file that cannot be
  // read is no exit: the window opens on the T-pose and shows the error (stderr too), and a
  // file cut short asks, as from File > Open; a --screenshot still exits 1 on either.
  int open_start_scene(const ViewerOptions& o, viewer::ViewerSettings& settings);
  // The live source of this run (--connect / --demo connect at once; a window always has
  // one; a plain screenshot none) and --record. 0 or the exit code after printing the error.
  int start_live(const ViewerOptions& o, const viewer::ViewerSettings& settings);

  // One frame before the viewer draws: a finished background open, file playback, new live
  // frames. True when the camera should frame the scene again (a file opened, the live
  // stream took over, avatars came or went, their arrangement changed).
  bool update(double dt, viewer::ViewerSettings& settings);
  // What the viewer asked for this frame: connection, playback, files, exports, trail.
  void apply(const viewer::UiRequests& req, viewer::ViewerSettings& settings);
  // --headless --screenshot: waits for the first live frames (and --duration more of the
  // stream). 0 or the exit code after printing the error.
  int wait_for_live(const ViewerOptions& o, viewer::ViewerSettings& settings);
  // File playback only (the screenshot's fixed clock).
  void step_playback(double dt);
  // Saves what the session ended with into the settings file (if this run has one).
  void save(const viewer::ViewerSettings& settings) const;

  viewer::Scene& scene() { return scene_; }
  const viewer::Scene& scene() const { return scene_; }
  viewer::ConnectionView& connection() { return connection_; }
  const viewer::ConnectionView& connection() const { return connection_; }
  LiveSource* live() { return live_.get(); }
  PlaybackSource& playback() { return playback_; }  // --video, --contact-sheet
  // The program File > Export runs for a clip or a contact sheet: this one (a test names
  // the real mocap-viewer, being itself another program).
  void set_export_program(std::string path) { export_program_ = std::move(path); }

 private:
  void finish_background_load(viewer::ViewerSettings& settings);
  void start_open(const std::string& path);
  // Every entry point's read file ends here (the command line, File > Open, recent files,
  // a drop, Open take): an error is shown, a file cut short waits for the user's choice,
  // a good one is installed. False when it was not installed now.
  bool receive_file(std::optional<Clip> clip, const std::string& error, const std::string& path,
                    bool from_command_line, viewer::ViewerSettings& settings);
  void install_file(Clip clip, const std::string& path, viewer::ViewerSettings& settings);
  void show_file_error(const std::string& error);
  // The command line's state for its file and the T-pose: playback start options,
  // --select, --trail. Empty, or what is wrong.
  std::string apply_start_state(const ViewerOptions& o, bool have_file);
  void answer_cut_short(bool open, viewer::ViewerSettings& settings);
  // Avatar 0 of a generic file in the units the settings say; true when that changed it.
  bool apply_file_units(const viewer::ViewerSettings& settings);

  std::optional<std::filesystem::path> settings_path_;
  ViewerOptions options_;           // saved on exit with what the session ended with
  bool had_settings_file_ = false;  // settings.ini existed at start: its endpoint is a real one
  viewer::Scene scene_;
  viewer::ConnectionView connection_;  // without a live source: shows "disconnected"
  PlaybackSource playback_;
  std::unique_ptr<LiveSource> live_;
  BackgroundLoad loader_;
  WindowExport export_;  // File > Export of a clip or contact sheet, beside the window
  std::string export_program_ = platform::own_program_path();
  // A file cut short, read but not installed until the user says so.
  struct PendingFile {
    Clip clip;
    std::string path;
    bool from_command_line = false;
  };
  std::optional<PendingFile> pending_;
  ViewerOptions start_options_;  // the command line: its file's start state, if it waits
  std::string framed_source_;
  bool reframe_ = false;
  std::size_t framed_avatars_ = 1;
  bool framed_side_by_side_ = true;
};

}  // namespace mocap::app
