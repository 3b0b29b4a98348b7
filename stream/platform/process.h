// What a program asks of its process, the same on both systems: its arguments in UTF-8,
// whether an output is a terminal, its id, where settings and documents go, a memory hint.
// Implemented in system_posix.cpp and system_win32.cpp.
#pragma once
#include <cstddef>
#include <cstdio>
#include <filesystem>

namespace mocap::platform {

// Called first in main. Windows: standard output and error with LF line ends as on Linux
// (the same bytes on both systems, so scripts and tests read one format), the console in
// UTF-8, and argc/argv replaced by the wide command line in UTF-8 (the narrow argv is in
// the ANSI code page: a name outside it would be lost). Elsewhere: nothing to do.
void prepare_process(int& argc, char**& argv);

bool is_terminal(std::FILE* stream);
// Where the user's programs keep their settings: %APPDATA% on Windows; $XDG_CONFIG_HOME (an
// absolute path), else $HOME/.config elsewhere. Empty when none is set.
std::filesystem::path user_config_root();
// The user's home folder ("~"): %USERPROFILE% on Windows, else $HOME. Empty when unknown.
std::filesystem::path user_home();
// Where the user's own files go: the Documents folder on Windows, the home folder elsewhere.
std::filesystem::path user_documents();
unsigned long process_id();
// Asks for transparent huge pages on `bytes` of memory not yet touched (madvise on Linux;
// nothing where there is no such hint, as on Windows).
void advise_huge_pages(void* data, std::size_t bytes);

}  // namespace mocap::platform
