// Progress bar drawing (see progress_bar.h).
#include "app/export/progress_bar.h"

#include <algorithm>
#include <cstdlib>

#include "stream/platform/process.h"

namespace mocap::app {

ProgressBar::ProgressBar(std::string label, long long total, std::FILE* out)
    : label_(std::move(label)),
      total_(std::max(total, 1LL)),
      out_(out),
      terminal_(platform::is_terminal(out)),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {
  if (const char* steps = std::getenv("MOCAP_PROGRESS_STEPS"))
    steps_ = std::clamp(std::atoi(steps), 1, 1000);
}

double ProgressBar::elapsed_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

double ProgressBar::frames_per_s() const {
  const double s = elapsed_s();
  return s > 0 ? static_cast<double>(done_) / s : 0.0;
}

void ProgressBar::update(long long done) {
  done_ = std::min(done, total_);
  const auto now = std::chrono::steady_clock::now();
  if (terminal_) {
    if (now - last_draw_ < std::chrono::milliseconds(100) && done_ < total_) return;
    last_draw_ = now;
    draw();
    return;
  }
  const int step = static_cast<int>(done_ * steps_ / total_);
  if (step == last_step_) return;
  last_step_ = step;
  draw();
}

void ProgressBar::draw() {
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(done_ * kWidth / total_);
  const double rate = frames_per_s();
  const double left = rate > 0 ? static_cast<double>(total_ - done_) / rate : 0.0;
  std::fprintf(out_, "%s%s [%.*s%*s] %lld/%lld frames  %.1f frames/s  %.1f s left%s",
               terminal_ ? "\r" : "", label_.c_str(), filled, "##############################",
               kWidth - filled, "", done_, total_, rate, left, terminal_ ? "\x1b[K" : "\n");
  std::fflush(out_);
}

void ProgressBar::finish() {
  if (terminal_) {
    draw();
    std::fputc('\n', out_);
  } else if (last_step_ != static_cast<int>(done_ * steps_ / total_)) {
    draw();
  }
  std::fflush(out_);
}

}  // namespace mocap::app
