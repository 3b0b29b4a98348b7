// The window's export child (see window_export.h): its command line, the process, its pipe.
#include "app/export/window_export.h"

#include "app/cli/exit_codes.h"

#include <cstdio>
#include <string_view>

namespace mocap::app {

std::vector<std::string> export_arguments(const ViewerOptions& base,
                                          const viewer::ViewerSettings& view,
                                          const PlaybackSource& playback,
                                          const viewer::Scene& scene,
                                          const viewer::UiRequests::ClipExport& request) {
  ViewerOptions o = base;
  o.view = view;
  o.speed = playback.clock().speed();
  o.interp = playback.interpolation;
  o.trail_seconds = scene.trail.trail.length();
  std::vector<std::string> args = {
      "--headless", request.contact_sheet ? "--contact-sheet" : "--video", request.path};
  // The rows marked "export", so a value is spelled as the command line takes it.
  for (const OptionInfo& row : option_table())
    if (row.exported)
      if (const std::optional<std::string> v = get_option(o, row.name)) {
        args.push_back(row.long_flag);
        args.push_back(*v);
      }
  args.insert(args.end(),
              {"--size", std::to_string(request.width) + "x" + std::to_string(request.height)});
  args.insert(args.end(), {"--panels", request.panels ? viewer::panels_to_list(view.panels)
                                                      : std::string("none")});
  args.insert(args.end(), {"--range", std::to_string(playback.clock().in_frame()) + ":" +
                                          std::to_string(playback.clock().out_frame())});
  if (playback.root_in_place) args.push_back("--root-in-place");
  if (request.orbit) {  // the camera the user orbited to, not the preset it started from
    ViewerOptions free_camera;
    free_camera.view.orbit = request.orbit;
    args.insert(args.end(), {"--orbit", *get_option(free_camera, "orbit")});
  }
  const viewer::Avatar& av = scene.avatars[0];
  auto joint_name = [&](int j) { return av.skeleton.joints[static_cast<std::size_t>(j)].name; };
  const int joints = static_cast<int>(av.skeleton.joints.size());
  if (scene.selected_avatar == 0 && scene.selected_joint >= 0 && scene.selected_joint < joints)
    args.insert(args.end(), {"--select", joint_name(scene.selected_joint)});
  if (scene.trail.avatar == 0 && scene.trail.joint >= 0 && scene.trail.joint < joints)
    args.insert(args.end(), {"--trail", joint_name(scene.trail.joint)});
  if (request.contact_sheet)
    args.insert(args.end(), {"--count", std::to_string(request.count)});
  else if (request.fps > 0)
    args.insert(args.end(), {"--fps", std::to_string(request.fps)});
  args.push_back(playback.path());
  return args;
}

WindowExport::~WindowExport() = default;  // the child is interrupted and waited for

bool WindowExport::start(const std::string& program, const std::vector<std::string>& args,
                         const std::string& output, viewer::ExportView& job) {
  const int serial = job.error_serial;
  job = viewer::ExportView{};
  job.error_serial = serial;
  if (child_.running()) {
    job.error = "cannot export " + output + ": an export is already running";
    ++job.error_serial;
    return false;
  }
  // A progress line every 1 % (not every tenth, as a log gets): the bar in the window moves.
  std::string error;
  if (!child_.start(program, args, "MOCAP_PROGRESS_STEPS=100", error)) {
    job.error = "cannot export " + output + ": " + error;
    ++job.error_serial;
    return false;
  }
  cancelled_ = false;
  pending_.clear();
  last_error_.clear();
  wrote_.clear();
  job.running = true;
  job.output = output;
  job.status = "starting";
  return true;
}

// Lines: the progress bar's "OUT [###  ] 12/500 frames  30.1 frames/s  16.2 s left", the
// export's "mocap-viewer: ..." (a warning or the error) and its "wrote ..." at the end.
void WindowExport::read_output(viewer::ExportView& job) {
  child_.read_available(pending_);
  for (std::size_t eol; (eol = pending_.find_first_of("\r\n")) != std::string::npos;) {
    const std::string line = pending_.substr(0, eol);
    pending_.erase(0, eol + 1);
    if (line.empty()) continue;
    long long done = 0, total = 0;
    const std::size_t bar = line.rfind("] ");
    if (bar != std::string::npos &&
        std::sscanf(line.c_str() + bar + 2, "%lld/%lld", &done, &total) == 2 && total > 0) {
      job.progress = static_cast<float>(static_cast<double>(done) / static_cast<double>(total));
      job.status = line.substr(bar + 2);
    } else if (line.starts_with("wrote ")) {
      wrote_ = line;
    } else if (line.starts_with("mocap-viewer: ")) {
      last_error_ = line.substr(14);
      job.status = last_error_;
    }
  }
}

void WindowExport::poll(viewer::ExportView& job, std::string& done_message) {
  if (!child_.running()) return;
  read_output(job);
  int code = 0;
  if (!child_.ended(code)) return;
  read_output(job);  // what it printed last
  finish(code, job, done_message);
}

void WindowExport::finish(int code, viewer::ExportView& job, std::string& done_message) {
  job.running = false;
  if (code == 0) {
    job.progress = 1.0f;
    done_message = wrote_.empty() ? "wrote " + job.output : wrote_;
  } else if (cancelled_ || code == kExitInterrupted) {
    done_message = "export cancelled: " + job.output + " not written";
  } else {
    job.error = "Export of " + job.output + " failed: " +
                (last_error_.empty() ? "the export exited " + std::to_string(code) : last_error_);
    ++job.error_serial;
    done_message = "export failed";
  }
}

void WindowExport::cancel() {
  if (!child_.running()) return;
  cancelled_ = true;
  child_.interrupt();
}

}  // namespace mocap::app
