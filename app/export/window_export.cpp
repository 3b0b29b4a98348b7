// The window's export child (see window_export.h): its command line, the process, its pipe.
#include "app/export/window_export.h"

#include "app/cli/exit_codes.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string_view>

#ifndef _WIN32
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
extern char** environ;
#endif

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

#ifdef _WIN32
std::string own_program_path() {
  return {};
}
WindowExport::~WindowExport() = default;
bool WindowExport::start(const std::string&, const std::vector<std::string>&, const std::string&,
                         viewer::ExportView& job) {
  job.error = "exporting from the window is not available in this build";
  ++job.error_serial;
  return false;
}
void WindowExport::poll(viewer::ExportView&, std::string&) {}
void WindowExport::cancel() {}
void WindowExport::read_output(viewer::ExportView&) {}
void WindowExport::finish(int, viewer::ExportView&, std::string&) {}
#else

std::string own_program_path() {
  char buffer[4096];
  const ssize_t n = readlink("/proc/self/exe", buffer, sizeof buffer - 1);
  return n > 0 ? std::string(buffer, static_cast<std::size_t>(n)) : std::string("mocap-viewer");
}

WindowExport::~WindowExport() {
  if (pid_ > 0) {
    kill(pid_, SIGINT);
    int status = 0;
    waitpid(pid_, &status, 0);
  }
  if (fd_ >= 0) close(fd_);
}

bool WindowExport::start(const std::string& program, const std::vector<std::string>& args,
                         const std::string& output, viewer::ExportView& job) {
  const int serial = job.error_serial;
  job = viewer::ExportView{};
  job.error_serial = serial;
  auto fail = [&](const std::string& why) {
    job.error = "cannot export " + output + ": " + why;
    ++job.error_serial;
    return false;
  };
  if (pid_ > 0) return fail("an export is already running");
  int pipe_fd[2];
  if (pipe(pipe_fd) != 0) return fail(std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fd[1], STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, pipe_fd[1], STDERR_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipe_fd[0]);
  posix_spawn_file_actions_addclose(&actions, pipe_fd[1]);
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  // A progress line every 1 % (not every tenth, as a log gets): the bar in the window moves.
  std::vector<std::string> env_text;
  for (char** e = environ; *e; ++e)
    if (std::strncmp(*e, "MOCAP_PROGRESS_STEPS=", 21) != 0) env_text.emplace_back(*e);
  env_text.emplace_back("MOCAP_PROGRESS_STEPS=100");
  std::vector<char*> envp;
  for (std::string& e : env_text) envp.push_back(e.data());
  envp.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  close(pipe_fd[1]);
  if (rc != 0) {
    close(pipe_fd[0]);
    return fail(program + ": " + std::strerror(rc));
  }
  pid_ = pid;
  fd_ = pipe_fd[0];
  fcntl(fd_, F_SETFL, fcntl(fd_, F_GETFL) | O_NONBLOCK);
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
  char buffer[4096];
  for (;;) {
    const ssize_t n = read(fd_, buffer, sizeof buffer);
    if (n <= 0) break;
    pending_.append(buffer, static_cast<std::size_t>(n));
  }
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
  if (pid_ <= 0) return;
  read_output(job);
  int status = 0;
  if (waitpid(pid_, &status, WNOHANG) != pid_) return;
  pid_ = -1;
  read_output(job);  // what it printed last
  close(fd_);
  fd_ = -1;
  finish(status, job, done_message);
}

void WindowExport::finish(int status, viewer::ExportView& job, std::string& done_message) {
  job.running = false;
  const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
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
  if (pid_ <= 0) return;
  cancelled_ = true;
  kill(pid_, SIGINT);
}

#endif

}  // namespace mocap::app
