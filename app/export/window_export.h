// File > Export of a clip, GIF or contact sheet from the window. It is the headless export
// itself (mocap-viewer --headless --video / --contact-sheet, app/export/frame_export_file.cpp: one
// code path), run as a child process with the window's view on its command line: the
// window keeps drawing while it renders and encodes (the GL loader is one per process, so
// an OSMesa context cannot render beside the window's in this one). Its progress lines are
// read from a pipe every frame without blocking; Cancel sends SIGINT, CTRL_BREAK on Windows (the
// export removes its part file and exits 130); it writes OUT.part and renames it at the end; a
// failure is its last line, shown in the window.
#pragma once
#include <string>
#include <vector>

#include "app/cli/viewer_options.h"
#include "app/session/playback_source.h"
#include "stream/platform/child_process.h"
#include "viewer/scene.h"
#include "viewer/viewer_types.h"

namespace mocap::app {

// The child's command line (without the program): the export, the open take and every view
// option as the window has it now (camera preset, facing, labels, units, order, selection,
// trail, playback speed, interpolation, in/out range).
std::vector<std::string> export_arguments(const ViewerOptions& base,
                                          const viewer::ViewerSettings& view,
                                          const PlaybackSource& playback,
                                          const viewer::Scene& scene,
                                          const viewer::UiRequests::ClipExport& request);

class WindowExport {
 public:
  WindowExport() = default;
  WindowExport(const WindowExport&) = delete;
  WindowExport& operator=(const WindowExport&) = delete;
  ~WindowExport();  // cancels a running export and waits for it

  // Starts `program args...`; false (and `job.error`) when it cannot.
  bool start(const std::string& program, const std::vector<std::string>& args,
             const std::string& output, viewer::ExportView& job);
  // Reads what the child printed and whether it ended; fills `job` (progress, status; on
  // the end: running false, the error or `done_message`).
  void poll(viewer::ExportView& job, std::string& done_message);
  void cancel();
  bool running() const { return child_.running(); }

 private:
  void read_output(viewer::ExportView& job);
  void finish(int exit_code, viewer::ExportView& job, std::string& done_message);

  platform::ChildProcess child_;
  bool cancelled_ = false;
  std::string pending_;  // a line not yet complete
  std::string last_error_, wrote_;
};

}  // namespace mocap::app
