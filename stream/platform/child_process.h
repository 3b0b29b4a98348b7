// A child program whose standard output and error come back on one pipe, read without
// waiting (the window's export, app/export/window_export.cpp). posix_spawn on POSIX
// (child_posix.cpp), CreateProcessW with a wide command line on Windows (child_win32.cpp).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace mocap::platform {

class ChildProcess {
 public:
  ChildProcess() = default;
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess();  // interrupts a running child and waits for it

  // Starts `program args...` (UTF-8) with this process's environment plus `setting`
  // ("NAME=value", replacing NAME's value); false and `error` when it cannot.
  bool start(const std::string& program, const std::vector<std::string>& args,
             const std::string& setting, std::string& error);
  // Appends what the child printed since the last call to `into`; never waits.
  void read_available(std::string& into);
  // True once the child has ended (then not running any more): its exit code, -1 when a
  // signal ended it.
  bool ended(int& exit_code);
  // Asks the child to stop as Ctrl+C would (SIGINT; CTRL_BREAK on Windows).
  void interrupt();
  bool running() const { return process_ != kNone; }

 private:
  static constexpr std::intptr_t kNone = -1;
  std::intptr_t process_ = kNone;  // a pid, or the process HANDLE
  std::intptr_t output_ = kNone;   // the pipe's read end: a descriptor, or a HANDLE
  unsigned long id_ = 0;
};

// This program's own file (/proc/self/exe, GetModuleFileNameW), to start a copy of it.
std::string own_program_path();

}  // namespace mocap::platform
