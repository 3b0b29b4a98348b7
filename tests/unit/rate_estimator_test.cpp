// RateEstimator on arrival times made here: steady rates, bursts, jitter, pauses, lost
// frames, one single burst (not measured) and a rate that changes mid-take.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include "stream/analysis/rate_estimator.h"

using namespace mocap;

namespace {

constexpr std::int64_t kStart = 1'000'000'000;  // an arbitrary steady-clock origin

std::int64_t ns(double seconds) {
  return kStart + static_cast<std::int64_t>(std::llround(seconds * 1e9));
}

// `frames` frames sent at `hz`, delivered `burst` at a time (each burst at its last frame's
// send time, as a reader sees frames that came in one read), plus up to `jitter_s` of
// delivery delay per burst.
RateEstimator feed(double hz, int frames, int burst = 1, double jitter_s = 0.0,
                   std::uint32_t seed = 1) {
  RateEstimator r;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> noise(0.0, jitter_s);
  double t = 0.0;
  for (int first = 0; first < frames; first += burst) {
    const int last = std::min(first + burst, frames) - 1;
    // A stream arrives in order: a frame delayed holds up the ones behind it.
    t = std::max(t, last / hz + (jitter_s > 0 ? noise(rng) : 0.0));
    for (int i = first; i <= last; ++i) r.add(ns(t), static_cast<std::uint64_t>(i + 1));
  }
  return r;
}

double error_of(const RateEstimator& r, double hz) {
  return std::fabs(r.frame_time() * hz - 1.0);
}

}  // namespace

TEST_CASE("rate estimator: steady rates are measured exactly") {
  for (double hz : {24.0, 60.0, 90.0, 96.0, 100.0, 120.0, 240.0}) {
    const RateEstimator r = feed(hz, static_cast<int>(hz * 3));
    INFO("rate " << hz);
    REQUIRE(r.measured());
    CHECK(error_of(r, hz) < 1e-9);
    CHECK_FALSE(r.rate_changed());
  }
}

TEST_CASE("rate estimator: 120 Hz in bursts of 3 or 5 is 120 Hz within 0.5 %") {
  for (int burst : {2, 3, 5, 8}) {
    for (double seconds : {2.0, 10.0}) {
      const RateEstimator r = feed(120.0, static_cast<int>(120 * seconds), burst);
      INFO("bursts of " << burst << " over " << seconds << " s: " << 1.0 / r.frame_time() << " Hz");
      REQUIRE(r.measured());
      CHECK(error_of(r, 120.0) < 0.005);
    }
  }
}

TEST_CASE("rate estimator: delivery jitter of up to 20 ms stays within 0.5 %") {
  for (std::uint32_t seed = 1; seed <= 20; ++seed) {
    const RateEstimator r = feed(120.0, 240, 1, 0.020, seed);
    INFO("seed " << seed << ": " << 1.0 / r.frame_time() << " Hz");
    CHECK(error_of(r, 120.0) < 0.005);
    CHECK_FALSE(r.rate_changed());
  }
}

TEST_CASE("rate estimator: a pause of seconds is no slower rate") {
  RateEstimator r;
  for (int i = 0; i < 240; ++i) r.add(ns(i / 100.0), static_cast<std::uint64_t>(i + 1));
  // The sender stops for 3 s and goes on (its counter too).
  for (int i = 240; i < 480; ++i) r.add(ns(3.0 + i / 100.0), static_cast<std::uint64_t>(i + 1));
  CHECK(error_of(r, 100.0) < 1e-9);
}

TEST_CASE("rate estimator: lost frames counted by the sender's index are no slower rate") {
  RateEstimator r;
  for (int i = 0; i < 600; ++i) {
    if (i % 7 == 3) continue;  // lost on the way
    r.add(ns(i / 120.0), static_cast<std::uint64_t>(i));
  }
  CHECK(error_of(r, 120.0) < 1e-9);
}

TEST_CASE("rate estimator: every frame in one burst is not measured") {
  RateEstimator r;
  for (int i = 0; i < 200; ++i) r.add(ns(0.5), static_cast<std::uint64_t>(i + 1));
  CHECK_FALSE(r.measured());
  CHECK(r.frame_time() == 0.0);
  // Too few frames is not measured either, however spread.
  RateEstimator few = feed(120.0, RateEstimator::kMinFrames - 1);
  CHECK_FALSE(few.measured());
  // A take shorter than kMinSeconds of arrivals is not.
  RateEstimator quick = feed(2000.0, 150);
  CHECK_FALSE(quick.measured());
  CHECK(feed(1000.0, 200).measured());
}

TEST_CASE("rate estimator: a rate that changes mid-take is said") {
  RateEstimator r;
  std::uint64_t frame = 0;
  double t = 0.0;
  for (int i = 0; i < 6 * 60; ++i, t += 1.0 / 60.0) r.add(ns(t), ++frame);
  for (int i = 0; i < 6 * 120; ++i, t += 1.0 / 120.0) r.add(ns(t), ++frame);
  REQUIRE(r.rate_changed());
  CHECK(std::fabs(r.slowest_hz() - 60.0) < 0.6);
  CHECK(std::fabs(r.fastest_hz() - 120.0) < 1.2);
  // 120 Hz throughout is no change, bursts and all.
  CHECK_FALSE(feed(120.0, 1200, 5).rate_changed());
  CHECK(feed(120.0, 1200, 5).slowest_hz() > 119.0);
}
