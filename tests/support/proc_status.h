// The one reader of /proc/self/status for the tests: resident set (VmRSS) and its peak
// (VmHWM), in kB.
#pragma once
#include <cstdlib>
#include <fstream>
#include <string>

namespace mocap::test {

// The value of a "Key:   123 kB" line ("VmRSS:", "VmHWM:"); -1 when absent.
inline long proc_status_kb(const char* key) {
  std::ifstream in("/proc/self/status");
  const std::string wanted(key);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(wanted, 0) == 0) return std::strtol(line.c_str() + wanted.size(), nullptr, 10);
  return -1;
}
inline long vm_rss_kb() {
  return proc_status_kb("VmRSS:");
}

}  // namespace mocap::test
