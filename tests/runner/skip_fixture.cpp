// Test cases for the runner itself (not run as tests): each has a known verdict that
// tests/runner/check_verdicts.sh expects CTest to report. A skipped subcase comes last, as
// in the suites: a return leaves the subcases after it undiscovered.
#include <doctest/doctest.h>

TEST_CASE("fixture: a failing subcase beside a skipped one") {
  SUBCASE("failing") {
    CHECK(1 + 1 == 3);
  }
  SUBCASE("skipped") {
    MESSAGE("SKIPPED: the fixture's skipped part");
    return;
  }
}

TEST_CASE("fixture: only a skip") {
  MESSAGE("SKIPPED: the fixture's only part cannot run");
}

TEST_CASE("fixture: a skip beside a passing check") {
  SUBCASE("passing") {
    CHECK(1 + 1 == 2);
  }
  SUBCASE("skipped") {
    MESSAGE("SKIPPED: the fixture's optional part");
    return;
  }
}

TEST_CASE("fixture: a failing check after a skip message") {
  MESSAGE("SKIPPED: said, then checked anyway");
  CHECK(false);
}

TEST_CASE("fixture: an exception beside a skip") {
  MESSAGE("SKIPPED: said, then threw");
  throw 42;
}
