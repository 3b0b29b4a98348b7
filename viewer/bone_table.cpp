// The bone table: every bone of the selected avatar, its IDs, sensor, health and its values
// exactly as received; filtered by name, sorted by any column, scrolled to the selection.
#include <imgui.h>

#include <algorithm>
#include <charconv>
#include <cstdio>

#include "viewer/panels.h"

namespace mocap::viewer {
namespace {

// Shortest text that reads back as the same float: the value exactly as received.
const char* exact(float v, char (&buf)[32]) {
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf - 1, v);
  *end = '\0';
  (void)ec;
  return buf;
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

constexpr int kHealthColumn = 5;

// Header names: the rotation channels in order when every joint uses one order.
BoneTable::Shape shape_of(const Avatar& av, bool metres) {
  BoneTable::Shape shape;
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
  shape.one_order = one_order && first_order.has_value();
  for (int k = 0; k < 3; ++k) {
    if (shape.one_order) {
      Axis axes[3];
      axes_of(*first_order, axes);
      std::snprintf(shape.rotation_header[k], sizeof shape.rotation_header[k], "%crotation",
                    "XYZ"[static_cast<int>(axes[k])]);
    } else {
      std::snprintf(shape.rotation_header[k], sizeof shape.rotation_header[k], "rotation %d",
                    k + 1);
    }
  }
  for (std::size_t row = 0; row < av.row_count(); ++row) {
    const int j = av.joint_of_row(row);
    if (j < 0) continue;
    for (Channel c : av.skeleton.joints[static_cast<std::size_t>(j)].channels)
      shape.any_position |= !is_rotation(c);
  }
  shape.metres = metres;
  shape.health = av.health_checked && av.alerts.size() == av.skeleton.joints.size();
  shape.first_value = shape.health ? 6 : 5;
  shape.columns = shape.first_value + (shape.any_position ? 6 : 3);
  return shape;
}

void setup_columns(const BoneTable::Shape& shape) {
  ImGui::TableSetupScrollFreeze(3, 1);
  ImGui::TableSetupColumn("#", ImGuiTableColumnFlags_DefaultSort);
  ImGui::TableSetupColumn("ID");
  ImGui::TableSetupColumn("name");
  ImGui::TableSetupColumn("short");
  ImGui::TableSetupColumn("sensor");
  if (shape.health) ImGui::TableSetupColumn("health");
  for (int k = 0; k < 3; ++k) ImGui::TableSetupColumn(shape.rotation_header[k]);
  if (shape.any_position) {
    ImGui::TableSetupColumn(shape.metres ? "Xposition (m)" : "Xposition");
    ImGui::TableSetupColumn(shape.metres ? "Yposition (m)" : "Yposition");
    ImGui::TableSetupColumn(shape.metres ? "Zposition (m)" : "Zposition");
  }
  ImGui::TableHeadersRow();
}

// The cells after the names: health, rotations, positions.
void draw_value_cells(const Avatar& av, const Joint& joint, JointAlert alert,
                      const BoneTable::Shape& shape) {
  char buf[32];
  const ChannelSlots slots = slots_of(joint);
  if (shape.health) {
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
    } else if (shape.one_order) {
      ImGui::TextUnformatted(exact(av.values[static_cast<std::size_t>(slot)], buf));
    } else {
      ImGui::Text("%c %s", slots.rotation_axis[k],
                  exact(av.values[static_cast<std::size_t>(slot)], buf));
    }
  }
  if (!shape.any_position) return;
  for (int k = 0; k < 3; ++k) {
    ImGui::TableNextColumn();
    const int slot = slots.position[k];
    if (slot < 0 || av.values.empty()) {
      ImGui::TextDisabled("-");
    } else {
      const float v = av.values[static_cast<std::size_t>(slot)];
      ImGui::TextUnformatted(exact(shape.metres ? v / 100.0f : v, buf));
    }
  }
}

}  // namespace

void BoneTable::draw(PanelContext& ctx) {
  Scene& scene = ctx.scene;
  if (ctx.layout.bones.empty()) return;
  if (!begin_docked("Bones", &ctx.settings.panels.bones, ctx.layout.bones)) {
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
      if (ImGui::RadioButton(scene.avatars[a].name.c_str(), &sel, static_cast<int>(a))) {
        select_joint(scene, sel, -1);
        reveal_selection();
      }
    }
  }
  const int avatar_index =
      std::clamp(scene.selected_avatar, 0, static_cast<int>(scene.avatars.size()) - 1);
  const Avatar& av = scene.avatars[static_cast<std::size_t>(avatar_index)];
  filter_.Draw("filter (name, short name, sensor)", 220.0f);
  const Shape shape = shape_of(av, ctx.settings.units == Units::Metres);
  const ImGuiTableFlags flags = ImGuiTableFlags_Sortable | ImGuiTableFlags_RowBg |
                                ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_ScrollY |
                                ImGuiTableFlags_ScrollX | ImGuiTableFlags_Resizable |
                                ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_Reorderable;
  if (ImGui::BeginTable("bone_table", shape.columns, flags)) {
    setup_columns(shape);
    collect_rows(av);
    sort_rows(av, shape);
    draw_rows(ctx, av, avatar_index, shape);
    ImGui::EndTable();
  }
  ImGui::End();
}

void BoneTable::collect_rows(const Avatar& av) {
  rows_.clear();
  for (std::size_t row = 0; row < av.row_count(); ++row) {
    const int j = av.joint_of_row(row);
    if (j < 0) continue;
    const JointInfo& ji = av.joints[static_cast<std::size_t>(j)];
    if (filter_.IsActive() &&
        !filter_.PassFilter(av.skeleton.joints[static_cast<std::size_t>(j)].name.c_str()) &&
        !filter_.PassFilter(ji.short_name.c_str()) && !filter_.PassFilter(ji.sensor_label.c_str()))
      continue;
    rows_.push_back(static_cast<int>(row));
  }
}

// Sorted by the clicked column (values re-sort every frame since they change; 59 rows cost
// nothing).
void BoneTable::sort_rows(const Avatar& av, const Shape& shape) {
  ImGuiTableSortSpecs* specs = ImGui::TableGetSortSpecs();
  if (!specs || specs->SpecsCount <= 0) return;
  const ImGuiTableColumnSortSpecs& s = specs->Specs[0];
  const int column = s.ColumnIndex;
  const bool descending = s.SortDirection == ImGuiSortDirection_Descending;
  auto value_of = [&](int row, int col) -> float {
    const int j = av.joint_of_row(static_cast<std::size_t>(row));
    const JointInfo& ji = av.joints[static_cast<std::size_t>(j)];
    if (col == 1) return static_cast<float>(ji.bone_id);
    if (col == 4) return ji.sensor_id ? static_cast<float>(ji.sensor_id) : 1e9f;
    if (shape.health && col == kHealthColumn)
      return static_cast<float>(av.alerts[static_cast<std::size_t>(j)]);
    if (col >= shape.first_value) {
      const ChannelSlots slots = slots_of(av.skeleton.joints[static_cast<std::size_t>(j)]);
      const int v = col - shape.first_value;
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
  std::sort(rows_.begin(), rows_.end(), [&](int a, int b) {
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

void BoneTable::draw_rows(PanelContext& ctx, const Avatar& av, int avatar_index,
                          const Shape& shape) {
  Scene& scene = ctx.scene;
  char buf[32];
  const bool scroll = scroll_to_selection_;
  scroll_to_selection_ = false;
  ImGuiListClipper clipper;
  clipper.Begin(static_cast<int>(rows_.size()));
  // Scrolling to the selection needs its row submitted even when it is off screen.
  int selected_display = -1;
  if (scroll) {
    for (std::size_t i = 0; i < rows_.size(); ++i)
      if (av.joint_of_row(static_cast<std::size_t>(rows_[i])) == scene.selected_joint)
        selected_display = static_cast<int>(i);
    if (selected_display >= 0)
      clipper.ForceDisplayRangeByIndices(selected_display, selected_display + 1);
  }
  while (clipper.Step()) {
    for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
      const int row = rows_[static_cast<std::size_t>(i)];
      const int j = av.joint_of_row(static_cast<std::size_t>(row));
      const Joint& joint = av.skeleton.joints[static_cast<std::size_t>(j)];
      const JointInfo& ji = av.joints[static_cast<std::size_t>(j)];
      const bool selected = avatar_index == scene.selected_avatar && j == scene.selected_joint;
      const JointAlert alert =
          shape.health ? av.alerts[static_cast<std::size_t>(j)] : JointAlert::None;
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
      draw_value_cells(av, joint, alert, shape);
    }
  }
}

}  // namespace mocap::viewer
