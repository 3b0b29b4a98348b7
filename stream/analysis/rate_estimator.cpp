// RateEstimator: pooled least squares over the stretches between pauses (see the header).
#include "stream/analysis/rate_estimator.h"

#include <algorithm>

namespace mocap {

namespace {
// A gap this long is a pause (sender stopped, link down), not a slow frame: the stretch
// ends there so the pause is not read as a lower rate. Bursts are tens of ms apart.
constexpr double kPauseSeconds = 0.25;
// The sender's frame index jumped this far ahead: a restart, not lost frames.
constexpr std::uint64_t kMaxFrameJump = 100000;
}  // namespace

void RateEstimator::close_stretch() {
  closed_cxx_ += stretch_.cxx();
  closed_cxy_ += stretch_.cxy();
  seconds_ += static_cast<double>(last_t_ns_ - stretch_.t0) * 1e-9;
  stretch_ = Fit{};
  block_ = Fit{};  // a block across a pause would read the pause as a slower rate
}

void RateEstimator::close_block() {
  const double cxx = block_.cxx(), cxy = block_.cxy();
  block_ = Fit{};
  if (!(cxx > 0.0) || !(cxy > 0.0)) return;
  const double hz = cxx / cxy;
  slowest_hz_ = slowest_hz_ > 0.0 ? std::min(slowest_hz_, hz) : hz;
  fastest_hz_ = std::max(fastest_hz_, hz);
}

void RateEstimator::add(std::int64_t t_ns, std::uint64_t frame_number) {
  if (frames_ > 0) {
    const double gap = static_cast<double>(t_ns - last_t_ns_) * 1e-9;
    if (gap > kPauseSeconds || frame_number <= last_frame_ ||
        frame_number - last_frame_ > kMaxFrameJump)
      close_stretch();
  }
  if (stretch_.n == 0) {
    stretch_.t0 = t_ns;
    stretch_.f0 = frame_number;
  }
  stretch_.add(static_cast<double>(frame_number - stretch_.f0),
               static_cast<double>(t_ns - stretch_.t0) * 1e-9);
  if (block_.n == 0) {
    block_.t0 = t_ns;
    block_.f0 = frame_number;
  }
  const double block_y = static_cast<double>(t_ns - block_.t0) * 1e-9;
  block_.add(static_cast<double>(frame_number - block_.f0), block_y);
  ++frames_;
  last_t_ns_ = t_ns;
  last_frame_ = frame_number;
  if (block_y >= kBlockSeconds && block_.n >= kMinFrames) close_block();
}

bool RateEstimator::measured() const {
  const double seconds =
      seconds_ + (stretch_.n > 0 ? static_cast<double>(last_t_ns_ - stretch_.t0) * 1e-9 : 0.0);
  return frames_ >= kMinFrames && seconds >= kMinSeconds && closed_cxx_ + stretch_.cxx() > 0.0 &&
         closed_cxy_ + stretch_.cxy() > 0.0;
}

double RateEstimator::frame_time() const {
  if (!measured()) return 0.0;
  return (closed_cxy_ + stretch_.cxy()) / (closed_cxx_ + stretch_.cxx());
}

}  // namespace mocap
