// A program's options as documentation: its man page (roff, man(7)) and its bash
// completion script, both written from the same list the command line is built from, so
// neither can drift from --help. The build runs `PROGRAM --print-man-page` and
// `PROGRAM --print-bash-completion` (the only argument; not in --help) and installs what
// they print.
#pragma once
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace CLI {
class App;
class Error;
}  // namespace CLI

namespace mocap::app {

struct DocOption {
  std::vector<std::string> flags;  // "--loop", "--no-loop", "-p"; empty for a positional
  std::string positional;          // the positional's name ("file")
  std::string value_name;          // "N", "HOST:PORT"; empty for a flag
  std::string help;
  std::vector<std::string> choices;  // the words a value may be (completed as such)
  bool takes_path = false;           // the value is a file name (completed as one)
  std::string range;                 // "0.1..4" for a number with bounds
};

struct CommandDoc {
  std::string program;      // "mocap-viewer"
  std::string summary;      // one line for NAME
  std::string synopsis;     // "[OPTIONS] [FILE.bvh]"
  std::string description;  // paragraphs separated by blank lines
  std::vector<DocOption> options;
  std::vector<std::pair<std::string, std::string>> examples;  // command, what it does
  std::string files;                                          // the FILES section, empty for none
  bool interruptible = true;  // Ctrl+C exits `interrupted` (else it is the normal end)
};

std::string man_page(const CommandDoc& doc, std::string_view version);
std::string bash_completion(const CommandDoc& doc);

// The options of a CLI11 command line (hidden ones left out), in declaration order: value
// names and choices from the option's type and IsMember check, paths guessed from the help
// ("OUT.png", "FILE", "PATH").
std::vector<DocOption> doc_options_of(const CLI::App& cli);

// True when a help text or value name speaks of a file ("OUT.png", "FILE", "PATH", ".bvh").
bool mentions_path(std::string_view help, std::string_view value);

// When the only argument is --print-man-page, --print-bash-completion or --print-exit-codes
// (app/cli/exit_codes.h): prints it, true.
bool print_docs_if_asked(int argc, char** argv, const CommandDoc& doc);

// A failed cli.parse(): prints --help, or CLI11's one-line message, and returns the exit
// code (0 for --help, bad usage otherwise; CLI11's own codes are not the programs').
int parse_error_exit(const CLI::App& cli, const CLI::Error& e);

// The two programs' pages (app/cli/viewer_docs.cpp, app/cli/program_docs.cpp).
CommandDoc viewer_command_doc(const CLI::App& cli);
CommandDoc sim_command_doc(const CLI::App& cli);

}  // namespace mocap::app
