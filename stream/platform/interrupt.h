// Ctrl+C (SIGINT), SIGTERM and, on Windows, closing the console during a long one-shot
// command, the one handler of mocap-viewer: it only sets a flag. An export loop sees it,
// deletes its part file and exits 130, so no half-written output is left; a headless record
// stops and closes its takes.
#pragma once

namespace mocap::platform {

// Installs the handler (once; later calls do nothing).
void catch_interrupts();
bool interrupted();

}  // namespace mocap::platform
