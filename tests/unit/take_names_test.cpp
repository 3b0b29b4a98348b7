// The window's default take names: a new timestamped name per take in the takes folder,
// never one that is taken (by the take itself or by any file of its recording), and the
// takes folder's "~" expanded. Real files in a scratch folder.
#include <doctest/doctest.h>

#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>

#include "app/cli/settings.h"
#include "stream/net/recorder.h"
#include "test_support.h"

using namespace mocap;
namespace fs = std::filesystem;

namespace {
void touch(const fs::path& p) {
  std::ofstream(p) << "x";
}
std::string stamp(std::time_t t) {
  std::tm local{};
#ifdef _WIN32
  localtime_s(&local, &t);
#else
  localtime_r(&t, &local);
#endif
  char text[40];
  std::strftime(text, sizeof text, "take-%Y-%m-%d_%H-%M-%S", &local);
  return text;
}
}  // namespace

TEST_CASE("new_take_path: the local time, then -2, -3 ... while any file of that take exists") {
  const fs::path dir = test::output_dir() / "take_names";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::time_t now = 1797446400;  // a fixed instant: the name does not depend on the run
  const std::string s = stamp(now);
  const fs::path first = dir / (s + ".bvh");
  CHECK(new_take_path(dir.string(), now) == first.string());
  CHECK(!fs::exists(first));  // naming creates nothing

  touch(first);  // the first take is there: the second gets -2
  CHECK(new_take_path(dir.string(), now) == (dir / (s + "-2.bvh")).string());
  // -2's avatar 1 take (or a part) alone is enough to make -2 taken.
  touch(dir / (s + "-2.avatar1.bvh"));
  CHECK(new_take_path(dir.string(), now) == (dir / (s + "-3.bvh")).string());
  touch(dir / (s + "-3.part2.bvh"));
  CHECK(new_take_path(dir.string(), now) == (dir / (s + "-4.bvh")).string());
  // A later second is a new name again; an unrelated file with a common prefix is no take.
  touch(dir / (stamp(now + 1) + "-notes.txt"));
  CHECK(new_take_path(dir.string(), now + 1) == (dir / (stamp(now + 1) + ".bvh")).string());
  // The name always agrees with what the recorder would accept (no overwrite).
  RecordRequest r;
  r.path = new_take_path(dir.string(), now);
  CHECK(Recorder::refusal(r).empty());
  r.path = first.string();
  CHECK(!Recorder::refusal(r).empty());
}

TEST_CASE("a take whose .avatar1 or .part2 file exists is refused before anything is created") {
  const fs::path dir = test::output_dir() / "take_refusals";
  fs::remove_all(dir);
  fs::create_directories(dir);
  RecordRequest r;
  r.path = (dir / "session.bvh").string();
  CHECK(Recorder::refusal(r).empty());
  for (const char* other : {"session.avatar1.bvh", "session.part2.bvh", "session.avatar3.part2.bvh"}) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    touch(dir / other);
    const std::string why = Recorder::refusal(r);
    INFO(other << ": " << why);
    CHECK(why.find((dir / other).string() + " exists") != std::string::npos);
    CHECK(why.find(r.path) != std::string::npos);
    Recorder rec;
    CHECK_FALSE(rec.start(r));
    CHECK(rec.error() == why);
    // Nothing was created: only the file that was there.
    CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);
    r.overwrite = true;
    CHECK(Recorder::refusal(r).empty());
    r.overwrite = false;
  }
  // Names that only look alike are no file of the take.
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* other : {"session.avatar.bvh", "session.part2x.bvh", "session.notes.bvh",
                            "session-2.bvh", "session.avatar1.txt"})
    touch(dir / other);
  CHECK(Recorder::refusal(r).empty());
}

TEST_CASE("typed_take_path: a bare name goes into the takes folder, a path where it says") {
  const std::string folder = (fs::path("home") / "mocap-takes").string();
  CHECK(typed_take_path("hero", folder) == (fs::path(folder) / "hero.bvh").string());
  CHECK(typed_take_path("hero.bvh", folder) == (fs::path(folder) / "hero.bvh").string());
  CHECK(typed_take_path((fs::path("elsewhere") / "hero.bvh").string(), folder) ==
        (fs::path("elsewhere") / "hero.bvh").string());
  const std::string absolute = (test::output_dir() / "x" / "hero").string();
  CHECK(typed_take_path(absolute, folder) == absolute + ".bvh");
  CHECK(typed_take_path("hero", "") == "hero.bvh");
}

TEST_CASE("expand_home: a leading ~ is the home folder, anything else is kept") {
  const char* home = std::getenv("HOME");
  if (!home || !home[0]) {
    MESSAGE("SKIPPED: no HOME");
    return;
  }
  CHECK(expand_home("~/mocap-takes") == fs::path(home) / "mocap-takes");
  CHECK(expand_home("~") == fs::path(home));
  CHECK(expand_home("~other/x") == fs::path("~other/x"));
  CHECK(expand_home("takes") == fs::path("takes"));
  CHECK(expand_home("/data/takes") == fs::path("/data/takes"));
}
