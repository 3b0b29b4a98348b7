// settings.ini in mocap-viewer's run: which file a run uses (none for screenshots), the
// settings as defaults under the command line (an option given explicitly wins), and the
// settings a window session ends with, saved on exit.
#pragma once
#include <filesystem>
#include <optional>
#include <string>

#include "app/playback_source.h"
#include "app/viewer_options.h"
#include "app/settings.h"
#include "viewer/viewer_types.h"

namespace mocap::app {

// The settings file this run reads and saves: --config PATH, else the default
// (stream/settings.h); none with --no-config, for --screenshot or --headless (an image must
// follow from its command line alone), or when no config directory is known.
std::optional<std::filesystem::path> settings_path_for(const ViewerOptions& options);

// Loads `path` (warnings to stderr, "mocap-viewer: settings.ini:3: ...") and returns it.
Settings load_session_settings(const std::filesystem::path& path);

// Copies the settings into every option the command line did not give: order, variant,
// overlay, overlay parts, units, panels, speed, loop, interpolation.
void apply_settings_to_options(const Settings& settings, ViewerOptions& options);

// The connection fields the Connection panel starts with (host, port, protocol).
void apply_settings_to_connection(const Settings& settings, viewer::ConnectionView& connection);

// "connection,settings,..." for a PanelSet, and back as Settings::panels.
std::string panels_to_list(const viewer::PanelSet& panels);

// `base` updated with what the session ended with: the viewer's settings (order, variant,
// overlay, units, panels, recent files), playback speed / loop / interpolation, and the
// connection fields.
Settings settings_from_session(Settings base, const viewer::ViewerSettings& view,
                               const PlaybackSource& playback,
                               const viewer::ConnectionView& connection);

}  // namespace mocap::app
