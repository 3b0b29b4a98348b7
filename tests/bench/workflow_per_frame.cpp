// Per-frame cost of the everyday-workflow pieces the render loop calls (interpolation,
// sensor health, angle history, trail, playback clock), against plain FK of the same
// frame as the same-run baseline, and the heap allocations each makes in steady state
// (counted by replacing operator new in this program only; the target is 0).
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <vector>

#include "stream/analysis/angle_history.h"
#include "stream/analysis/sensor_health.h"
#include "stream/analysis/trail.h"
#include "stream/model/demo_clip.h"
#include "stream/model/interpolation.h"
#include "stream/model/playback_clock.h"
#include "stream/model/pose.h"
#include "support/allocation_counter.h"

namespace {
template <class F>
void measure(const char* name, std::size_t iterations, double baseline_ns, F&& f,
             double* out_ns = nullptr) {
  for (std::size_t i = 0; i < 100; ++i) f(i);  // warm up, reach steady state
  const std::uint64_t before = mocap::test::allocations();
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < iterations; ++i) f(i);
  const auto t1 = std::chrono::steady_clock::now();
  const double ns = std::chrono::duration<double, std::nano>(t1 - t0).count() / iterations;
  const auto allocations = static_cast<std::size_t>(mocap::test::allocations() - before);
  if (baseline_ns > 0)
    std::printf("%-34s %10.0f ns/call  %5.2fx FK   allocations: %zu\n", name, ns, ns / baseline_ns,
                allocations);
  else
    std::printf("%-34s %10.0f ns/call  (baseline)  allocations: %zu\n", name, ns, allocations);
  if (out_ns) *out_ns = ns;
}
}  // namespace

int main() {
  using namespace mocap;
  const Clip clip = make_demo_clip(8.0, 60.0);
  const Skeleton& s = clip.skeleton;
  const std::size_t n = clip.frame_count;
  Pose pose(s);
  std::vector<float> scratch(s.values_per_frame);
  std::printf("demo clip: %zu frames, %zu values a frame, %zu joints\n", n, s.values_per_frame,
              s.joints.size());

  double fk = 0;
  measure(
      "evaluate_pose (FK, 59 joints)", 20000, 0,
      [&](std::size_t i) { evaluate_pose(s, clip.frame(i % n), pose); }, &fk);
  measure("interpolate_pose nearest", 20000, fk, [&](std::size_t i) {
    interpolate_pose(s, clip.frame(i % n), clip.frame((i + 1) % n), 0.3f,
                     InterpolationMode::Nearest, false, scratch, pose);
  });
  measure("interpolate_pose linear (slerp)", 20000, fk, [&](std::size_t i) {
    interpolate_pose(s, clip.frame(i % n), clip.frame((i + 1) % n), 0.3f, InterpolationMode::Linear,
                     true, scratch, pose);
  });
  SensorHealth health(kDemoLayout);
  measure("SensorHealth::feed", 20000, fk,
          [&](std::size_t i) { health.feed(clip.frame(i % n), static_cast<double>(i) / 60.0); });
  AngleHistory history(4096, 10.0);
  measure("AngleHistory::push", 200000, fk, [&](std::size_t i) {
    history.push(static_cast<double>(i) / 60.0, {float(i % 360), 0.0f, 1.0f});
  });
  Trail trail(1024, 2.0);
  measure("Trail::push", 200000, fk, [&](std::size_t i) {
    trail.push(static_cast<double>(i) / 60.0, pose.joint_position(16));
  });
  PlaybackClock clock(n, clip.frame_time);
  clock.play();
  measure("PlaybackClock::advance", 200000, fk, [&](std::size_t) { clock.advance(1.0 / 144.0); });
  return 0;
}
