// settings.ini <-> the command line and the viewer's settings (see the header).
#include "app/session_settings.h"

#include <cstdio>

namespace mocap::app {

std::optional<std::filesystem::path> settings_path_for(const ViewerOptions& o) {
  if (o.no_config || o.headless || !o.screenshot.empty()) return std::nullopt;
  if (!o.config.empty()) return std::filesystem::path(o.config);
  if (config_dir().empty()) return std::nullopt;
  return default_settings_path();
}

Settings load_session_settings(const std::filesystem::path& path) {
  SettingsLoad load = load_settings(path);
  for (const std::string& w : load.warnings) std::fprintf(stderr, "mocap-viewer: %s\n", w.c_str());
  return std::move(load.settings);
}

void apply_settings_to_options(const Settings& s, ViewerOptions& o) {
  if (!o.was_given("order")) o.order = std::string(to_string(s.rotation_order));
  if (!o.was_given("variant"))
    o.variant = s.variant == NeuronVariant::AxisStudio ? "axis-studio" : "axis-neuron";
  if (!o.was_given("overlay")) o.overlay = s.overlay;
  if (!o.was_given("overlay-parts")) o.overlay_parts = s.overlay_parts;
  if (!o.was_given("units")) o.units = s.units;
  if (!o.was_given("panels") && !s.panels.empty()) {
    std::string list;
    for (const std::string& p : s.panels) {
      if (!list.empty()) list += ',';
      list += p;
    }
    o.panels = list;
  }
  if (!o.was_given("speed")) o.speed = s.playback_speed;
  if (!o.was_given("loop")) o.loop = s.loop;
  if (!o.was_given("interp")) o.interp = std::string(to_string(s.interpolation));
}

void apply_settings_to_connection(const Settings& s, viewer::ConnectionView& c) {
  c.host = s.host;
  c.port = s.port;
  c.udp = s.protocol == Protocol::Udp;
}

std::string panels_to_list(const viewer::PanelSet& p) {
  std::string list;
  auto add = [&](bool on, const char* name) {
    if (!on) return;
    if (!list.empty()) list += ',';
    list += name;
  };
  add(p.connection, "connection");
  add(p.settings, "settings");
  add(p.bones, "bones");
  add(p.status, "status");
  add(p.help, "help");
  add(p.timeline, "timeline");
  add(p.curves, "curves");
  add(p.menu, "menu");
  return list.empty() ? "none" : list;
}

Settings settings_from_session(Settings s, const viewer::ViewerSettings& v,
                               const PlaybackSource& playback,
                               const viewer::ConnectionView& connection) {
  s.rotation_order = v.order;
  s.variant = v.variant;
  s.units = v.units == viewer::Units::Metres ? "m" : "cm";
  s.overlay = v.overlay == viewer::OverlayMode::Sensor ? "sensor"
              : v.overlay == viewer::OverlayMode::Id   ? "id"
              : v.overlay == viewer::OverlayMode::Name ? "name"
                                                       : "none";
  s.overlay_parts = v.overlay_body && !v.overlay_hands   ? "body"
                    : !v.overlay_body && v.overlay_hands ? "hands"
                                                         : "all";
  s.panels.clear();
  const std::string list = panels_to_list(v.panels);
  for (std::size_t pos = 0; pos <= list.size();) {
    const std::size_t comma = std::min(list.find(',', pos), list.size());
    s.panels.push_back(list.substr(pos, comma - pos));
    pos = comma + 1;
  }
  s.playback_speed = playback.clock().speed();
  s.loop = playback.clock().loop();
  s.interpolation = playback.interpolation;
  s.recent_files = v.recent_files;
  if (s.recent_files.size() > Settings::kMaxRecentFiles)
    s.recent_files.resize(Settings::kMaxRecentFiles);
  if (!connection.host.empty()) s.host = connection.host;
  if (connection.port >= 1 && connection.port <= 65535) s.port = connection.port;
  s.protocol = connection.udp ? Protocol::Udp : Protocol::Tcp;
  return s;
}

}  // namespace mocap::app
