// mocap-viewer entry point (placeholder until the command line lands).
#include <cstdio>
int main() {
  std::puts("mocap-viewer");
  return 0;
}
