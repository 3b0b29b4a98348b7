// The interrupt flag (see interrupt.h).
#include "stream/platform/interrupt.h"

#include <csignal>

namespace mocap::platform {
namespace {

volatile std::sig_atomic_t g_interrupted = 0;
bool g_installed = false;

extern "C" void on_export_interrupt(int) {
  g_interrupted = 1;
}

}  // namespace

void catch_interrupts() {
  if (g_installed) return;
  g_installed = true;
  std::signal(SIGINT, on_export_interrupt);
  std::signal(SIGTERM, on_export_interrupt);
}

bool interrupted() {
  return g_interrupted != 0;
}

}  // namespace mocap::platform
