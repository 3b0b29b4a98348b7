// settings.ini: one "key = value" a line, '#' comments; the keys are the options table's
// ini keys, File > Recent as recent.0, recent.1, ...
#include "app/cli/settings.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include "stream/platform/file_io.h"
#include "stream/platform/process.h"

namespace mocap {
namespace {

std::string_view trim(std::string_view s) {
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  return s;
}

constexpr std::string_view kRecentKey = "recent";

// "recent.N": the index N, or nullopt.
std::optional<std::size_t> recent_index(std::string_view key) {
  if (!key.starts_with(kRecentKey) || key.size() < kRecentKey.size() + 2 ||
      key[kRecentKey.size()] != '.')
    return std::nullopt;
  const std::string_view digits = key.substr(kRecentKey.size() + 1);
  std::size_t index = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
  if (ec != std::errc() || end != digits.data() + digits.size() || index >= app::kMaxRecentFiles)
    return std::nullopt;
  return index;
}

// Applies one line's key; returns an empty string, or what is wrong.
std::string apply(app::ViewerOptions& o, std::string_view key, std::string_view value,
                  std::vector<std::string>& recent) {
  if (key.starts_with("recent.")) {
    const auto index = recent_index(key);
    if (!index) return "unknown key";
    if (value.empty()) return "empty file name";
    if (recent.size() <= *index) recent.resize(*index + 1);
    recent[*index] = std::string(value);
    return {};
  }
  const app::OptionInfo* row = app::find_option(key);
  if (!row || row->ini_key != key || key == kRecentKey) return "unknown key";
  // Given on the command line: it wins; the file's value is still checked.
  app::ViewerOptions scratch;
  std::string error;
  app::ViewerOptions& target = o.was_given(row->name) ? scratch : o;
  if (!app::set_option(target, key, value, error)) return error;
  return {};
}

}  // namespace

std::filesystem::path config_dir() {
  const std::filesystem::path root = platform::user_config_root();
  return root.empty() ? root : root / "mocap-viewer";
}

std::filesystem::path expand_home(const std::string& path) {
  if (path.empty() || path[0] != '~' || (path.size() > 1 && path[1] != '/' && path[1] != '\\'))
    return platform::utf8_path(path);
  const std::filesystem::path home = platform::user_home();
  if (home.empty()) return platform::utf8_path(path);
  if (path.size() <= 2) return home;  // "~" or "~/"
  return home / platform::utf8_path(path.substr(2));
}

std::filesystem::path takes_folder(const std::string& takes_dir) {
  if (takes_dir == app::ViewerOptions{}.takes_dir) {  // the default: beside the user's files
    const std::filesystem::path documents = platform::user_documents();
    if (!documents.empty()) return documents / "mocap-takes";
  }
  return expand_home(takes_dir);
}

SettingsLoad load_settings(const std::filesystem::path& path, app::ViewerOptions& options) {
  SettingsLoad result;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return result;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    result.warnings.push_back(platform::utf8_string(path) + ": cannot be read (" +
                              std::strerror(errno) + "); using defaults");
    return result;
  }
  result.found = true;
  std::vector<std::string> recent;
  std::string line;
  std::size_t number = 0;
  const std::string name = platform::utf8_string(path.filename());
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
    if (const std::string problem = apply(options, key, value, recent); !problem.empty())
      result.warnings.push_back(where + problem + " ('" + std::string(key) + "'); ignored");
  }
  // recent.N entries in index order, skipping gaps and duplicates.
  if (!recent.empty()) {
    std::vector<std::string>& files = options.view.recent_files;
    files.clear();
    for (const std::string& file : recent)
      if (!file.empty() && std::find(files.begin(), files.end(), file) == files.end())
        files.push_back(file);
  }
  return result;
}

std::string settings_text(const app::ViewerOptions& o) {
  std::ostringstream out;
  out << "# mocap-viewer settings; written by the viewer on exit. Unknown keys are ignored.\n";
  for (const app::OptionInfo& row : app::option_table()) {
    if (!row.persists() || row.ini_key == kRecentKey) continue;
    out << row.ini_key << " = " << app::get_option(o, row.name).value_or("") << "\n";
  }
  const std::vector<std::string>& recent = o.view.recent_files;
  for (std::size_t i = 0; i < recent.size() && i < app::kMaxRecentFiles; ++i)
    out << kRecentKey << "." << i << " = " << recent[i] << "\n";
  return out.str();
}

bool save_settings(const app::ViewerOptions& options, const std::filesystem::path& path,
                   std::string* error) {
  auto fail = [&](const std::string& what) {
    if (error) *error = platform::utf8_string(path) + ": " + what;
    return false;
  };
  std::error_code ec;
  if (path.has_parent_path()) {
    std::filesystem::create_directories(path.parent_path(), ec);
    if (ec) return fail("cannot create its directory: " + ec.message());
  }
  // The temporary sits beside the target so that rename() replaces it atomically.
  std::filesystem::path temp = path;
  temp += ".tmp." + std::to_string(platform::process_id());
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) return fail(std::string("cannot write: ") + std::strerror(errno));
    out << settings_text(options);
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

std::optional<std::filesystem::path> settings_path_for(const app::ViewerOptions& o) {
  if (o.no_config || o.headless || !o.screenshot.empty()) return std::nullopt;
  if (!o.config.empty()) return platform::utf8_path(o.config);
  if (config_dir().empty()) return std::nullopt;
  return default_settings_path();
}

}  // namespace mocap
