// POSIX side of child_process.h: posix_spawn with both outputs on a non-blocking pipe.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>

#include "stream/platform/child_process.h"

extern char** environ;

namespace mocap::platform {

ChildProcess::~ChildProcess() {
  if (running()) {
    interrupt();
    int status = 0;
    waitpid(static_cast<pid_t>(process_), &status, 0);
  }
  if (output_ != kNone) close(static_cast<int>(output_));
}

bool ChildProcess::start(const std::string& program, const std::vector<std::string>& args,
                         const std::string& setting, std::string& error) {
  if (running()) {
    error = "a child is already running";
    return false;
  }
  int pipe_fd[2];
  if (pipe(pipe_fd) != 0) {
    error = std::strerror(errno);
    return false;
  }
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
  const std::size_t name_length = setting.find('=') + 1;
  std::vector<std::string> env_text;
  for (char** e = environ; *e; ++e)
    if (std::strncmp(*e, setting.c_str(), name_length) != 0) env_text.emplace_back(*e);
  env_text.push_back(setting);
  std::vector<char*> envp;
  for (std::string& e : env_text) envp.push_back(e.data());
  envp.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  close(pipe_fd[1]);
  if (rc != 0) {
    close(pipe_fd[0]);
    error = program + ": " + std::strerror(rc);
    return false;
  }
  if (output_ != kNone) close(static_cast<int>(output_));
  process_ = pid;
  output_ = pipe_fd[0];
  fcntl(pipe_fd[0], F_SETFL, fcntl(pipe_fd[0], F_GETFL) | O_NONBLOCK);
  return true;
}

void ChildProcess::read_available(std::string& into) {
  if (output_ == kNone) return;
  char buffer[4096];
  for (;;) {
    const ssize_t n = read(static_cast<int>(output_), buffer, sizeof buffer);
    if (n <= 0) break;
    into.append(buffer, static_cast<std::size_t>(n));
  }
}

bool ChildProcess::ended(int& exit_code) {
  if (!running()) return false;
  int status = 0;
  if (waitpid(static_cast<pid_t>(process_), &status, WNOHANG) != process_) return false;
  process_ = kNone;
  exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return true;
}

void ChildProcess::interrupt() {
  if (running()) kill(static_cast<pid_t>(process_), SIGINT);
}

std::string own_program_path() {
  char buffer[4096];
  const ssize_t n = readlink("/proc/self/exe", buffer, sizeof buffer - 1);
  return n > 0 ? std::string(buffer, static_cast<std::size_t>(n)) : std::string("mocap-viewer");
}

}  // namespace mocap::platform
