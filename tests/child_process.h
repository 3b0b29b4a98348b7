// Running the project's own programs from a test, on Linux and on Windows (under Wine):
// where a program is, a command's whole output and exit code, and which tests need POSIX.
#pragma once
#include <doctest/doctest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#ifndef _WIN32
#include <sys/wait.h>
#endif

namespace mocap::test {

// `dir/name` with the system's program suffix, in the system's separators (cmd.exe reads
// a leading '/' as an option, so Windows gets backslashes).
inline std::filesystem::path program_path(const std::filesystem::path& dir,
                                          const std::string& name) {
#ifdef _WIN32
  return (dir / (name + ".exe")).make_preferred();
#else
  return dir / name;
#endif
}

// A child process whose standard output is read through a pipe (popen: sh -c on Linux,
// cmd.exe /c on Windows; both take `2>&1`).
inline FILE* open_command(const std::string& command) {
  std::fflush(nullptr);
#ifdef _WIN32
  // cmd.exe /c drops the first and the last '"' of a line that starts with one and holds
  // more than two ("prog" ... "file" would lose both halves' quotes): one more pair outside.
  return ::_popen(("\"" + command + "\"").c_str(), "rb");
#else
  return ::popen(command.c_str(), "r");
#endif
}

// Waits for the child; its exit code, or -1 when it did not exit by itself (a signal).
inline int close_command(FILE* pipe) {
#ifdef _WIN32
  return ::_pclose(pipe);
#else
  const int status = ::pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
#endif
}

// Runs `command` to its end: its whole standard output (CR LF from Windows programs made LF).
inline std::string run_command(const std::string& command, int& exit_code) {
  FILE* p = open_command(command);
  REQUIRE(p != nullptr);
  std::string out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p))
    for (const char* c = buf; *c; ++c)
      if (*c != '\r') out += *c;
  exit_code = close_command(p);
  return out;
}

}  // namespace mocap::test

// A test case that needs POSIX (fork, signals, /proc, FIFOs): on Windows it is reported as
// skipped, by name, with the reason; elsewhere it runs as written.
#ifdef _WIN32
#define MOCAP_POSIX_ONLY(why)                                  \
  do {                                                         \
    MESSAGE("SKIPPED: POSIX-only on Windows (" << why << ")"); \
    return;                                                    \
  } while (false)
#else
#define MOCAP_POSIX_ONLY(why) (void)0
#endif
