// The options table's machinery: each row of MOCAP_VIEWER_OPTIONS parsed into an
// OptionInfo, its get/set as text, and its CLI11 declaration (see viewer_options.h).
#include "app/cli/viewer_options.h"

#include "app/cli/option_values.h"

#include <CLI/CLI.hpp>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <span>
#include <utility>

namespace mocap::app {
namespace {

using namespace option_values;
// --- The rows. ---
OptionInfo make_info(std::string flags, std::string ini_key, std::string_view domain,
                     std::string help, std::string value_name) {
  OptionInfo info;
  info.flags = std::move(flags);
  info.ini_key = std::move(ini_key);
  info.help = std::move(help);
  info.value_name = std::move(value_name);
  for (const std::string& name : split(info.flags, ',')) {
    if (name.empty()) continue;
    if (name.starts_with("!--"))
      info.negation = name.substr(1);
    else if (name.starts_with("--"))
      info.long_flag = name;
    else if (name.starts_with("-"))
      info.short_flag = name;
    else
      info.positional = true;
  }
  info.name = info.long_flag.empty() ? (info.positional ? info.flags : info.ini_key)
                                     : info.long_flag.substr(2);
  for (const std::string& part : split(domain, ';')) {
    const std::size_t colon = part.find(':');
    const std::string key = part.substr(0, colon);
    const std::string value = colon == std::string::npos ? "" : part.substr(colon + 1);
    if (key == "choices") {
      info.choices = split(value, '|');
    } else if (key == "range") {
      const std::size_t dots = value.find("..");
      info.min = std::stod(value.substr(0, dots));
      info.max = std::stod(value.substr(dots + 2));
    } else if (key == "icase") {
      info.ignore_case = true;
    } else if (key == "positive") {
      info.positive = true;
    } else if (key == "nonneg") {
      info.nonneg = true;
    } else if (key == "nonempty") {
      info.nonempty = true;
    } else if (key == "list") {
      info.list = true;
    } else if (key == "size") {
      info.size = true;
    } else if (key == "implicit") {
      info.implicit_value = value;
    } else if (key == "excludes") {
      info.excludes = value;
    } else if (key == "expect") {
      info.expect = value;
    } else if (key == "export") {
      info.exported = true;
    } else if (key == "mode") {
      info.mode_default = true;
    } else if (key == "nodefault") {
      info.no_default = true;
    }
  }
  return info;
}

template <class T>
constexpr const char* value_name_of() {
  if constexpr (std::is_same_v<T, bool>)
    return "";
  else if constexpr (std::is_same_v<T, int>)
    return "INT";
  else if constexpr (std::is_same_v<T, double>)
    return "FLOAT";
  else
    return "TEXT";
}

// How a row reads and writes its value (text already checked against the domain).
struct RowOps {
  bool (*set)(ViewerOptions&, std::string_view);
  std::string (*get)(const ViewerOptions&);
  bool is_flag;
};

struct Table {
  std::vector<OptionInfo> info;
  std::vector<RowOps> ops;
};

const Table& table() {
  static const Table t = [] {
    Table t;
#define MOCAP_ROW(storage, Type, flags, ini, domain, help)                          \
  t.info.push_back(make_info(flags, ini, domain, help, value_name_of<Type>()));     \
  t.ops.push_back(RowOps{                                                           \
      [](ViewerOptions& o, std::string_view v) { return parse_value(v, storage); }, \
      [](const ViewerOptions& o) { return format_value(storage); }, std::is_same_v<Type, bool>});
#define MOCAP_FIELD_ROW(id, Type, def, flags, ini, domain, help) \
  MOCAP_ROW(o.id, Type, flags, ini, domain, help)
#define MOCAP_BOUND_ROW(name, member, flags, ini, domain, help) \
  MOCAP_ROW(o.view.member, decltype(viewer::ViewerSettings::member), flags, ini, domain, help)
#define MOCAP_CUSTOM_ROW(name, codec, flags, ini, domain, help)                               \
  t.info.push_back(make_info(flags, ini, domain, help, "TEXT"));                              \
  t.ops.push_back(                                                                            \
      RowOps{[](ViewerOptions& o, std::string_view v) { return codec##_codec::parse(o, v); }, \
             [](const ViewerOptions& o) { return codec##_codec::format(o); }, false});
    MOCAP_VIEWER_OPTIONS(MOCAP_FIELD_ROW, MOCAP_BOUND_ROW, MOCAP_CUSTOM_ROW)
#undef MOCAP_ROW
#undef MOCAP_FIELD_ROW
#undef MOCAP_BOUND_ROW
#undef MOCAP_CUSTOM_ROW
    for (OptionInfo& info : t.info) info.flag = info.value_name.empty();
    return t;
  }();
  return t;
}

std::size_t row_index(std::string_view name) {
  const auto& rows = table().info;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const OptionInfo& r = rows[i];
    if (r.name == name || (!r.long_flag.empty() && r.long_flag == name) ||
        (!r.ini_key.empty() && r.ini_key == name))
      return i;
  }
  return rows.size();
}

std::string domain_text(const OptionInfo& r) {
  auto number = [](double v) { return format_double(v); };
  if (!r.choices.empty())
    return r.choices.size() == 2 ? r.choices[0] + " or " + r.choices[1] : join(r.choices, "|");
  if (r.min) return number(*r.min) + ".." + number(*r.max);
  if (r.flag) return "true or false";
  if (r.positive) return "a positive number";
  if (r.nonneg) return "a number >= 0";
  if (r.size) return "WxH, e.g. 1280x720";
  if (!r.expect.empty()) return r.expect;
  return "valid";
}

// The text in canonical form when it is in the row's domain; nullopt otherwise.
std::optional<std::string> check_domain(const OptionInfo& r, std::string_view text) {
  if (r.nonempty && text.empty()) return std::nullopt;
  if (r.list) {
    std::vector<std::string> items;
    for (const std::string& item : split(text, ','))
      if (!trim(item).empty()) items.emplace_back(trim(item));
    return join(items, ",");
  }
  if (!r.choices.empty()) {
    for (const std::string& c : r.choices)
      if (c == text || (r.ignore_case && iequal(c, text))) return c;
    return std::nullopt;
  }
  if (r.min || r.positive || r.nonneg) {
    double v = 0;
    if (!parse_number(text, v)) return std::nullopt;
    if ((r.min && (v < *r.min || v > *r.max)) || (r.positive && v <= 0) || (r.nonneg && v < 0))
      return std::nullopt;
  }
  return std::string(text);
}

// "(default X)" for a row, or empty: none for a positional, a flag that is off, or a value
// outside the domain (0 for "not given", as --fps and --every have).
std::string default_phrase(const OptionInfo& r, const RowOps& ops, const ViewerOptions& defaults) {
  if (r.positional || r.no_default) return {};
  if (r.mode_default) return "(default " + mode_default(r.name) + ")";
  const std::string value = ops.get(defaults);
  if (r.flag)
    return r.negation.empty() ? ""
                              : "(default " + (value == "true" ? r.long_flag : r.negation) + ")";
  if (value.empty() || !check_domain(r, value)) return {};
  return "(default " + value + ")";
}

// CLI11 declarations. The value lands in the row's storage; a value CLI11 parses itself
// (bool, int, double, string) binds to the member directly, anything else goes through
// the row's text codec.
CLI::Option* add_text_option(CLI::App& cli, const OptionInfo& r, const RowOps& ops,
                             ViewerOptions& o) {
  auto* opt = cli.add_option_function<std::string>(
      r.flags,
      [&r, &ops, &o](const std::string& value) {
        const std::optional<std::string> canonical = check_domain(r, value);
        if (!canonical || !ops.set(o, *canonical))
          throw CLI::ValidationError(r.long_flag, "expected " + domain_text(r));
      },
      option_help(r));
  if (!r.choices.empty()) {
    if (r.ignore_case)
      opt->check(CLI::IsMember(r.choices, CLI::ignore_case));
    else
      opt->check(CLI::IsMember(r.choices));
  }
  return opt;
}

template <class T>
CLI::Option* add_typed_option(CLI::App& cli, const OptionInfo& r, const RowOps& ops,
                              ViewerOptions& o, T& storage) {
  if constexpr (std::is_same_v<T, bool>) {
    return cli.add_flag(r.flags, storage, option_help(r));
  } else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, double> ||
                       std::is_same_v<T, std::string>) {
    CLI::Option* opt = cli.add_option(r.flags, storage, option_help(r));
    if (!r.implicit_value.empty()) opt->expected(0, 1)->default_str(r.implicit_value);
    if constexpr (!std::is_same_v<T, std::string>) {
      if (r.min) opt->check(CLI::Range(static_cast<T>(*r.min), static_cast<T>(*r.max)));
      if (r.positive) opt->check(CLI::PositiveNumber);
      if (r.nonneg) opt->check(CLI::NonNegativeNumber);
    }
    return opt;
  } else {
    return add_text_option(cli, r, ops, o);
  }
}

}  // namespace

const std::vector<OptionInfo>& option_table() {
  return table().info;
}

std::string option_help(const OptionInfo& row, const ViewerOptions& defaults) {
  const Table& t = table();
  const auto i = static_cast<std::size_t>(&row - t.info.data());
  const std::string phrase = i < t.info.size() ? default_phrase(row, t.ops[i], defaults) : "";
  return phrase.empty() ? row.help : row.help + " " + phrase;
}

std::string default_panels(const ViewerOptions& o) {
  if (o.renders_to_file()) return "none";  // a clean image
  return std::string(kWindowPanels) + (o.width >= kBonesPanelMinWidth ? ",bones" : "");
}

std::string mode_default(std::string_view name) {
  if (name == "panels")
    return "none when rendering to a file; in a window " + std::string(kWindowPanels) +
           ", and bones from " + std::to_string(kBonesPanelMinWidth) + " px wide";
  if (name == "size")
    return get_option(ViewerOptions{}, "size").value_or("") + "; a --contact-sheet tile " +
           std::to_string(kContactSheetTileWidth) + "x" + std::to_string(kContactSheetTileHeight);
  if (name == "play") return "in a window";
  if (name == "pause") return "when rendering to a file";
  return {};
}

const OptionInfo* find_option(std::string_view name) {
  const std::size_t i = row_index(name);
  return i < table().info.size() ? &table().info[i] : nullptr;
}

std::optional<std::string> get_option(const ViewerOptions& options, std::string_view name) {
  const std::size_t i = row_index(name);
  if (i >= table().info.size()) return std::nullopt;
  return table().ops[i].get(options);
}

bool set_option(ViewerOptions& options, std::string_view name, std::string_view text,
                std::string& error) {
  const std::size_t i = row_index(name);
  if (i >= table().info.size()) {
    error = "unknown key";
    return false;
  }
  const OptionInfo& r = table().info[i];
  const std::string label = r.ini_key.empty() ? r.name : r.ini_key;
  if (r.nonempty && text.empty()) {
    error = "empty " + label;
    return false;
  }
  const std::optional<std::string> canonical = check_domain(r, text);
  ViewerOptions changed = options;
  if (!canonical || !table().ops[i].set(changed, *canonical)) {
    error = label + " must be " + domain_text(r);
    return false;
  }
  options = std::move(changed);
  return true;
}

void add_command_line(CLI::App& cli, ViewerOptions& o) {
  const Table& t = table();
  std::size_t i = 0;
  auto next = [&](auto& storage) {
    const OptionInfo& r = t.info[i];
    if (r.on_command_line()) add_typed_option(cli, r, t.ops[i], o, storage);
    ++i;
  };
  auto next_custom = [&] {
    const OptionInfo& r = t.info[i];
    if (r.on_command_line()) add_text_option(cli, r, t.ops[i], o);
    ++i;
  };
#define MOCAP_FIELD_CLI(id, ...) next(o.id);
#define MOCAP_BOUND_CLI(name, member, ...) next(o.view.member);
#define MOCAP_CUSTOM_CLI(...) next_custom();
  MOCAP_VIEWER_OPTIONS(MOCAP_FIELD_CLI, MOCAP_BOUND_CLI, MOCAP_CUSTOM_CLI)
#undef MOCAP_FIELD_CLI
#undef MOCAP_BOUND_CLI
#undef MOCAP_CUSTOM_CLI
  for (const OptionInfo& r : t.info)
    if (!r.excludes.empty()) cli.get_option(r.long_flag)->excludes(r.excludes);
}

void finish_command_line(const CLI::App& cli, ViewerOptions& o) {
  for (const CLI::Option* opt : cli.get_options())
    if (opt->count() > 0)
      for (const std::string& name : opt->get_lnames()) o.given.push_back(name);
  // A flag given alone takes its implicit value (--connect: 127.0.0.1:7001).
  const Table& t = table();
  for (std::size_t i = 0; i < t.info.size(); ++i) {
    const OptionInfo& r = t.info[i];
    if (!r.implicit_value.empty() && cli.count(r.long_flag) && t.ops[i].get(o).empty())
      t.ops[i].set(o, r.implicit_value);
  }
}

void add_recent_file(std::vector<std::string>& recent, const std::string& path) {
  if (path.empty()) return;
  recent.erase(std::remove(recent.begin(), recent.end(), path), recent.end());
  recent.insert(recent.begin(), path);
  if (recent.size() > kMaxRecentFiles) recent.resize(kMaxRecentFiles);
}

}  // namespace mocap::app
