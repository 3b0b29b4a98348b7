// The ImGui panels: connection, settings, bone table, status line and help.
#include <imgui.h>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <cstring>

#include "viewer/viewer.h"

namespace mocap::viewer {
namespace {

// Shortest text that reads back as the same float: the value exactly as received.
const char* exact(float v, char (&buf)[32]) {
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf - 1, v);
  *end = '\0';
  (void)ec;
  return buf;
}

const char* overlay_name(OverlayMode m) {
  switch (m) {
    case OverlayMode::None:
      return "none";
    case OverlayMode::Sensor:
      return "sensor ID";
    case OverlayMode::Id:
      return "bone ID";
    case OverlayMode::Name:
      return "name";
  }
  return "?";
}

const char* camera_name(CameraPreset p) {
  switch (p) {
    case CameraPreset::Front:
      return "front";
    case CameraPreset::Side:
      return "side";
    case CameraPreset::Top:
      return "top";
    case CameraPreset::LeftHand:
      return "left hand";
    case CameraPreset::RightHand:
      return "right hand";
  }
  return "?";
}

// The value indices of a joint's rotation and position channels, in channel order.
struct ChannelSlots {
  int rotation[3] = {-1, -1, -1};
  char rotation_axis[3] = {'?', '?', '?'};
  int position[3] = {-1, -1, -1};  // X, Y, Z
};
ChannelSlots slots_of(const Joint& joint) {
  ChannelSlots s;
  int r = 0;
  for (std::size_t k = 0; k < joint.channels.size(); ++k) {
    const Channel c = joint.channels[k];
    const int value = static_cast<int>(joint.first_value + k);
    if (is_rotation(c)) {
      if (r < 3) {
        s.rotation[r] = value;
        s.rotation_axis[r] = "XYZ"[static_cast<int>(axis_of(c))];
        ++r;
      }
    } else {
      s.position[static_cast<int>(axis_of(c))] = value;
    }
  }
  return s;
}

}  // namespace

void Viewer::draw_connection_panel(const ConnectionView& c) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(8, top_margin()), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(side_panel_width(display.x), 0), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Connection", &settings_.panels.connection, panel_window_flags(settings_))) {
    ImGui::End();
    return;
  }
  if (!connection_fields_loaded_) {
    std::snprintf(host_buffer_, sizeof host_buffer_, "%s", c.host.c_str());
    port_value_ = c.port;
    if (!c.record_path.empty())
      std::snprintf(record_buffer_, sizeof record_buffer_, "%s", c.record_path.c_str());
    connection_fields_loaded_ = true;
  }
  const bool live = c.state == ConnectionView::State::Connected ||
                    c.state == ConnectionView::State::Connecting ||
                    c.state == ConnectionView::State::Retrying;
  if (ImGui::InputText("host", host_buffer_, sizeof host_buffer_)) requests_.host = host_buffer_;
  if (ImGui::InputInt("port", &port_value_)) {
    port_value_ = std::clamp(port_value_, 1, 65535);
    requests_.port = port_value_;
  }
  int protocol = c.udp ? 1 : 0;
  if (ImGui::RadioButton("TCP", &protocol, 0)) requests_.udp = false;
  ImGui::SameLine();
  if (ImGui::RadioButton("UDP", &protocol, 1)) requests_.udp = true;
  ImGui::SameLine(0, 20);
  if (!live) {
    if (ImGui::Button("Connect")) requests_.connect = true;
  } else if (ImGui::Button("Disconnect")) {
    requests_.disconnect = true;
  }
  const ImVec4 state_colour =
      c.state == ConnectionView::State::Connected  ? ImVec4(0.4f, 0.9f, 0.4f, 1)
      : c.state == ConnectionView::State::Error    ? ImVec4(1, 0.4f, 0.35f, 1)
      : c.state == ConnectionView::State::Retrying ? ImVec4(1, 0.7f, 0.3f, 1)
                                                   : ImVec4(0.8f, 0.8f, 0.8f, 1);
  ImGui::TextColored(state_colour, "%.*s", static_cast<int>(to_string(c.state).size()),
                     to_string(c.state).data());
  if (!c.available) {
    ImGui::SameLine();
    ImGui::TextDisabled("(no live client in this run)");
  }
  if (!c.error.empty()) ImGui::TextColored(ImVec4(1, 0.4f, 0.35f, 1), "%s", c.error.c_str());
  if (c.available) draw_live_state(c);
  ImGui::Text("%.1f frames/s  %.1f kB/s", c.frames_per_second, c.bytes_per_second / 1000.0);
  if (c.available) draw_network_health(c);
  ImGui::Text("%llu frames, %llu bytes", static_cast<unsigned long long>(c.frames_total),
              static_cast<unsigned long long>(c.bytes_total));
  ImGui::Text("format: %s", c.format.empty() ? "-" : c.format.c_str());
  ImGui::Text("layout: %s", c.layout.empty() ? "-" : c.layout.c_str());
  if (c.bad_frames.empty()) {
    ImGui::TextDisabled("bad frames: none");
  } else {
    ImGui::TextUnformatted("bad frames:");
    for (const auto& [kind, count] : c.bad_frames)
      ImGui::BulletText("%s: %llu", kind.c_str(), static_cast<unsigned long long>(count));
  }
  if (c.avatars.empty()) {
    ImGui::TextDisabled("avatars: none");
  } else {
    ImGui::TextUnformatted("avatars:");
    for (const std::string& a : c.avatars) ImGui::BulletText("%s", a.c_str());
  }
  if (c.available) draw_sensor_flags(c);
  ImGui::InputText("record to", record_buffer_, sizeof record_buffer_);
  if (!c.recording) {
    if (ImGui::Button("Start recording")) {
      requests_.record_start = true;
      requests_.record_path = record_buffer_;
    }
  } else {
    if (ImGui::Button("Stop recording")) requests_.record_stop = true;
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(1, 0.35f, 0.35f, 1), "REC");
  }
  if (c.available) draw_recording_details(c);
  ImGui::End();
}

void Viewer::draw_settings_panel(Scene& scene) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  // Bottom-left, above the status line; the connection panel takes the top-left.
  const float bottom = display.y - 8.0f - (settings_.panels.status ? status_line_height() : 0.0f) -
                       (settings_.panels.timeline ? timeline_height() : 0.0f);
  ImGui::SetNextWindowPos(ImVec2(8, bottom), ImGuiCond_FirstUseEver, ImVec2(0.0f, 1.0f));
  ImGui::SetNextWindowSize(ImVec2(side_panel_width(display.x), 0), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Settings", &settings_.panels.settings, panel_window_flags(settings_))) {
    ImGui::End();
    return;
  }
  char order_name[8];
  std::snprintf(order_name, sizeof order_name, "%.*s",
                static_cast<int>(to_string(settings_.order).size()),
                to_string(settings_.order).data());
  if (ImGui::BeginCombo("rotation order", order_name)) {
    for (EulerOrder o : kAllEulerOrders) {
      char name[8];
      std::snprintf(name, sizeof name, "%.*s", static_cast<int>(to_string(o).size()),
                    to_string(o).data());
      if (ImGui::Selectable(name, o == settings_.order)) {
        settings_.order = o;
        requests_.order = o;
      }
    }
    ImGui::EndCombo();
  }
  int variant = static_cast<int>(settings_.variant);
  if (ImGui::Combo("skeleton", &variant, "Axis Neuron\0Axis Studio\0")) {
    settings_.variant = static_cast<NeuronVariant>(variant);
    requests_.variant = settings_.variant;
  }
  int units = static_cast<int>(settings_.units);
  ImGui::TextUnformatted("units");
  ImGui::SameLine(110);
  ImGui::RadioButton("cm", &units, 0);
  ImGui::SameLine();
  ImGui::RadioButton("m", &units, 1);
  settings_.units = static_cast<Units>(units);
  int overlay = static_cast<int>(settings_.overlay);
  ImGui::TextUnformatted("labels");
  ImGui::SameLine(110);
  ImGui::RadioButton("sensor", &overlay, static_cast<int>(OverlayMode::Sensor));
  ImGui::SameLine();
  ImGui::RadioButton("ID", &overlay, static_cast<int>(OverlayMode::Id));
  ImGui::SameLine();
  ImGui::RadioButton("name", &overlay, static_cast<int>(OverlayMode::Name));
  ImGui::SameLine();
  ImGui::RadioButton("none", &overlay, static_cast<int>(OverlayMode::None));
  settings_.overlay = static_cast<OverlayMode>(overlay);
  ImGui::SetCursorPosX(110);
  ImGui::Checkbox("body", &settings_.overlay_body);
  ImGui::SameLine();
  ImGui::Checkbox("hands", &settings_.overlay_hands);
  ImGui::Separator();
  ImGui::TextUnformatted("camera");
  ImGui::SameLine(110);
  const CameraPreset presets[] = {CameraPreset::Front, CameraPreset::Side, CameraPreset::Top,
                                  CameraPreset::LeftHand, CameraPreset::RightHand};
  const char* labels[] = {"front", "side", "top", "L hand", "R hand"};
  for (int i = 0; i < 5; ++i) {
    if (i) ImGui::SameLine();
    if (ImGui::SmallButton(labels[i])) apply_camera_preset(presets[i], scene);
  }
  ImGui::SetCursorPosX(110);
  ImGui::Checkbox("follow hips", &settings_.follow_hips);
  ImGui::SameLine();
  if (ImGui::SmallButton("frame (F)")) frame_all(scene);
  if (scene.avatars.size() > 1) draw_avatar_settings(scene);
  ImGui::Separator();
  ImGui::Checkbox("connection", &settings_.panels.connection);
  ImGui::SameLine();
  ImGui::Checkbox("bones", &settings_.panels.bones);
  ImGui::SameLine();
  ImGui::Checkbox("status", &settings_.panels.status);
  ImGui::SameLine();
  ImGui::Checkbox("help", &settings_.panels.help);
  ImGui::End();
}

void Viewer::draw_bone_table(Scene& scene) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const float status_h = settings_.panels.status ? status_line_height() : 0.0f;
  const float width = bone_table_width(display.x);
  ImGui::SetNextWindowPos(ImVec2(display.x - width - 8, top_margin()), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(width, display.y - 8 - top_margin() - status_h),
                           ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("Bones", &settings_.panels.bones, panel_window_flags(settings_))) {
    ImGui::End();
    return;
  }
  if (scene.avatars.empty()) {
    ImGui::TextDisabled("no skeleton");
    ImGui::End();
    return;
  }
  if (scene.avatars.size() > 1) {
    for (std::size_t a = 0; a < scene.avatars.size(); ++a) {
      if (a) ImGui::SameLine();
      int sel = scene.selected_avatar;
      if (ImGui::RadioButton(scene.avatars[a].name.c_str(), &sel, static_cast<int>(a)))
        select(scene, sel, -1);
    }
  }
  const int avatar_index =
      std::clamp(scene.selected_avatar, 0, static_cast<int>(scene.avatars.size()) - 1);
  const Avatar& av = scene.avatars[static_cast<std::size_t>(avatar_index)];
  filter_.Draw("filter (name, short name, sensor)", 220.0f);

  // Header names: the rotation channels in order when every joint uses one order.
  // (Worked out here without allocating: this runs every frame.)
  std::optional<EulerOrder> first_order;
  bool one_order = true;
  for (std::size_t j = 0; j < av.skeleton.joints.size(); ++j) {
    const auto o = av.skeleton.rotation_order(j);
    if (!o) continue;
    if (!first_order)
      first_order = o;
    else if (*o != *first_order)
      one_order = false;
  }
  one_order = one_order && first_order.has_value();
  char rot_header[3][16];
  for (int k = 0; k < 3; ++k) {
    if (one_order) {
      Axis axes[3];
      axes_of(*first_order, axes);
      std::snprintf(rot_header[k], sizeof rot_header[k], "%crotation",
                    "XYZ"[static_cast<int>(axes[k])]);
    } else {
      std::snprintf(rot_header[k], sizeof rot_header[k], "rotation %d", k + 1);
    }
  }
  bool any_position = false;
  for (std::size_t row = 0; row < av.row_count(); ++row) {
    const int j = av.joint_of_row(row);
    if (j < 0) continue;
    for (Channel c : av.skeleton.joints[static_cast<std::size_t>(j)].channels)
      any_position |= !is_rotation(c);
  }
  const bool metres = settings_.units == Units::Metres;
  // Live data: a health column (the sensor health check) beside the sensor ID.
  const bool health = av.health_checked && av.alerts.size() == av.skeleton.joints.size();
  const int health_column = 5;
  const int first_value = health ? 6 : 5;  // the first rotation column
  const int columns = first_value + (any_position ? 6 : 3);
  const ImGuiTableFlags flags = ImGuiTableFlags_Sortable | ImGuiTableFlags_RowBg |
                                ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_ScrollY |
                                ImGuiTableFlags_ScrollX | ImGuiTableFlags_Resizable |
                                ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_Reorderable;
  if (ImGui::BeginTable("bone_table", columns, flags)) {
    ImGui::TableSetupScrollFreeze(3, 1);
    ImGui::TableSetupColumn("#", ImGuiTableColumnFlags_DefaultSort);
    ImGui::TableSetupColumn("ID");
    ImGui::TableSetupColumn("name");
    ImGui::TableSetupColumn("short");
    ImGui::TableSetupColumn("sensor");
    if (health) ImGui::TableSetupColumn("health");
    for (int k = 0; k < 3; ++k) ImGui::TableSetupColumn(rot_header[k]);
    if (any_position) {
      ImGui::TableSetupColumn(metres ? "Xposition (m)" : "Xposition");
      ImGui::TableSetupColumn(metres ? "Yposition (m)" : "Yposition");
      ImGui::TableSetupColumn(metres ? "Zposition (m)" : "Zposition");
    }
    ImGui::TableHeadersRow();

    // Rows that pass the filter, then sorted by the clicked column (values re-sort every
    // frame since they change; 59 rows cost nothing).
    table_rows_.clear();
    for (std::size_t row = 0; row < av.row_count(); ++row) {
      const int j = av.joint_of_row(row);
      if (j < 0) continue;
      const JointInfo& ji = av.joints[static_cast<std::size_t>(j)];
      if (filter_.IsActive() &&
          !filter_.PassFilter(av.skeleton.joints[static_cast<std::size_t>(j)].name.c_str()) &&
          !filter_.PassFilter(ji.short_name.c_str()) &&
          !filter_.PassFilter(ji.sensor_label.c_str()))
        continue;
      table_rows_.push_back(static_cast<int>(row));
    }
    if (ImGuiTableSortSpecs* specs = ImGui::TableGetSortSpecs(); specs && specs->SpecsCount > 0) {
      const ImGuiTableColumnSortSpecs& s = specs->Specs[0];
      const int column = s.ColumnIndex;
      const bool descending = s.SortDirection == ImGuiSortDirection_Descending;
      auto value_of = [&](int row, int col) -> float {
        const int j = av.joint_of_row(static_cast<std::size_t>(row));
        const JointInfo& ji = av.joints[static_cast<std::size_t>(j)];
        if (col == 1) return static_cast<float>(ji.bone_id);
        if (col == 4) return ji.sensor_id ? static_cast<float>(ji.sensor_id) : 1e9f;
        if (health && col == health_column)
          return static_cast<float>(av.alerts[static_cast<std::size_t>(j)]);
        if (col >= first_value) {
          const ChannelSlots slots = slots_of(av.skeleton.joints[static_cast<std::size_t>(j)]);
          const int v = col - first_value;
          const int slot = v < 3 ? slots.rotation[v] : slots.position[v - 3];
          if (slot < 0 || av.values.empty()) return -1e9f;
          return av.values[static_cast<std::size_t>(slot)];
        }
        return static_cast<float>(row);
      };
      auto name_of = [&](int row, int col) -> const std::string& {
        const int j = av.joint_of_row(static_cast<std::size_t>(row));
        return col == 2 ? av.skeleton.joints[static_cast<std::size_t>(j)].name
                        : av.joints[static_cast<std::size_t>(j)].short_name;
      };
      // std::sort with the row as tie-break: stable without a temporary buffer.
      std::sort(table_rows_.begin(), table_rows_.end(), [&](int a, int b) {
        if (column == 2 || column == 3) {
          const std::string& na = name_of(a, column);
          const std::string& nb = name_of(b, column);
          if (na != nb) return descending ? nb < na : na < nb;
        } else {
          const float va = value_of(a, column), vb = value_of(b, column);
          if (va != vb) return descending ? vb < va : va < vb;
        }
        return descending ? b < a : a < b;
      });
      specs->SpecsDirty = false;
    }

    char buf[32];
    const bool scroll = scroll_to_selection_;
    scroll_to_selection_ = false;
    ImGuiListClipper clipper;
    clipper.Begin(static_cast<int>(table_rows_.size()));
    // Scrolling to the selection needs its row submitted even when it is off screen.
    int selected_display = -1;
    if (scroll) {
      for (std::size_t i = 0; i < table_rows_.size(); ++i)
        if (av.joint_of_row(static_cast<std::size_t>(table_rows_[i])) == scene.selected_joint)
          selected_display = static_cast<int>(i);
      if (selected_display >= 0)
        clipper.ForceDisplayRangeByIndices(selected_display, selected_display + 1);
    }
    while (clipper.Step()) {
      for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
        const int row = table_rows_[static_cast<std::size_t>(i)];
        const int j = av.joint_of_row(static_cast<std::size_t>(row));
        const Joint& joint = av.skeleton.joints[static_cast<std::size_t>(j)];
        const JointInfo& ji = av.joints[static_cast<std::size_t>(j)];
        const ChannelSlots slots = slots_of(joint);
        const bool selected = avatar_index == scene.selected_avatar && j == scene.selected_joint;
        const JointAlert alert = health ? av.alerts[static_cast<std::size_t>(j)] : JointAlert::None;
        ImGui::TableNextRow();
        if (alert != JointAlert::None)
          ImGui::TableSetBgColor(ImGuiTableBgTarget_RowBg1, alert == JointAlert::Jump
                                                                ? IM_COL32(150, 20, 20, 200)
                                                                : IM_COL32(110, 30, 140, 200));
        ImGui::TableNextColumn();
        std::snprintf(buf, sizeof buf, "%d##row%d", row, row);
        if (ImGui::Selectable(buf, selected, ImGuiSelectableFlags_SpanAllColumns)) {
          scene.selected_avatar = avatar_index;
          scene.selected_joint = selected ? -1 : j;
        }
        if (scroll && i == selected_display) ImGui::SetScrollHereY(0.5f);
        ImGui::TableNextColumn();
        ImGui::Text("%d", ji.bone_id);
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(joint.name.c_str());
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(ji.short_name.c_str());
        ImGui::TableNextColumn();
        if (ji.sensor_id)
          ImGui::TextUnformatted(ji.sensor_label.c_str());
        else
          ImGui::TextDisabled("-");
        if (health) {
          ImGui::TableNextColumn();
          if (alert == JointAlert::Jump)
            ImGui::TextColored(ImVec4(1, 0.45f, 0.45f, 1), "JUMP");
          else if (alert == JointAlert::Frozen)
            ImGui::TextColored(ImVec4(0.95f, 0.55f, 1, 1), "FROZEN");
          else
            ImGui::TextDisabled("ok");
        }
        for (int k = 0; k < 3; ++k) {
          ImGui::TableNextColumn();
          const int slot = slots.rotation[k];
          if (slot < 0) {
            ImGui::TextDisabled("-");
          } else if (av.values.empty()) {
            ImGui::TextDisabled("0 (rest)");
          } else if (one_order) {
            ImGui::TextUnformatted(exact(av.values[static_cast<std::size_t>(slot)], buf));
          } else {
            ImGui::Text("%c %s", slots.rotation_axis[k],
                        exact(av.values[static_cast<std::size_t>(slot)], buf));
          }
        }
        if (any_position) {
          for (int k = 0; k < 3; ++k) {
            ImGui::TableNextColumn();
            const int slot = slots.position[k];
            if (slot < 0 || av.values.empty()) {
              ImGui::TextDisabled("-");
            } else {
              const float v = av.values[static_cast<std::size_t>(slot)];
              ImGui::TextUnformatted(exact(metres ? v / 100.0f : v, buf));
            }
          }
        }
      }
    }
    ImGui::EndTable();
  }
  ImGui::End();
}

float Viewer::status_line_height() {
  return ImGui::GetFrameHeight() + 8.0f;
}

void Viewer::draw_status_line(const Scene& scene) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const float h = status_line_height();
  ImGui::SetNextWindowPos(ImVec2(0, display.y - h), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(display.x, h), ImGuiCond_Always);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                 ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav |
                                 ImGuiWindowFlags_NoBringToFrontOnFocus;
  if (ImGui::Begin("##status", nullptr, flags)) {
    char timing[64];
    if (settings_.deterministic)
      std::snprintf(timing, sizeof timing, "fixed clock 60 fps");
    else
      std::snprintf(timing, sizeof timing, "%.1f fps  %.2f ms", 1.0 / smoothed_dt_,
                    smoothed_dt_ * 1000.0);
    std::size_t joints = 0;
    for (const Avatar& av : scene.avatars) joints += av.skeleton.joints.size();
    ImGui::Text("%s", scene.source.c_str());
    if (scene.frame_count > 0) {
      ImGui::SameLine();
      ImGui::Text("| frame %zu/%zu %s", scene.frame_index, scene.frame_count,
                  scene.playing ? "playing" : "paused");
    }
    ImGui::SameLine();
    ImGui::Text("| %s | camera %s%s | labels %s | %zu avatar%s, %zu joints", timing,
                camera_name(settings_.camera), settings_.follow_hips ? " (follow)" : "",
                overlay_name(settings_.overlay), scene.avatars.size(),
                scene.avatars.size() == 1 ? "" : "s", joints);
    if (scene.selected_joint >= 0 && !scene.avatars.empty()) {
      const Avatar& av = scene.avatars[static_cast<std::size_t>(
          std::clamp(scene.selected_avatar, 0, static_cast<int>(scene.avatars.size()) - 1))];
      if (scene.selected_joint < static_cast<int>(av.skeleton.joints.size())) {
        ImGui::SameLine();
        ImGui::Text(
            "| selected %s",
            av.skeleton.joints[static_cast<std::size_t>(scene.selected_joint)].name.c_str());
      }
    }
  }
  ImGui::End();
}

void Viewer::draw_help_panel() {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_FirstUseEver,
                          ImVec2(0.5f, 0.5f));
  if (!ImGui::Begin("Help", &settings_.panels.help,
                    panel_window_flags(settings_) | ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::End();
    return;
  }
  static constexpr const char* kShortcuts[][2] = {
      {"left drag", "rotate the camera"},
      {"right / middle drag", "pan"},
      {"wheel", "zoom"},
      {"left click", "select the bone under the mouse (and its table row)"},
      {"F", "frame the skeleton"},
      {"1 / 2 / 3", "front / side / top view"},
      {"4 or L / 5 or R", "left hand / right hand close-up"},
      {"H", "follow the hips on / off"},
      {"N", "cycle labels: sensor ID, bone ID, name, none"},
      {"C / S / B / T", "connection / settings / bones / status panel"},
      {"F1 or /", "this help"},
      {"Space", "pause / play (file playback)"},
      {"Left / Right", "previous / next frame (hold to repeat)"},
      {"Home / End", "go to the in / out frame"},
      {"I / O", "set the in / out frame to the current frame"},
      {"Ctrl+O", "open a .bvh file (or drop one on the window)"},
      {"F12", "save a screenshot (mocap-viewer-NNN.png)"},
      {"Esc", "clear the selection"},
      {"Q", "quit"},
  };
  if (ImGui::BeginTable("help_table", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
    for (const auto& [keys, action] : kShortcuts) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(keys);
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(action);
    }
    ImGui::EndTable();
  }
  ImGui::TextDisabled("Mouse and keys reach the camera only when no panel has focus.");
  ImGui::End();
}

}  // namespace mocap::viewer
