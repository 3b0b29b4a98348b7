// The bone table: every bone of the selected avatar, its IDs, sensor, health and its values
// in fixed point (as received, or the file's frame the clock stands on); filtered by name,
// sorted by any column, scrolled to the selection; generic skeletons by full name only.
#include <imgui.h>
#include <imgui_internal.h>  // TableSetColumnWidth: the name column follows the panel

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "viewer/number_format.h"
#include "viewer/panels/bone_table.h"

namespace mocap::viewer {
namespace {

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

void add_column(BoneTable::Shape& shape, BoneTable::Column kind, int axis = 0) {
  shape.kind[shape.columns] = kind;
  shape.axis[shape.columns] = axis;
  ++shape.columns;
}

// One order for every joint, or none.
std::optional<EulerOrder> common_order(const Skeleton& skeleton) {
  std::optional<EulerOrder> first;
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    const auto o = skeleton.rotation_order(j);
    if (!o) continue;
    if (!first)
      first = o;
    else if (*o != *first)
      return std::nullopt;
  }
  return first;
}

// The columns: a Neuron skeleton's IDs, short names and sensors, or a generic one's names
// alone; health when checked; the rotations; the positions when any joint has them.
BoneTable::Shape shape_of(const Avatar& av, const ViewerSettings& settings) {
  using Column = BoneTable::Column;
  BoneTable::Shape shape;
  shape.neuron = av.neuron.has_value();
  const std::optional<EulerOrder> order = common_order(av.skeleton);
  shape.one_order = order.has_value();
  Axis axes[3] = {Axis::X, Axis::Y, Axis::Z};
  if (order) axes_of(*order, axes);
  for (int k = 0; k < 3; ++k) {
    // Short headers ("Zrot", not "Zrotation"): the room goes to the names.
    if (shape.one_order)
      std::snprintf(shape.rotation_header[k], sizeof shape.rotation_header[k], "%crot",
                    "XYZ"[static_cast<int>(axes[k])]);
    else
      std::snprintf(shape.rotation_header[k], sizeof shape.rotation_header[k], "rot %d", k + 1);
  }
  for (std::size_t row = 0; row < av.row_count(); ++row) {
    const int j = av.joint_of_row(row);
    if (j < 0) continue;
    for (Channel c : av.skeleton.joints[static_cast<std::size_t>(j)].channels)
      shape.any_position |= !is_rotation(c);
  }
  const bool metres = settings.units == Units::Metres;
  for (int k = 0; k < 3; ++k)
    std::snprintf(shape.position_header[k], sizeof shape.position_header[k], "%cpos", "XYZ"[k]);
  // Degrees and centimetres at the chosen precision; metres two digits more (the same step).
  shape.rotation_decimals = settings.decimals;
  shape.position_decimals = settings.decimals + (metres ? 2 : 0);
  shape.position_factor = av.unit_scale / (metres ? 100.0f : 1.0f);
  shape.health = av.health_checked && av.alerts.size() == av.skeleton.joints.size();
  add_column(shape, Column::Row);
  if (shape.neuron) add_column(shape, Column::Id);
  add_column(shape, Column::Name);
  if (shape.neuron) {
    add_column(shape, Column::Short);
    add_column(shape, Column::Sensor);
  }
  if (shape.health) add_column(shape, Column::Health);
  for (int k = 0; k < 3; ++k) add_column(shape, Column::Rotation, k);
  if (shape.any_position)
    for (int k = 0; k < 3; ++k) add_column(shape, Column::Position, k);
  return shape;
}

// The slot of a rotation or position column's value for a joint; -1: the joint has none.
int slot_of(const ChannelSlots& slots, BoneTable::Column kind, int axis) {
  return kind == BoneTable::Column::Rotation ? slots.rotation[axis] : slots.position[axis];
}

// The widest a value column gets: its header or a three-digit value at its precision.
float value_column_width(const char* header, int decimals) {
  char buf[kFixedTextSize];
  const std::string_view sample = format_fixed(-888.888888f, decimals, buf);
  // ImGui 1.86 keeps room for the sort arrow in every sortable header.
  const float arrow = std::floor(ImGui::GetFontSize() * 0.65f + ImGui::GetStyle().FramePadding.x);
  return std::max(ImGui::CalcTextSize(header).x + arrow,
                  ImGui::CalcTextSize(sample.data(), sample.data() + sample.size()).x);
}

// Right-aligned in its cell, so that the points of fixed-point values line up.
void text_right(std::string_view text) {
  const float w = ImGui::CalcTextSize(text.data(), text.data() + text.size()).x;
  const float room = ImGui::GetContentRegionAvail().x;
  if (room > w) ImGui::SetCursorPosX(ImGui::GetCursorPosX() + room - w);
  ImGui::TextUnformatted(text.data(), text.data() + text.size());
}

// A generic joint's full name, elided in the middle to its cell, the whole on hover.
void draw_name_cell(const std::string& name) {
  char buf[256];
  const std::string_view shown = elide_middle(
      name, ImGui::GetContentRegionAvail().x,
      [](std::string_view t) { return ImGui::CalcTextSize(t.data(), t.data() + t.size()).x; }, buf,
      sizeof buf);
  ImGui::TextUnformatted(shown.data(), shown.data() + shown.size());
  if (shown.size() != name.size() && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", name.c_str());
}

// The cells after the names: health, rotations, positions.
void draw_value_cells(const Avatar& av, const Joint& joint, JointAlert alert,
                      const BoneTable::Shape& shape) {
  using Column = BoneTable::Column;
  char buf[kFixedTextSize];
  char cell[kFixedTextSize + 4];
  const ChannelSlots slots = slots_of(joint);
  for (int col = 0; col < shape.columns; ++col) {
    const Column kind = shape.kind[col];
    if (kind == Column::Health) {
      ImGui::TableSetColumnIndex(col);
      if (alert == JointAlert::Jump)
        ImGui::TextColored(ImVec4(1, 0.45f, 0.45f, 1), "JUMP");
      else if (alert == JointAlert::Frozen)
        ImGui::TextColored(ImVec4(0.95f, 0.55f, 1, 1), "FROZEN");
      else
        ImGui::TextDisabled("ok");
      continue;
    }
    if (kind != Column::Rotation && kind != Column::Position) continue;
    ImGui::TableSetColumnIndex(col);
    const int axis = shape.axis[col];
    const int slot = slot_of(slots, kind, axis);
    if (slot < 0) {
      ImGui::TextDisabled("-");
    } else if (av.values.empty()) {  // the rest pose (no data yet): zero rotations, greyed
      ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
      text_right(kind == Column::Rotation ? format_fixed(0.0f, shape.rotation_decimals, buf)
                                          : std::string_view("-"));
      ImGui::PopStyleColor();
    } else if (kind == Column::Rotation) {
      const std::string_view v =
          format_fixed(av.values[static_cast<std::size_t>(slot)], shape.rotation_decimals, buf);
      if (shape.one_order) {
        text_right(v);
      } else {  // the axis beside the value: the columns mix orders
        const int n = std::snprintf(cell, sizeof cell, "%c %s", slots.rotation_axis[axis], buf);
        text_right(std::string_view(cell, static_cast<std::size_t>(std::max(n, 0))));
      }
    } else {
      const float value = av.values[static_cast<std::size_t>(slot)] * shape.position_factor;
      text_right(format_fixed(value, shape.position_decimals, buf));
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
  // The whole width, the words as a hint inside it: a narrow column cuts nothing off.
  ImGui::SetNextItemWidth(-1.0f);
  if (ImGui::InputTextWithHint("##filter",
                               av.neuron ? "filter: name, short name, sensor" : "filter: name",
                               filter_.InputBuf, IM_ARRAYSIZE(filter_.InputBuf)))
    filter_.Build();
  const Shape shape = shape_of(av, ctx.settings);
  ImGui::SameLine();
  ImGui::TextDisabled(shape.any_position ? "| degrees, %s" : "| degrees",
                      ctx.settings.units == Units::Metres ? "m" : "cm");
  const ImGuiTableFlags flags = ImGuiTableFlags_Sortable | ImGuiTableFlags_RowBg |
                                ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_ScrollY |
                                ImGuiTableFlags_ScrollX | ImGuiTableFlags_Resizable |
                                ImGuiTableFlags_SizingFixedFit | ImGuiTableFlags_Reorderable;
  // One table per shape and precision: each keeps its own column widths and order.
  char id[32];
  std::snprintf(id, sizeof id, "bone_table_%s_%d%d", shape.neuron ? "neuron" : "generic",
                shape.rotation_decimals, shape.position_decimals);
  const float room = ImGui::GetContentRegionAvail().x - ImGui::GetStyle().ScrollbarSize;
  if (ImGui::BeginTable(id, shape.columns, flags)) {
    setup_columns(av, shape, room);
    collect_rows(av);
    sort_rows(av, shape);
    draw_rows(ctx, av, avatar_index, shape);
    ImGui::EndTable();
  }
  ImGui::End();
}

void BoneTable::setup_columns(const Avatar& av, const Shape& shape, float room) {
  ImGui::TableSetupScrollFreeze(shape.neuron ? 3 : 2, 1);
  const float pad = ImGui::GetStyle().CellPadding.x * 2.0f + 1.0f;  // both sides, a border
  // A generic skeleton's names, whole when the panel has room (else elided in the middle):
  // the room is what the value columns leave.
  float names = 0.0f;
  if (!shape.neuron)
    for (const Joint& j : av.skeleton.joints)
      names = std::max(names, ImGui::CalcTextSize(j.name.c_str()).x);
  float values = 0.0f;  // what the other columns take
  int name_column = 0;
  for (int col = 0; col < shape.columns; ++col) {
    const int axis = shape.axis[col];
    switch (shape.kind[col]) {
      case Column::Row: {
        const float w = value_column_width("#", 0);
        values += w + pad;
        ImGui::TableSetupColumn(
            "#", ImGuiTableColumnFlags_DefaultSort | ImGuiTableColumnFlags_WidthFixed, w);
        break;
      }
      case Column::Id:
        ImGui::TableSetupColumn("ID");
        break;
      case Column::Name:
        name_column = col;
        if (shape.neuron)
          ImGui::TableSetupColumn("name");
        else  // its width is set below, once the value columns are known
          ImGui::TableSetupColumn("name", ImGuiTableColumnFlags_WidthFixed, names);
        break;
      case Column::Short:
        ImGui::TableSetupColumn("short");
        break;
      case Column::Sensor:
        ImGui::TableSetupColumn("sensor");
        break;
      case Column::Health:
        ImGui::TableSetupColumn("health");
        break;
      case Column::Rotation: {
        const float w = value_column_width(shape.rotation_header[axis],
                                           shape.rotation_decimals + (shape.one_order ? 0 : 1));
        values += w + pad;
        ImGui::TableSetupColumn(shape.rotation_header[axis], ImGuiTableColumnFlags_WidthFixed, w);
        break;
      }
      case Column::Position: {
        const float w = value_column_width(shape.position_header[axis], shape.position_decimals);
        values += w + pad;
        ImGui::TableSetupColumn(shape.position_header[axis], ImGuiTableColumnFlags_WidthFixed, w);
        break;
      }
    }
  }
  if (!shape.neuron) {
    // The panel's width changes with the window: the names take what the values leave.
    const float width = std::max(80.0f, std::min(names, room - values - pad));
    // (Not on the table's first frame: ImGui sizes it from the setup width then.)
    if (std::abs(width - name_width_) > 0.5f && ImGui::GetCurrentTable()->MinColumnWidth > 0.0f) {
      ImGui::TableSetColumnWidth(name_column, width);
      name_width_ = width;
    }
  }
  ImGui::TableHeadersRow();
}

void BoneTable::collect_rows(const Avatar& av) {
  rows_.clear();
  for (std::size_t row = 0; row < av.row_count(); ++row) {
    const int j = av.joint_of_row(row);
    if (j < 0) continue;
    const JointInfo& ji = av.joints[static_cast<std::size_t>(j)];
    if (filter_.IsActive() &&
        !filter_.PassFilter(av.skeleton.joints[static_cast<std::size_t>(j)].name.c_str()) &&
        !(av.neuron && (filter_.PassFilter(ji.short_name.c_str()) ||
                        filter_.PassFilter(ji.sensor_label.c_str()))))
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
  if (s.ColumnIndex < 0 || s.ColumnIndex >= shape.columns) return;
  const Column kind = shape.kind[s.ColumnIndex];
  const int axis = shape.axis[s.ColumnIndex];
  const bool descending = s.SortDirection == ImGuiSortDirection_Descending;
  auto value_of = [&](int row) -> float {
    const int j = av.joint_of_row(static_cast<std::size_t>(row));
    const JointInfo& ji = av.joints[static_cast<std::size_t>(j)];
    switch (kind) {
      case Column::Id:
        return static_cast<float>(ji.bone_id);
      case Column::Sensor:
        return ji.sensor_id ? static_cast<float>(ji.sensor_id) : 1e9f;
      case Column::Health:
        return static_cast<float>(av.alerts[static_cast<std::size_t>(j)]);
      case Column::Rotation:
      case Column::Position: {
        const int slot =
            slot_of(slots_of(av.skeleton.joints[static_cast<std::size_t>(j)]), kind, axis);
        if (slot < 0 || av.values.empty()) return -1e9f;
        return av.values[static_cast<std::size_t>(slot)];
      }
      default:
        return static_cast<float>(row);
    }
  };
  auto name_of = [&](int row) -> const std::string& {
    const int j = av.joint_of_row(static_cast<std::size_t>(row));
    return kind == Column::Name ? av.skeleton.joints[static_cast<std::size_t>(j)].name
                                : av.joints[static_cast<std::size_t>(j)].short_name;
  };
  // std::sort with the row as tie-break: stable without a temporary buffer.
  std::sort(rows_.begin(), rows_.end(), [&](int a, int b) {
    if (kind == Column::Name || kind == Column::Short) {
      const std::string& na = name_of(a);
      const std::string& nb = name_of(b);
      if (na != nb) return descending ? nb < na : na < nb;
    } else {
      const float va = value_of(a), vb = value_of(b);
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
      ImGui::TableSetColumnIndex(0);
      std::snprintf(buf, sizeof buf, "%d##row%d", row, row);
      if (ImGui::Selectable(buf, selected, ImGuiSelectableFlags_SpanAllColumns)) {
        scene.selected_avatar = avatar_index;
        scene.selected_joint = selected ? -1 : j;
      }
      if (scroll && i == selected_display) ImGui::SetScrollHereY(0.5f);
      for (int col = 1; col < shape.columns; ++col) {
        switch (shape.kind[col]) {
          case Column::Id:
            ImGui::TableSetColumnIndex(col);
            ImGui::Text("%d", ji.bone_id);
            break;
          case Column::Name:
            ImGui::TableSetColumnIndex(col);
            if (shape.neuron)
              ImGui::TextUnformatted(joint.name.c_str());
            else
              draw_name_cell(joint.name);
            break;
          case Column::Short:
            ImGui::TableSetColumnIndex(col);
            ImGui::TextUnformatted(ji.short_name.c_str());
            break;
          case Column::Sensor:
            ImGui::TableSetColumnIndex(col);
            if (ji.sensor_id)
              ImGui::TextUnformatted(ji.sensor_label.c_str());
            else
              ImGui::TextDisabled("-");
            break;
          default:
            break;
        }
      }
      draw_value_cells(av, joint, alert, shape);
    }
  }
}

}  // namespace mocap::viewer
