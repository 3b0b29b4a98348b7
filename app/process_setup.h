// What a program of app/ sets up first on Windows; nothing to do elsewhere. Standard output
// and error with LF line ends as on Linux (the same bytes on both systems, so scripts and
// tests read one format) and UTF-8 in the console.
#pragma once
#ifdef _WIN32
#include <fcntl.h>
#include <io.h>
#include <windows.h>

#include <cstdio>
#endif

namespace mocap::app {

inline void prepare_process() {
#ifdef _WIN32
  _setmode(_fileno(stdout), _O_BINARY);
  _setmode(_fileno(stderr), _O_BINARY);
  SetConsoleOutputCP(CP_UTF8);
#endif
}

}  // namespace mocap::app
