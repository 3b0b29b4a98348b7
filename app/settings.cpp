// settings.ini: one "key = value" a line, '#' comments, recent files as recent.0, recent.1...
#include "app/settings.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include <unistd.h>

namespace mocap {
namespace {

std::string_view trim(std::string_view s) {
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  return s;
}

bool one_of(std::string_view v, std::initializer_list<std::string_view> allowed) {
  return std::find(allowed.begin(), allowed.end(), v) != allowed.end();
}

std::vector<std::string> split_list(std::string_view v) {
  std::vector<std::string> out;
  while (!v.empty()) {
    const std::size_t comma = v.find(',');
    const std::string_view item = trim(v.substr(0, comma));
    if (!item.empty()) out.emplace_back(item);
    if (comma == std::string_view::npos) break;
    v.remove_prefix(comma + 1);
  }
  return out;
}

// Applies one key; returns an empty string, or what is wrong with the value.
std::string apply(Settings& s, std::string_view key, std::string_view value,
                  std::vector<std::string>& recent) {
  if (key == "host") {
    if (value.empty()) return "empty host";
    s.host = std::string(value);
  } else if (key == "port") {
    int port = 0;
    const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), port);
    if (ec != std::errc() || end != value.data() + value.size() || port < 1 || port > 65535)
      return "port must be 1..65535";
    s.port = port;
  } else if (key == "protocol") {
    if (value == "tcp")
      s.protocol = Protocol::Tcp;
    else if (value == "udp")
      s.protocol = Protocol::Udp;
    else
      return "protocol must be tcp or udp";
  } else if (key == "rotation_order") {
    const auto order = parse_euler_order(value);
    if (!order) return "rotation_order must be one of XYZ XZY YXZ YZX ZXY ZYX";
    s.rotation_order = *order;
  } else if (key == "variant") {
    if (value == "axis-neuron")
      s.variant = NeuronVariant::AxisNeuron;
    else if (value == "axis-studio")
      s.variant = NeuronVariant::AxisStudio;
    else
      return "variant must be axis-neuron or axis-studio";
  } else if (key == "overlay") {
    if (!one_of(value, {"sensor", "id", "name", "none"}))
      return "overlay must be sensor|id|name|none";
    s.overlay = std::string(value);
  } else if (key == "overlay_parts") {
    if (!one_of(value, {"all", "body", "hands"})) return "overlay_parts must be all|body|hands";
    s.overlay_parts = std::string(value);
  } else if (key == "units") {
    if (!one_of(value, {"cm", "m"})) return "units must be cm or m";
    s.units = std::string(value);
  } else if (key == "panels") {
    s.panels = split_list(value);
  } else if (key == "playback_speed") {
    double speed = 0;
    const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), speed);
    if (ec != std::errc() || end != value.data() + value.size() || !std::isfinite(speed) ||
        speed < 0.1 || speed > 4.0)
      return "playback_speed must be 0.1..4";
    s.playback_speed = speed;
  } else if (key == "loop") {
    if (value == "true")
      s.loop = true;
    else if (value == "false")
      s.loop = false;
    else
      return "loop must be true or false";
  } else if (key == "interpolation") {
    const auto mode = parse_interpolation_mode(value);
    if (!mode) return "interpolation must be nearest or linear";
    s.interpolation = *mode;
  } else if (key.starts_with("recent.")) {
    std::size_t index = 0;
    const std::string_view digits = key.substr(7);
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
    if (ec != std::errc() || end != digits.data() + digits.size() ||
        index >= Settings::kMaxRecentFiles)
      return "unknown key";
    if (value.empty()) return "empty file name";
    if (recent.size() <= index) recent.resize(index + 1);
    recent[index] = std::string(value);
  } else {
    return "unknown key";
  }
  return {};
}

}  // namespace

void add_recent_file(Settings& settings, const std::string& path) {
  if (path.empty()) return;
  auto& r = settings.recent_files;
  r.erase(std::remove(r.begin(), r.end(), path), r.end());
  r.insert(r.begin(), path);
  if (r.size() > Settings::kMaxRecentFiles) r.resize(Settings::kMaxRecentFiles);
}

std::filesystem::path config_dir() {
#ifdef _WIN32
  // %APPDATA% (the roaming profile) is where Windows programs keep their settings.
  if (const wchar_t* appdata = _wgetenv(L"APPDATA"); appdata && appdata[0] != L'\0')
    return std::filesystem::path(appdata) / "mocap-viewer";
#endif
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && xdg[0] == '/')
    return std::filesystem::path(xdg) / "mocap-viewer";
  if (const char* home = std::getenv("HOME"); home && home[0] != '\0')
    return std::filesystem::path(home) / ".config" / "mocap-viewer";
  return {};
}

SettingsLoad load_settings(const std::filesystem::path& path) {
  SettingsLoad result;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return result;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    result.warnings.push_back(path.string() + ": cannot be read (" + std::strerror(errno) +
                              "); using defaults");
    return result;
  }
  result.found = true;
  std::vector<std::string> recent;
  std::string line;
  std::size_t number = 0;
  const std::string name = path.filename().string();
  while (std::getline(in, line)) {
    ++number;
    const std::string_view text = trim(line);
    if (text.empty() || text.front() == '#' || text.front() == ';') continue;
    const std::size_t eq = text.find('=');
    const std::string where = name + ":" + std::to_string(number) + ": ";
    if (eq == std::string_view::npos) {
      result.warnings.push_back(where + "not a 'key = value' line; ignored");
      continue;
    }
    const std::string_view key = trim(text.substr(0, eq)), value = trim(text.substr(eq + 1));
    if (const std::string problem = apply(result.settings, key, value, recent); !problem.empty())
      result.warnings.push_back(where + problem + " ('" + std::string(key) + "'); ignored");
  }
  // recent.N entries in index order, skipping gaps and duplicates.
  for (const std::string& file : recent)
    if (!file.empty() &&
        std::find(result.settings.recent_files.begin(), result.settings.recent_files.end(), file) ==
            result.settings.recent_files.end())
      result.settings.recent_files.push_back(file);
  return result;
}

std::string settings_text(const Settings& s) {
  std::ostringstream out;
  out << "# mocap-viewer settings; written by the viewer on exit. Unknown keys are ignored.\n";
  out << "host = " << s.host << "\n";
  out << "port = " << s.port << "\n";
  out << "protocol = " << (s.protocol == Protocol::Tcp ? "tcp" : "udp") << "\n";
  out << "rotation_order = " << to_string(s.rotation_order) << "\n";
  out << "variant = " << (s.variant == NeuronVariant::AxisNeuron ? "axis-neuron" : "axis-studio")
      << "\n";
  out << "overlay = " << s.overlay << "\n";
  out << "overlay_parts = " << s.overlay_parts << "\n";
  out << "units = " << s.units << "\n";
  out << "panels = ";
  for (std::size_t i = 0; i < s.panels.size(); ++i) out << (i ? "," : "") << s.panels[i];
  out << "\n";
  char speed[32];
  const auto r = std::to_chars(speed, speed + sizeof speed, s.playback_speed);
  out << "playback_speed = " << std::string_view(speed, static_cast<std::size_t>(r.ptr - speed))
      << "\n";
  out << "loop = " << (s.loop ? "true" : "false") << "\n";
  out << "interpolation = " << to_string(s.interpolation) << "\n";
  for (std::size_t i = 0; i < s.recent_files.size() && i < Settings::kMaxRecentFiles; ++i)
    out << "recent." << i << " = " << s.recent_files[i] << "\n";
  return out.str();
}

bool save_settings(const Settings& settings, const std::filesystem::path& path,
                   std::string* error) {
  auto fail = [&](const std::string& what) {
    if (error) *error = path.string() + ": " + what;
    return false;
  };
  std::error_code ec;
  if (path.has_parent_path()) {
    std::filesystem::create_directories(path.parent_path(), ec);
    if (ec) return fail("cannot create its directory: " + ec.message());
  }
  // The temporary sits beside the target so that rename() replaces it atomically.
  std::filesystem::path temp = path;
  temp += ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) return fail(std::string("cannot write: ") + std::strerror(errno));
    out << settings_text(settings);
    out.flush();
    if (!out) {
      std::filesystem::remove(temp, ec);
      return fail("write failed");
    }
  }
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    const std::string why = ec.message();
    std::filesystem::remove(temp, ec);
    return fail("cannot replace: " + why);
  }
  return true;
}

}  // namespace mocap
