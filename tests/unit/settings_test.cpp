// settings.ini (the persisted rows of the options table): round trip through the file,
// tolerance of corrupt files, the command line winning, recent files, the config directory,
// atomic save.
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <string>

#include "app/cli/settings.h"
#include "test_support.h"

using namespace mocap;
using app::ViewerOptions;
namespace fs = std::filesystem;

namespace {
fs::path fresh_dir(const std::string& name) {
  const fs::path dir = mocap::test::output_dir() / "settings" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}
void write_text(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}
// Every persisted row, as the file would hold it.
std::string persisted(const ViewerOptions& o) {
  return settings_text(o);
}
}  // namespace

TEST_CASE("every setting survives a save and a load") {
  const fs::path path = fresh_dir("roundtrip") / "sub" / "settings.ini";  // directory created
  ViewerOptions s;
  s.host = "192.168.1.20";
  s.port = 7002;
  s.protocol = Transport::Udp;
  s.view.order = EulerOrder::ZXY;
  s.view.variant = NeuronVariant::AxisStudio;
  s.view.overlay = viewer::OverlayMode::Sensor;
  s.view.overlay_body = false;  // "hands"
  s.view.units = viewer::Units::Metres;
  s.panels = "connection,bones,curves";
  s.speed = 0.25;
  s.loop = false;
  s.interp = InterpolationMode::Nearest;
  app::add_recent_file(s.view.recent_files, "/data/a.bvh");
  app::add_recent_file(s.view.recent_files, "/data/with = sign and spaces.bvh");
  std::string error;
  REQUIRE(save_settings(s, path, &error));
  CHECK(error.empty());
  ViewerOptions loaded;
  const SettingsLoad load = load_settings(path, loaded);
  CHECK(load.found);
  CHECK(load.warnings.empty());
  CHECK(persisted(loaded) == persisted(s));
  CHECK(loaded.view.order == EulerOrder::ZXY);
  CHECK(loaded.view.overlay_hands);
  CHECK_FALSE(loaded.view.overlay_body);
  CHECK(loaded.speed == 0.25);
  CHECK(loaded.protocol == Transport::Udp);
  CHECK(loaded.view.recent_files[0] == "/data/with = sign and spaces.bvh");
  // No temporary file is left beside it.
  int files = 0;
  for (const auto& e : fs::directory_iterator(path.parent_path())) files += e.is_regular_file();
  CHECK(files == 1);
  // Saving again replaces the file.
  s.port = 9000;
  REQUIRE(save_settings(s, path));
  ViewerOptions again;
  load_settings(path, again);
  CHECK(again.port == 9000);
}

TEST_CASE("the command line wins over the file - the file's value is still checked") {
  const fs::path path = fresh_dir("given") / "settings.ini";
  write_text(path, "units = m\nplayback_speed = 0.5\noverlay = bogus\n");
  ViewerOptions o;
  o.given = {"units", "overlay"};
  const SettingsLoad load = load_settings(path, o);
  CHECK(o.view.units == viewer::Units::Centimetres);  // given: the default stays
  CHECK(o.speed == 0.5);
  REQUIRE(load.warnings.size() == 1);
  CHECK(load.warnings[0].find("settings.ini:3: overlay must be sensor|id|name|none") == 0);
}

TEST_CASE("a missing file gives defaults without a warning") {
  ViewerOptions o;
  const SettingsLoad loaded = load_settings(fresh_dir("missing") / "settings.ini", o);
  CHECK_FALSE(loaded.found);
  CHECK(loaded.warnings.empty());
  CHECK(persisted(o) == persisted(ViewerOptions{}));
}

TEST_CASE("a corrupt file keeps the defaults for what is bad and warns per line") {
  const fs::path path = fresh_dir("corrupt") / "settings.ini";
  write_text(path,
             "# comment\n"
             "host = example.org\n"
             "port = 99999\n"               // 3: out of range
             "this line has no equals\n"    // 4
             "protocol = carrier-pigeon\n"  // 5
             "rotation_order = yxz\n"
             "future_key = 1\n"         // 7: unknown
             "playback_speed = fast\n"  // 8
             "loop = false\r\n"         // CRLF is fine
             "recent.0 = /b.bvh\n"
             "recent.3 = /a.bvh\n"
             "recent.1 = /b.bvh\n"      // duplicate: dropped
             "recent.99 = /c.bvh\n"     // 13: beyond the maximum
             "\xff\xfe garbage \x01\n"  // 14: binary junk
             "units =\n");              // 15: empty value
  ViewerOptions s;
  const SettingsLoad loaded = load_settings(path, s);
  CHECK(loaded.found);
  CHECK(s.host == "example.org");
  CHECK(s.port == 7001);
  CHECK(s.protocol == Transport::Tcp);
  CHECK(s.view.order == EulerOrder::YXZ);
  CHECK(s.speed == 1.0);
  CHECK(s.loop == false);
  CHECK(s.view.units == viewer::Units::Centimetres);
  REQUIRE(s.view.recent_files.size() == 2);
  CHECK(s.view.recent_files[0] == "/b.bvh");
  CHECK(s.view.recent_files[1] == "/a.bvh");
  REQUIRE(loaded.warnings.size() == 8);
  CHECK(loaded.warnings[0].find("settings.ini:3: port must be 1..65535") == 0);
  CHECK(loaded.warnings[1].find("settings.ini:4:") == 0);
  CHECK(loaded.warnings[2].find("settings.ini:5: protocol must be tcp or udp") == 0);
  CHECK(loaded.warnings[3].find("settings.ini:7: unknown key") == 0);
  CHECK(loaded.warnings[4].find("settings.ini:8: playback_speed must be 0.1..4") == 0);
  CHECK(loaded.warnings[5].find("settings.ini:13:") == 0);
  CHECK(loaded.warnings[6].find("settings.ini:14:") == 0);
  CHECK(loaded.warnings[7].find("settings.ini:15: units must be cm or m") == 0);
}

TEST_CASE("an empty or binary file, or a directory in its place, still loads defaults") {
  const fs::path dir = fresh_dir("odd");
  write_text(dir / "empty.ini", "");
  const std::string defaults = persisted(ViewerOptions{});
  ViewerOptions a, b, c;
  load_settings(dir / "empty.ini", a);
  CHECK(persisted(a) == defaults);
  std::string junk(4096, '\0');
  for (std::size_t i = 0; i < junk.size(); ++i) junk[i] = static_cast<char>(i * 37 % 256);
  write_text(dir / "junk.ini", junk);
  const SettingsLoad loaded = load_settings(dir / "junk.ini", b);
  CHECK(persisted(b) == defaults);
  CHECK_FALSE(loaded.warnings.empty());
  fs::create_directories(dir / "adir.ini");
  load_settings(dir / "adir.ini", c);
  CHECK(persisted(c) == defaults);
}

TEST_CASE("saving where it cannot reports an error and leaves nothing behind") {
  const fs::path dir = fresh_dir("unwritable");
  write_text(dir / "a-file", "x");
  std::string error;
  CHECK_FALSE(save_settings(ViewerOptions{}, dir / "a-file" / "settings.ini", &error));
  CHECK(error.find("a-file") != std::string::npos);
  fs::create_directories(dir / "target-is-dir" / "inside");
  CHECK_FALSE(save_settings(ViewerOptions{}, dir / "target-is-dir", &error));
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  CHECK(files == 1);  // only a-file: the temporary was removed
}

TEST_CASE("recent files: most recent first, deduplicated, at most ten") {
  std::vector<std::string> r;
  for (int i = 0; i < 15; ++i) app::add_recent_file(r, "/f" + std::to_string(i) + ".bvh");
  REQUIRE(r.size() == 10);
  CHECK(r.front() == "/f14.bvh");
  CHECK(r.back() == "/f5.bvh");
  app::add_recent_file(r, "/f9.bvh");
  CHECK(r.size() == 10);
  CHECK(r.front() == "/f9.bvh");
  CHECK(std::count(r.begin(), r.end(), "/f9.bvh") == 1);
  app::add_recent_file(r, "");
  CHECK(r.front() == "/f9.bvh");
}

#ifdef _WIN32
TEST_CASE("the config directory is APPDATA/mocap-viewer on Windows") {
  const wchar_t* old = _wgetenv(L"APPDATA");
  const std::wstring saved = old ? old : L"";
  REQUIRE(_wputenv_s(L"APPDATA", L"C:\\Users\\someone\\AppData\\Roaming") == 0);
  CHECK(config_dir() == fs::path(L"C:\\Users\\someone\\AppData\\Roaming\\mocap-viewer"));
  CHECK(default_settings_path() == config_dir() / "settings.ini");
  _wputenv_s(L"APPDATA", saved.c_str());
}
#else
TEST_CASE("the config directory follows XDG_CONFIG_HOME, else HOME") {
  const char* old_xdg = std::getenv("XDG_CONFIG_HOME");
  const char* old_home = std::getenv("HOME");
  const std::string saved_xdg = old_xdg ? old_xdg : "", saved_home = old_home ? old_home : "";
  setenv("XDG_CONFIG_HOME", "/tmp/xdg-test", 1);
  CHECK(config_dir() == fs::path("/tmp/xdg-test/mocap-viewer"));
  CHECK(default_settings_path() == fs::path("/tmp/xdg-test/mocap-viewer/settings.ini"));
  CHECK(imgui_ini_path() == fs::path("/tmp/xdg-test/mocap-viewer/imgui.ini"));
  setenv("XDG_CONFIG_HOME", "relative/ignored", 1);  // the XDG spec: must be absolute
  setenv("HOME", "/home/someone", 1);
  CHECK(config_dir() == fs::path("/home/someone/.config/mocap-viewer"));
  unsetenv("XDG_CONFIG_HOME");
  CHECK(config_dir() == fs::path("/home/someone/.config/mocap-viewer"));
  if (old_xdg) setenv("XDG_CONFIG_HOME", saved_xdg.c_str(), 1);
  if (old_home)
    setenv("HOME", saved_home.c_str(), 1);
  else
    unsetenv("HOME");
}
#endif
