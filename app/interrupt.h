// Ctrl+C (SIGINT) and SIGTERM during a long export: the handler only sets a flag, the export
// loop sees it, deletes its part file and exits 130, so no half-written output is left.
#pragma once

namespace mocap::app {

// Installs the handler (once; later calls do nothing).
void catch_interrupts();
bool interrupted();

}  // namespace mocap::app
