// The programs' exit codes, one table: main() returns them, --help and the man page print
// them, and the tests read them back through --print-exit-codes instead of typing numbers.
#pragma once
#include <string>
#include <string_view>

namespace mocap::app {

inline constexpr int kExitDone = 0;
inline constexpr int kExitFailed = 1;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitInterrupted = 130;  // 128 + SIGINT, as a shell reports Ctrl+C

struct ExitCode {
  int code;
  std::string_view name;     // one word, as --print-exit-codes prints it
  std::string_view meaning;  // for --help and the man page
};

inline constexpr ExitCode kExitCodes[] = {
    {kExitDone, "done", "done"},
    {kExitFailed, "failed", "failed: a file, the connection, a recording or an export"},
    {kExitUsage, "usage",
     "bad usage: an unknown option, a bad or missing value, options that exclude each other"},
    {kExitInterrupted, "interrupted", "interrupted (Ctrl+C); an export then leaves no file"},
};

// The EXIT STATUS section of --help (a CLI11 footer). A program that takes Ctrl+C as its
// normal end (the sender emulator) leaves out `interrupted`.
inline std::string exit_status_help(bool interruptible = true) {
  std::string text = "EXIT STATUS:\n";
  for (const ExitCode& e : kExitCodes) {
    if (!interruptible && e.code == kExitInterrupted) continue;
    const std::string code = std::to_string(e.code);
    text += "  " + code + std::string(code.size() < 5 ? 5 - code.size() : 1, ' ');
    text += std::string(e.meaning) + "\n";
  }
  return text;
}

// What --print-exit-codes prints: "CODE NAME", one a line.
inline std::string exit_codes_list() {
  std::string text;
  for (const ExitCode& e : kExitCodes)
    text += std::to_string(e.code) + " " + std::string(e.name) + "\n";
  return text;
}

}  // namespace mocap::app
