// A one-line progress bar on stderr for long headless exports: frames done of the total,
// frames per second and the time left. On a terminal it redraws in place (at most 10 times a
// second); into a file or pipe it writes a line at every tenth of the way (every 1/N with
// MOCAP_PROGRESS_STEPS=N, as the window's File > Export asks of its export child).
#pragma once
#include <chrono>
#include <cstdio>
#include <string>

namespace mocap::app {

class ProgressBar {
 public:
  ProgressBar(std::string label, long long total, std::FILE* out = stderr);
  void update(long long done);
  // The last state and a newline (also after an interruption).
  void finish();
  double elapsed_s() const;
  double frames_per_s() const;

 private:
  void draw();

  std::string label_;
  long long total_, done_ = 0;
  std::FILE* out_;
  bool terminal_;
  int steps_ = 10;  // lines into a file or pipe
  int last_step_ = -1;
  std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace mocap::app
