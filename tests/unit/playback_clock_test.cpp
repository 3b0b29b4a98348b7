// The playback clock: speed, looping, range clamping, stepping at the ends, seeking.
#include <doctest/doctest.h>

#include <cmath>
#include <initializer_list>
#include <limits>

#include "stream/model/playback_clock.h"

using mocap::PlaybackClock;

TEST_CASE("advance moves by real time times speed, and speed is clamped") {
  PlaybackClock clock(100, 0.01);  // 1 s clip
  CHECK_FALSE(clock.playing());
  clock.advance(0.5);
  CHECK(clock.frame() == 0);  // paused: nothing moves
  clock.play();
  clock.advance(0.105);
  CHECK(clock.frame() == 10);
  CHECK(clock.fraction() == doctest::Approx(0.5));
  CHECK(clock.time() == doctest::Approx(0.105));
  clock.set_speed(2.0);
  clock.advance(0.1);
  CHECK(clock.time() == doctest::Approx(0.305));
  clock.set_speed(100.0);
  CHECK(clock.speed() == doctest::Approx(4.0));
  clock.set_speed(0.0);
  CHECK(clock.speed() == doctest::Approx(0.1));
  clock.set_speed(-3.0);
  CHECK(clock.speed() == doctest::Approx(0.1));
  const double before = clock.time();
  clock.advance(-1.0);
  clock.advance(std::numeric_limits<double>::quiet_NaN());
  CHECK(clock.time() == doctest::Approx(before));
}

TEST_CASE("looping wraps around after holding the last frame - not looping stops there") {
  PlaybackClock clock(10, 0.1);
  clock.set_loop(true);
  clock.play();
  clock.advance(0.95);  // position 9.5: on the last frame, blending toward frame 0
  CHECK(clock.frame() == 9);
  CHECK(clock.next_frame() == 0);
  CHECK(clock.fraction() == doctest::Approx(0.5));
  clock.advance(0.1);  // 10.5 -> 0.5
  CHECK(clock.frame() == 0);
  CHECK(clock.fraction() == doctest::Approx(0.5));
  clock.advance(3.0);  // 30.5 -> 0.5 after three whole loops
  CHECK(clock.position() == doctest::Approx(0.5));
  CHECK(clock.playing());

  clock.set_loop(false);
  clock.seek_frame(5);
  clock.advance(10.0);
  CHECK(clock.frame() == 9);
  CHECK(clock.fraction() == doctest::Approx(0.0));
  CHECK(clock.next_frame() == 9);
  CHECK_FALSE(clock.playing());
  clock.play();  // play at the end starts over
  CHECK(clock.frame() == 0);
}

TEST_CASE("the in/out range bounds playback, seeking and stepping") {
  PlaybackClock clock(100, 0.01);
  clock.set_range(60, 20);  // given backwards: ordered
  CHECK(clock.in_frame() == 20);
  CHECK(clock.out_frame() == 60);
  CHECK(clock.frame() == 20);  // the position was clamped into the range
  clock.set_range(20, 1000);
  CHECK(clock.out_frame() == 99);
  clock.set_range(20, 60);
  clock.seek_frame(5);
  CHECK(clock.frame() == 20);
  clock.seek_time(10.0);
  CHECK(clock.frame() == 60);
  clock.seek_time(0.3);
  CHECK(clock.frame() == 30);
  CHECK(clock.fraction() < 1e-6);

  clock.set_loop(true);
  clock.play();
  clock.advance(0.41);  // 30 + 41 = 71 -> wraps in a 41-frame loop to 30
  CHECK(clock.frame() == 30);
  clock.clear_range();
  CHECK(clock.in_frame() == 0);
  CHECK(clock.out_frame() == 99);
}

TEST_CASE("stepping pauses, moves whole frames, and clamps or wraps at the ends") {
  PlaybackClock clock(10, 0.1);
  clock.play();
  clock.advance(0.25);
  clock.step(1);
  CHECK_FALSE(clock.playing());
  CHECK(clock.frame() == 3);
  CHECK(clock.fraction() == doctest::Approx(0.0));
  clock.set_loop(false);
  clock.step(-10);
  CHECK(clock.frame() == 0);
  clock.step(-1);
  CHECK(clock.frame() == 0);
  clock.seek_frame(9);
  clock.step(1);
  CHECK(clock.frame() == 9);
  clock.set_loop(true);
  clock.step(1);
  CHECK(clock.frame() == 0);
  clock.step(-1);
  CHECK(clock.frame() == 9);
}

TEST_CASE("seek_time lands exactly on frames - odd clips are safe") {
  PlaybackClock clock(1000, 1.0 / 60.0);
  for (std::size_t f : {0u, 1u, 7u, 59u, 60u, 333u, 999u}) {
    clock.seek_time(static_cast<double>(f) / 60.0);
    CHECK(clock.frame() == f);
  }
  PlaybackClock tpose(1, 0.0);  // a one-frame file with frame time 0
  CHECK(tpose.frame_time() > 0.0);
  tpose.play();
  tpose.advance(1.0);
  CHECK(tpose.frame() == 0);
  CHECK(tpose.next_frame() == 0);
  PlaybackClock empty;
  empty.play();
  empty.advance(1.0);
  empty.step(3);
  CHECK(empty.frame() == 0);
  CHECK_FALSE(empty.playing());
}
