// The viewer's settings, persisted between runs as a small "key = value" text file in the
// user's config directory. Loading is tolerant: unknown keys and bad lines keep the
// defaults and produce a warning; saving is atomic (temp file + rename). Window layout
// (imgui.ini) belongs to the viewer; this only says where it lives.
#pragma once
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "stream/model/euler.h"
#include "stream/model/interpolation.h"
#include "stream/model/neuron_skeleton.h"

namespace mocap {

enum class Protocol : unsigned char { Tcp, Udp };

struct Settings {
  static constexpr std::size_t kMaxRecentFiles = 10;

  // Connection.
  std::string host = "127.0.0.1";
  int port = 7001;
  Protocol protocol = Protocol::Tcp;
  EulerOrder rotation_order = EulerOrder::YXZ;
  NeuronVariant variant = NeuronVariant::AxisNeuron;
  // View; the strings take the command line's values (app/viewer_options.h).
  std::string overlay = "none";       // sensor | id | name | none
  std::string overlay_parts = "all";  // all | body | hands
  std::string units = "cm";           // cm | m
  std::vector<std::string> panels;    // panel names shown, e.g. {"connection", "bones"}
  // Playback.
  double playback_speed = 1.0;  // 0.1 .. 4
  bool loop = true;
  InterpolationMode interpolation = InterpolationMode::Linear;
  // Most recent first, no duplicates, at most kMaxRecentFiles.
  std::vector<std::string> recent_files;

  bool operator==(const Settings&) const = default;
};

// Puts `path` first in recent_files, removing an earlier entry of it and the oldest beyond
// the maximum.
void add_recent_file(Settings& settings, const std::string& path);

// $XDG_CONFIG_HOME/mocap-viewer when XDG_CONFIG_HOME is set and absolute, else
// $HOME/.config/mocap-viewer; empty when neither can be found.
std::filesystem::path config_dir();
inline std::filesystem::path default_settings_path() {
  return config_dir() / "settings.ini";
}
inline std::filesystem::path imgui_ini_path() {
  return config_dir() / "imgui.ini";
}

struct SettingsLoad {
  Settings settings;
  std::vector<std::string> warnings;  // "settings.ini:3: unknown key 'foo'", ...
  bool found = false;                 // the file existed and was read
};

// Reads `path`. A missing file gives defaults, found = false and no warning; an unreadable
// file or a bad line gives a warning and keeps the default for what it would have set.
SettingsLoad load_settings(const std::filesystem::path& path);
// Writes every setting to `path` (creating its directory) through a temporary file in the
// same directory renamed over it, so a crash never leaves a half-written file. Returns
// false and sets `error` when it cannot.
bool save_settings(const Settings& settings, const std::filesystem::path& path,
                   std::string* error = nullptr);
// The text save_settings writes.
std::string settings_text(const Settings& settings);

}  // namespace mocap
