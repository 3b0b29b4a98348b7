// The bone table: every bone of the selected avatar with its values as received (live) or
// as in the file (the frame the clock stands on), in fixed point at the chosen precision;
// filtered, sortable by any column, scrolled to the selection. A Neuron skeleton shows its
// bone IDs, short names and sensors; a generic one only its full names (elided in the
// middle, with a tooltip, when the panel is too narrow).
#pragma once
#include <imgui.h>

#include <cstdint>
#include <vector>

#include "viewer/panels/panel.h"

namespace mocap::viewer {

class BoneTable {
 public:
  BoneTable() { rows_.reserve(512); }
  void draw(PanelContext& ctx);
  void reveal_selection() { scroll_to_selection_ = true; }

  enum class Column : std::uint8_t { Row, Id, Name, Short, Sensor, Health, Rotation, Position };
  static constexpr int kMaxColumns = 12;
  // The columns for one avatar's skeleton (worked out every frame without allocating).
  struct Shape {
    bool neuron = true;      // bone IDs, short names, sensor IDs
    bool one_order = false;  // every joint rotates in one order: named rotation columns
    char rotation_header[3][16] = {};
    char position_header[3][24] = {};
    bool any_position = false;
    bool health = false;  // live data: a health column beside the sensor ID
    int columns = 0;
    Column kind[kMaxColumns] = {};
    int axis[kMaxColumns] = {};  // rotation / position columns: which of the three
    int rotation_decimals = 2, position_decimals = 2;
    float position_factor = 1.0f;  // data units -> the units shown
  };

 private:
  void collect_rows(const Avatar& av);
  void sort_rows(const Avatar& av, const Shape& shape);
  void draw_rows(PanelContext& ctx, const Avatar& av, int avatar_index, const Shape& shape);
  void setup_columns(const Avatar& av, const Shape& shape, float room);

  ImGuiTextFilter filter_;
  std::vector<int> rows_;  // display order: row indices (sorted)
  bool scroll_to_selection_ = false;
  float name_width_ = -1.0f;  // generic skeletons: the name column's width last set
};

}  // namespace mocap::viewer
