// settings.ini: the persisted rows of the options table (app/cli/viewer_options.h), as a small
// "key = value" text file in the user's config directory. Loading is tolerant: unknown keys
// and bad lines keep what was there and produce a warning; an option given on the command
// line wins over the file. Saving is atomic (temp file + rename). Window layout (imgui.ini)
// belongs to the viewer; this only says where it lives.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/viewer_options.h"

namespace mocap {

// $XDG_CONFIG_HOME/mocap-viewer when XDG_CONFIG_HOME is set and absolute, else
// $HOME/.config/mocap-viewer; empty when neither can be found.
std::filesystem::path config_dir();
inline std::filesystem::path default_settings_path() {
  return config_dir() / "settings.ini";
}
inline std::filesystem::path imgui_ini_path() {
  return config_dir() / "imgui.ini";
}

// `path` with a leading "~" (alone or before a '/') replaced by the home folder ($HOME, or
// %USERPROFILE% on Windows); unchanged when there is none or no home is known.
std::filesystem::path expand_home(const std::string& path);
// The takes folder a --takes-dir value names: the default is mocap-takes in the user's
// Documents on Windows (~/mocap-takes elsewhere); any other value through expand_home.
std::filesystem::path takes_folder(const std::string& takes_dir);

struct SettingsLoad {
  std::vector<std::string> warnings;  // "settings.ini:3: unknown key 'foo'", ...
  bool found = false;                 // the file existed and was read
};

// Reads `path` into `options`, every persisted row the command line did not give
// (options.given). A missing file changes nothing, found = false and no warning; an
// unreadable file or a bad line gives a warning and keeps what it would have set.
SettingsLoad load_settings(const std::filesystem::path& path, app::ViewerOptions& options);
// Writes every persisted row to `path` (creating its directory) through a temporary file in
// the same directory renamed over it, so a crash never leaves a half-written file. Returns
// false and sets `error` when it cannot.
bool save_settings(const app::ViewerOptions& options, const std::filesystem::path& path,
                   std::string* error = nullptr);
// The text save_settings writes.
std::string settings_text(const app::ViewerOptions& options);

// The settings file this run reads and saves: --config PATH, else the default; none with
// --no-config, for --screenshot or --headless (an image must follow from its command line
// alone), or when no config directory is known.
std::optional<std::filesystem::path> settings_path_for(const app::ViewerOptions& options);

}  // namespace mocap
