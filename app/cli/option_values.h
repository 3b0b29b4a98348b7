// The values of the options table as text (app/cli/viewer_options.h): one word table per enum
// (its only string <-> enum mapping), parse_value/format_value per type, and the codecs of
// the CUSTOM rows. Included by the table's own sources (viewer_options.cpp, viewer_docs.cpp).
#pragma once
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "app/cli/viewer_options.h"

namespace mocap::app::option_values {

inline std::string_view trim(std::string_view s) {
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!s.empty() && space(s.front())) s.remove_prefix(1);
  while (!s.empty() && space(s.back())) s.remove_suffix(1);
  return s;
}

inline std::vector<std::string> split(std::string_view text, char separator) {
  std::vector<std::string> out;
  for (std::size_t pos = 0; pos <= text.size();) {
    const std::size_t end = std::min(text.find(separator, pos), text.size());
    out.emplace_back(text.substr(pos, end - pos));
    pos = end + 1;
  }
  return out;
}

inline std::string join(const std::vector<std::string>& items, std::string_view separator) {
  std::string out;
  for (const std::string& item : items) {
    if (!out.empty()) out += separator;
    out += item;
  }
  return out;
}

inline bool iequal(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) ==
                  std::tolower(static_cast<unsigned char>(y));
         });
}

template <class N>
inline bool parse_number(std::string_view text, N& out) {
  N value{};
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size()) return false;
  if constexpr (std::is_floating_point_v<N>)
    if (!std::isfinite(value)) return false;
  out = value;
  return true;
}

inline std::string format_double(double v) {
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

inline std::span<const Word<NeuronVariant>> words(NeuronVariant) {
  return kVariantWords;
}
inline std::span<const Word<viewer::OverlayMode>> words(viewer::OverlayMode) {
  return kOverlayWords;
}
inline std::span<const Word<viewer::Units>> words(viewer::Units) {
  return kUnitWords;
}
inline std::span<const Word<viewer::FileUnits>> words(viewer::FileUnits) {
  return kFileUnitWords;
}

// --- Values as text. The domain was checked before parse_value is called. ---
inline bool parse_value(std::string_view t, bool& v) {
  if (t != "true" && t != "false") return false;
  v = t == "true";
  return true;
}
inline bool parse_value(std::string_view t, int& v) {
  return parse_number(t, v);
}
inline bool parse_value(std::string_view t, double& v) {
  return parse_number(t, v);
}
inline bool parse_value(std::string_view t, std::string& v) {
  v = std::string(t);
  return true;
}
inline bool parse_value(std::string_view t, std::vector<std::string>& v) {
  v = split(t, ',');
  return true;
}
inline bool parse_value(std::string_view t, EulerOrder& v) {
  const auto order = parse_euler_order(t);
  if (order) v = *order;
  return order.has_value();
}
inline bool parse_value(std::string_view t, Transport& v) {  // stream_client.h's words
  for (const Transport candidate : {Transport::Tcp, Transport::Udp})
    if (to_string(candidate) == t) {
      v = candidate;
      return true;
    }
  return false;
}
inline bool parse_value(std::string_view t, InterpolationMode& v) {
  const auto mode = parse_interpolation_mode(t);
  if (mode) v = *mode;
  return mode.has_value();
}
template <class E>
inline bool parse_value(std::string_view t, E& v) requires std::is_enum_v<E> {
  for (const auto& w : words(E{}))
    if (w.word == t) {
      v = w.value;
      return true;
    }
  return false;
}

inline std::string format_value(bool v) {
  return v ? "true" : "false";
}
inline std::string format_value(int v) {
  return std::to_string(v);
}
inline std::string format_value(double v) {
  return format_double(v);
}
inline std::string format_value(const std::string& v) {
  return v;
}
inline std::string format_value(const std::vector<std::string>& v) {
  return join(v, ",");
}
inline std::string format_value(EulerOrder v) {
  return std::string(to_string(v));
}
inline std::string format_value(InterpolationMode v) {
  return std::string(to_string(v));
}
inline std::string format_value(Transport v) {
  return std::string(to_string(v));
}
template <class E>
inline std::string format_value(E v) requires std::is_enum_v<E> {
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
struct CameraFacingCodec {  // --camera-facing actor|world: the presets follow the facing or not
  static bool parse(ViewerOptions& o, std::string_view t) {
    o.view.camera_world = t == "world";
    return true;
  }
  static std::string format(const ViewerOptions& o) {
    return o.view.camera_world ? "world" : "actor";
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
struct OrbitCodec {  // --orbit YAW,PITCH,DISTANCE[,X,Y,Z]: a free camera
  static bool parse(ViewerOptions& o, std::string_view t) {
    float v[6];
    std::size_t n = 0;
    for (std::size_t at = 0;; at = t.find(',', at) + 1) {
      if (n == 6) return false;
      const std::size_t end = std::min(t.find(',', at), t.size());
      const auto [stop, ec] = std::from_chars(t.data() + at, t.data() + end, v[n]);
      if (ec != std::errc() || stop != t.data() + end || !std::isfinite(v[n])) return false;
      ++n;
      if (end == t.size()) break;
    }
    if ((n != 3 && n != 6) || v[2] <= 0.0f) return false;
    viewer::OrbitView view{v[0], v[1], v[2], std::nullopt};
    if (n == 6) view.target = glm::vec3(v[3], v[4], v[5]);
    o.view.orbit = view;
    return true;
  }
  static std::string format(const ViewerOptions& o) {
    if (!o.view.orbit) return {};
    const viewer::OrbitView& v = *o.view.orbit;
    std::string text;
    auto add = [&](float x) {  // the shortest text that reads back as the same float
      char buf[32];
      if (!text.empty()) text += ',';
      text.append(buf, std::to_chars(buf, buf + sizeof buf, x).ptr);
    };
    add(v.yaw_deg);
    add(v.pitch_deg);
    add(v.distance);
    if (v.target)
      for (int k = 0; k < 3; ++k) add((*v.target)[k]);
    return text;
  }
};
using avatars_codec = AvatarsCodec;
using orbit_codec = OrbitCodec;
using size_codec = SizeCodec;
using camera_codec = CameraCodec;
using camera_facing_codec = CameraFacingCodec;
using overlay_parts_codec = OverlayPartsCodec;

}  // namespace mocap::app::option_values
