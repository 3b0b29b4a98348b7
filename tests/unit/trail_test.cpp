// The trail ring: trimmed by age and capacity, restarted when time goes back, faded by age.
#include <doctest/doctest.h>

#include "stream/analysis/trail.h"

using mocap::Trail;

TEST_CASE("a trail keeps the last seconds of positions, oldest first") {
  Trail trail(1000, 0.5);
  CHECK(trail.empty());
  for (int i = 0; i <= 120; ++i) trail.push(i / 60.0, {float(i), 0, 0});
  // Points not older than 0.5 s before the newest (t = 2 s): 1.5 s .. 2 s, 31 points.
  CHECK(trail.size() == 31);
  CHECK(trail[0].time == doctest::Approx(1.5));
  CHECK(trail[0].position.x == 90.0f);
  CHECK(trail.newest().position.x == 120.0f);
  CHECK(trail.age_fraction(0) == doctest::Approx(0.0f));
  CHECK(trail.age_fraction(trail.size() - 1) == doctest::Approx(1.0f));
  CHECK(trail.age_fraction(15) == doctest::Approx(0.5f));
  trail.set_length(0.1);
  CHECK(trail.size() == 7);
  trail.set_length(-3);
  CHECK(trail.length() == 0.0);
  CHECK(trail.size() == 1);
}

TEST_CASE("the capacity bounds a trail however fast points come") {
  Trail trail(16, 10.0);
  for (int i = 0; i < 100; ++i) trail.push(i * 0.001, {0, float(i), 0});
  CHECK(trail.size() == 16);
  CHECK(trail.capacity() == 16);
  CHECK(trail[0].position.y == 84.0f);
  CHECK(trail.newest().position.y == 99.0f);
}

TEST_CASE("time going back (seek, loop wrap) starts a new trail") {
  Trail trail(64, 1.0);
  for (int i = 0; i < 10; ++i) trail.push(5.0 + i * 0.01, {1, 1, 1});
  trail.push(0.0, {2, 2, 2});
  CHECK(trail.size() == 1);
  CHECK(trail[0].position.x == 2.0f);
  trail.push(0.0, {3, 3, 3});  // the same time is fine (a paused clock)
  CHECK(trail.size() == 2);
  trail.clear();
  CHECK(trail.empty());
}
