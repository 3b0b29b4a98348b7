// The options table's machinery: each row of MOCAP_VIEWER_OPTIONS parsed into an
// OptionInfo, its get/set as text, and its CLI11 declaration (see viewer_options.h).
#include "app/viewer_options.h"

#include <CLI/CLI.hpp>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <span>
#include <utility>

namespace mocap::app {
namespace {

std::string_view trim(std::string_view s) {
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  return s;
}

std::vector<std::string> split(std::string_view text, char separator) {
  std::vector<std::string> out;
  for (std::size_t pos = 0; pos <= text.size();) {
    const std::size_t end = std::min(text.find(separator, pos), text.size());
    out.emplace_back(text.substr(pos, end - pos));
    pos = end + 1;
  }
  return out;
}

std::string join(const std::vector<std::string>& items, std::string_view separator) {
  std::string out;
  for (const std::string& item : items) {
    if (!out.empty()) out += separator;
    out += item;
  }
  return out;
}

bool iequal(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

template <class N>
bool parse_number(std::string_view text, N& out) {
  N value{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) return false;
  if constexpr (std::is_floating_point_v<N>)
    if (!std::isfinite(value)) return false;
  out = value;
  return true;
}

std::string format_double(double v) {
  char text[32];
  const auto r = std::to_chars(text, text + sizeof text, v);
  return std::string(text, r.ptr);
}

// --- One word table per enum: the only string <-> enum mapping of each. ---
template <class E>
struct Word {
  E value;
  std::string_view word;
};
constexpr Word<NeuronVariant> kVariantWords[] = {{NeuronVariant::AxisNeuron, "axis-neuron"},
                                                 {NeuronVariant::AxisStudio, "axis-studio"}};
constexpr Word<viewer::OverlayMode> kOverlayWords[] = {{viewer::OverlayMode::Sensor, "sensor"},
                                                       {viewer::OverlayMode::Id, "id"},
                                                       {viewer::OverlayMode::Name, "name"},
                                                       {viewer::OverlayMode::None, "none"}};
constexpr Word<viewer::Units> kUnitWords[] = {{viewer::Units::Centimetres, "cm"},
                                              {viewer::Units::Metres, "m"}};
constexpr Word<viewer::FileUnits> kFileUnitWords[] = {{viewer::FileUnits::Centimetres, "cm"},
                                                      {viewer::FileUnits::Metres, "m"},
                                                      {viewer::FileUnits::Inches, "in"}};
constexpr Word<viewer::CameraPreset> kCameraWords[] = {
    {viewer::CameraPreset::Front, "front"},
    {viewer::CameraPreset::Side, "side"},
    {viewer::CameraPreset::Top, "top"},
    {viewer::CameraPreset::LeftHand, "left-hand"},
    {viewer::CameraPreset::RightHand, "right-hand"}};

std::span<const Word<NeuronVariant>> words(NeuronVariant) {
  return kVariantWords;
}
std::span<const Word<viewer::OverlayMode>> words(viewer::OverlayMode) {
  return kOverlayWords;
}
std::span<const Word<viewer::Units>> words(viewer::Units) {
  return kUnitWords;
}
std::span<const Word<viewer::FileUnits>> words(viewer::FileUnits) {
  return kFileUnitWords;
}

// --- Values as text. The domain was checked before parse_value is called. ---
bool parse_value(std::string_view t, bool& v) {
  if (t != "true" && t != "false") return false;
  v = t == "true";
  return true;
}
bool parse_value(std::string_view t, int& v) {
  return parse_number(t, v);
}
bool parse_value(std::string_view t, double& v) {
  return parse_number(t, v);
}
bool parse_value(std::string_view t, std::string& v) {
  v = std::string(t);
  return true;
}
bool parse_value(std::string_view t, std::vector<std::string>& v) {
  v = split(t, ',');
  return true;
}
bool parse_value(std::string_view t, EulerOrder& v) {
  const auto order = parse_euler_order(t);
  if (order) v = *order;
  return order.has_value();
}
bool parse_value(std::string_view t, Transport& v) {  // stream_client.h's words
  for (const Transport candidate : {Transport::Tcp, Transport::Udp})
    if (to_string(candidate) == t) {
      v = candidate;
      return true;
    }
  return false;
}
bool parse_value(std::string_view t, InterpolationMode& v) {
  const auto mode = parse_interpolation_mode(t);
  if (mode) v = *mode;
  return mode.has_value();
}
template <class E>
bool parse_value(std::string_view t, E& v) requires std::is_enum_v<E> {
  for (const auto& w : words(E{}))
    if (w.word == t) {
      v = w.value;
      return true;
    }
  return false;
}

std::string format_value(bool v) {
  return v ? "true" : "false";
}
std::string format_value(int v) {
  return std::to_string(v);
}
std::string format_value(double v) {
  return format_double(v);
}
std::string format_value(const std::string& v) {
  return v;
}
std::string format_value(const std::vector<std::string>& v) {
  return join(v, ",");
}
std::string format_value(EulerOrder v) {
  return std::string(to_string(v));
}
std::string format_value(InterpolationMode v) {
  return std::string(to_string(v));
}
std::string format_value(Transport v) {
  return std::string(to_string(v));
}
template <class E>
std::string format_value(E v) requires std::is_enum_v<E> {
  for (const auto& w : words(E{}))
    if (w.value == v) return std::string(w.word);
  return {};
}

// --- CUSTOM rows: one word for several members. ---
struct AvatarsCodec {  // --avatars side-by-side|in-place
  static bool parse(ViewerOptions& o, std::string_view t) {
    o.view.avatars_side_by_side = t != "in-place";
    return true;
  }
  static std::string format(const ViewerOptions& o) {
    return o.view.avatars_side_by_side ? "side-by-side" : "in-place";
  }
};
struct SizeCodec {  // --size WxH
  static bool parse(ViewerOptions& o, std::string_view t) {
    const std::string text(t);
    int w = 0, h = 0;
    if (std::sscanf(text.c_str(), "%dx%d", &w, &h) != 2 || w <= 0 || h <= 0 || w > 16384 ||
        h > 16384)
      return false;
    o.width = w;
    o.height = h;
    return true;
  }
  static std::string format(const ViewerOptions& o) {
    return std::to_string(o.width) + "x" + std::to_string(o.height);
  }
};
struct CameraCodec {  // --camera: a preset, or follow (the front preset following the hips)
  static bool parse(ViewerOptions& o, std::string_view t) {
    o.view.follow_hips = t == "follow";
    o.view.camera = viewer::CameraPreset::Front;
    for (const auto& w : kCameraWords)
      if (w.word == t) o.view.camera = w.value;
    return true;
  }
  static std::string format(const ViewerOptions& o) {
    if (o.view.follow_hips) return "follow";
    for (const auto& w : kCameraWords)
      if (w.value == o.view.camera) return std::string(w.word);
    return "front";
  }
};
struct OverlayPartsCodec {  // --overlay-parts all|body|hands: the two label checkboxes
  static bool parse(ViewerOptions& o, std::string_view t) {
    o.view.overlay_body = t != "hands";
    o.view.overlay_hands = t != "body";
    return true;
  }
  static std::string format(const ViewerOptions& o) {
    const viewer::ViewerSettings& v = o.view;
    return v.overlay_body && !v.overlay_hands   ? "body"
           : !v.overlay_body && v.overlay_hands ? "hands"
                                                : "all";
  }
};
using avatars_codec = AvatarsCodec;
using size_codec = SizeCodec;
using camera_codec = CameraCodec;
using overlay_parts_codec = OverlayPartsCodec;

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
      r.help);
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
    return cli.add_flag(r.flags, storage, r.help);
  } else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, double> ||
                       std::is_same_v<T, std::string>) {
    CLI::Option* opt = cli.add_option(r.flags, storage, r.help);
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
