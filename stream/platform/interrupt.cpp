// The interrupt flag (see interrupt.h): SIGINT and SIGTERM; on Windows the console's Ctrl+C,
// Ctrl+Break and close, which the C runtime's signal() does not all deliver.
#include "stream/platform/interrupt.h"

#include <csignal>

#ifdef _WIN32
#ifndef WIN32_LEAN_AND_MEAN
#define WIN32_LEAN_AND_MEAN
#endif
#include <windows.h>
#endif

namespace mocap::platform {
namespace {

volatile std::sig_atomic_t g_interrupted = 0;
bool g_installed = false;

extern "C" void on_export_interrupt(int) {
  g_interrupted = 1;
}

#ifdef _WIN32
// Runs on a thread of its own. Windows ends the process when this returns from a close,
// log-off or shut-down event, so it waits there while the main thread closes its takes
// (the process exits under it; Windows allows about 5 s).
BOOL WINAPI on_console_event(DWORD event) {
  g_interrupted = 1;
  if (event == CTRL_CLOSE_EVENT || event == CTRL_LOGOFF_EVENT || event == CTRL_SHUTDOWN_EVENT)
    ::Sleep(4500);
  return TRUE;
}
#endif

}  // namespace

void catch_interrupts() {
  if (g_installed) return;
  g_installed = true;
  std::signal(SIGINT, on_export_interrupt);
  std::signal(SIGTERM, on_export_interrupt);
#ifdef _WIN32
  ::SetConsoleCtrlHandler(on_console_event, TRUE);
#endif
}

bool interrupted() {
  return g_interrupted != 0;
}

}  // namespace mocap::platform
