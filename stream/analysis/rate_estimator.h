// A live stream's frame time, measured from arrival times over the whole take: the slope of
// arrival time against frame number (least squares, pooled over the stretches between
// pauses), so frames that arrive in bursts (Wi-Fi, Nagle, a relay) or with jitter give the
// sender's own rate, and a pause does not count as frames. Also says whether the rate
// changed during the take, and whether it could be measured at all.
#pragma once
#include <cstdint>

namespace mocap {

class RateEstimator {
 public:
  // One frame that arrived at `t_ns` (steady clock). `frame_number`: the sender's frame
  // index when it sends one, else the count of frames so far; a jump back or a gap of
  // seconds starts a new stretch.
  void add(std::int64_t t_ns, std::uint64_t frame_number);
  void clear() { *this = RateEstimator(); }

  // Seconds a frame; 0 while it cannot be measured (see measured()).
  double frame_time() const;
  // Enough frames over enough time for frame_time() to mean the sender's rate: at least
  // kMinFrames frames spread over at least kMinSeconds (frames that all arrived in one
  // burst are not).
  bool measured() const;
  // The slowest and fastest rate (frames a second) of the blocks of about kBlockSeconds the
  // take was cut into; 0 when no block was complete. A take whose rate changed has them
  // further apart than kChangeRatio.
  double slowest_hz() const { return slowest_hz_; }
  double fastest_hz() const { return fastest_hz_; }
  bool rate_changed() const {
    return slowest_hz_ > 0.0 && fastest_hz_ > slowest_hz_ * kChangeRatio;
  }

  static constexpr int kMinFrames = 16;
  static constexpr double kMinSeconds = 0.1;
  static constexpr double kBlockSeconds = 2.0;
  static constexpr double kChangeRatio = 1.03;

 private:
  // Least-squares sums of one stretch, relative to its first frame (x: frames, y: seconds).
  struct Fit {
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    std::int64_t t0 = 0;
    std::uint64_t f0 = 0;
    void add(double x, double y) {
      n += 1;
      sx += x;
      sy += y;
      sxx += x * x;
      sxy += x * y;
    }
    double cxx() const { return n > 1 ? sxx - sx * sx / n : 0.0; }
    double cxy() const { return n > 1 ? sxy - sx * sy / n : 0.0; }
  };
  void close_stretch();
  void close_block();

  Fit stretch_, block_;
  double closed_cxx_ = 0, closed_cxy_ = 0;  // the stretches before this one
  double seconds_ = 0;                      // arrival time covered by the stretches
  std::int64_t frames_ = 0;
  std::int64_t last_t_ns_ = 0;
  std::uint64_t last_frame_ = 0;
  double slowest_hz_ = 0, fastest_hz_ = 0;
};

}  // namespace mocap
