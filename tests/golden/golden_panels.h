// The panels of a golden image as drawn (golden_semantics.h reads them back): the bone
// table's rows against the file's joints and values, a text shown, the timeline's frame,
// time and range, the curve through the file's value at the playhead.
#pragma once
#include <imgui.h>
#include <imgui_internal.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "bvh_text_reader.h"
#include "golden_semantics.h"
#include "viewer/number_format.h"

namespace mocap::test {

// A row of the bone table as drawn: its row number (the joint's index in the file) and the
// words after it.
struct TableRow {
  std::size_t index = 0;
  std::vector<std::string> words;
};

// The rows among `lines` (the Bones window's text): lines whose first word is a number.
// The header and a row cut at the panel's top or bottom edge ('?' in its first two words)
// are not rows.
inline std::vector<TableRow> table_rows(const std::vector<std::string>& lines) {
  std::vector<TableRow> rows;
  for (const std::string& line : lines) {
    std::vector<std::string> words;
    for (std::size_t at = 0; at < line.size();) {
      const std::size_t end = std::min(line.find(' ', at), line.size());
      if (end > at) words.push_back(line.substr(at, end - at));
      at = end + 1;
    }
    if (words.size() < 2) continue;
    TableRow row;
    const std::string& first = words[0];
    const auto [end, ec] = std::from_chars(first.data(), first.data() + first.size(), row.index);
    if (ec != std::errc() || end != first.data() + first.size()) continue;
    row.words.assign(words.begin() + 1, words.end());
    if (words[1].find('?') != std::string::npos) continue;  // cut at the bottom edge
    rows.push_back(std::move(row));
  }
  return rows;
}

// The table's name column shows `name`: whole, or elided in the middle ("mixa...Hips": its
// first and last characters around "...").
inline bool shows_name(const std::string& shown, const std::string& name) {
  const std::size_t dots = shown.find("...");
  if (dots == std::string::npos) return shown == name;
  const std::string head = shown.substr(0, dots), tail = shown.substr(dots + 3);
  return !head.empty() && !tail.empty() && head.size() + tail.size() < name.size() &&
         name.compare(0, head.size(), head) == 0 &&
         name.compare(name.size() - tail.size(), tail.size(), tail) == 0;
}

// The bone table's two row layouts: a Neuron skeleton's (#, ID, name, short name, sensor,
// live health, values) and a generic file's (#, name, values).
enum class TableLayout { Neuron, Generic };

// The value words of a row: after the name (and, Neuron, the short name, the sensor and
// live health), "-" (a channel it lacks) left out, up to the first that is no number.
inline std::vector<std::string> row_values(const TableRow& row, TableLayout layout) {
  std::size_t w = layout == TableLayout::Neuron ? 4 : 1;  // past ID, name, short, sensor
  if (layout == TableLayout::Neuron && w < row.words.size() &&
      (row.words[w] == "ok" || row.words[w] == "JUMP" || row.words[w] == "FROZEN"))
    ++w;
  std::vector<std::string> values;
  for (; w < row.words.size(); ++w) {
    const std::string& word = row.words[w];
    if (word == "-") continue;
    float v = 0;
    const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
    if (ec != std::errc() || end != word.data() + word.size()) break;
    values.push_back(word);
  }
  return values;
}

// The name a row shows (the word after the row number, or after the ID for a Neuron table).
inline const std::string* row_name(const TableRow& row, TableLayout layout) {
  const std::size_t at = layout == TableLayout::Neuron ? 1 : 0;
  return at < row.words.size() ? &row.words[at] : nullptr;
}

// `v` as the table writes it: fixed point at `decimals` (viewer/number_format.h).
inline std::string fixed_text(float v, int decimals) {
  char buf[viewer::kFixedTextSize];
  return std::string(viewer::format_fixed(v, decimals, buf));
}

// The file's values of `frame` for joint `j` as the table writes them (strtof of the file's
// text, viewer/number_format.h): rotations at `decimals` in the file's channel order, then
// X/Y/Z position in centimetres at `decimals` or in metres (x 0.01, as the table scales
// them) at `decimals` + 2 (the same step).
inline std::vector<std::string> table_values_of(const BvhText& file, std::size_t frame,
                                                std::size_t j, bool metres, int decimals) {
  std::size_t first = 0;
  for (std::size_t k = 0; k < j; ++k) first += file.channel_names[k].size();
  const auto& names = file.channel_names[j];
  std::vector<std::string> want;
  std::string pos[3];
  bool any_pos = false;
  for (std::size_t k = 0; k < names.size(); ++k) {
    const float v = file.rows[frame][first + k];
    if (names[k].find("rotation") != std::string::npos) {
      want.push_back(fixed_text(v, decimals));
    } else {
      pos[names[k][0] - 'X'] =
          metres ? fixed_text(v * (1.0f / 100.0f), decimals + 2) : fixed_text(v, decimals);
      any_pos = true;
    }
  }
  if (any_pos) want.insert(want.end(), pos, pos + 3);
  return want;
}

// What a bone-table check expects beside the file: the table's layout, its units and
// precision, how many rows must be drawn (`must_show` among them) and whether the value
// columns show at all (a narrow panel cuts them off: then only the rows' names are checked).
struct TableExpect {
  TableLayout layout = TableLayout::Neuron;
  bool metres = false;
  int decimals = 2;
  std::size_t min_rows = 1;
  std::string must_show;
  bool values_shown = true;
};

// The bone table (as drawn: `lines`, the Bones window's text) holds, for every row it shows,
// row number j with the file's joint j's name (whole or elided) and the file's values of
// `frame` (table_values_of). A row may be cut at the panel's right edge: every value shown
// must match, the last one shown at least as a prefix (its end may be clipped), and, when
// values show, at least the first rotation.
inline void check_table_matches_file(const std::vector<std::string>& lines, const BvhText& file,
                                     std::size_t frame, const TableExpect& expect) {
  if (expect.values_shown) REQUIRE(frame < file.rows.size());
  std::size_t rows_found = 0;
  bool shown = false;
  for (const TableRow& row : table_rows(lines)) {
    INFO("table row " << row.index);
    REQUIRE(row.index < file.joints.size());
    const std::string& joint = file.joints[row.index];
    const std::string* name = row_name(row, expect.layout);
    REQUIRE(name);
    CHECK_MESSAGE(shows_name(*name, joint),
                  "row " << row.index << " shows " << *name << ", the file's joint is " << joint);
    ++rows_found;
    shown |= joint == expect.must_show;
    const std::vector<std::string> got = row_values(row, expect.layout);
    if (!expect.values_shown) {
      CHECK(got.empty());
      continue;
    }
    const std::vector<std::string> want =
        table_values_of(file, frame, row.index, expect.metres, expect.decimals);
    INFO("joint " << joint);
    REQUIRE(!got.empty());
    REQUIRE(got.size() <= want.size());
    for (std::size_t k = 0; k + 1 < got.size(); ++k) CHECK(got[k] == want[k]);
    const std::string& last = got.back();
    CHECK_MESSAGE(want[got.size() - 1].rfind(last, 0) == 0,
                  "shown " << last << ", the file says " << want[got.size() - 1]);
  }
  CHECK(rows_found >= expect.min_rows);
  if (!expect.must_show.empty()) CHECK_MESSAGE(shown, expect.must_show << "'s row is not drawn");
}

// Whether a drawn line holds `text` as whole words (text_lines_of: a run of spaces reads as
// one).
inline bool shows_text(const std::vector<std::string>& lines, const std::string& text) {
  return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) {
    return (" " + l + " ").find(" " + text + " ") != std::string::npos;
  });
}

inline void check_shows(const std::vector<std::string>& lines, const std::string& text) {
  std::string all;
  for (const std::string& l : lines) all += "[" + l + "] ";
  CHECK_MESSAGE(shows_text(lines, text), "not drawn: \"" << text << "\"; drawn: " << all);
}

// "%.3f"
inline std::string three_decimals(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

// The timeline strip (as drawn) stands on `frame` of a take of `frames` frames of
// `frame_time` s, with the in/out range first..last, and the status line says the frame.
inline void check_timeline(const InProcessRender& r, std::size_t frame, std::size_t frames,
                           double frame_time, std::size_t first, std::size_t last) {
  const std::vector<std::string> timeline = r.lines_in("Timeline");
  const std::string of = "frame " + std::to_string(frame) + " of " + std::to_string(frames);
  check_shows(timeline, of + " " + three_decimals(double(frame) * frame_time) + " / " +
                            three_decimals(double(frames) * frame_time) + " s");
  check_shows(timeline, std::to_string(first) + " in I " + std::to_string(last) + " out");
  check_shows(r.lines_in("##status"), of);
}

// The bounding box of the vertices drawn in `colour` inside `within` (a filled rectangle, a
// line); nullopt when there are none.
inline std::optional<ImRect> drawn_box(const InProcessRender& r, ImU32 colour,
                                       const ImRect& within) {
  std::optional<ImRect> box;
  for (const ImDrawVert& v : r.vertices) {
    if (v.col != colour || !within.Contains(v.pos)) continue;
    if (!box) box = ImRect(v.pos, v.pos);
    box->Add(v.pos);
  }
  return box;
}

// The curves strip (as drawn) of `joint` over the whole take `file`, standing on `frame`: the
// playhead (yellow) at the frame's time on the plot's time axis (0 .. the last frame's
// time), and the first rotation channel's curve (red) a few pixels either side of it at the
// height the file's values there give, on a value axis from the file's smallest to largest
// value of the joint's rotation channels, 8 % added at both ends (panel_curves.cpp's scale).
inline void check_curve_at_frame(const InProcessRender& r, const BvhText& file,
                                 const std::string& joint, std::size_t frame) {
  const auto window = std::find_if(r.shown.begin(), r.shown.end(),
                                   [](const ShownWindow& w) { return w.name == "Curves"; });
  REQUIRE(window != r.shown.end());
  const auto plot = drawn_box(r, IM_COL32(20, 22, 26, 255), window->rect);
  REQUIRE_MESSAGE(plot, "no plot drawn");
  const auto playhead = drawn_box(r, IM_COL32(255, 220, 60, 255), *plot);
  REQUIRE_MESSAGE(playhead, "no playhead drawn");
  // The joint's rotation channels in the file's row.
  const auto j = std::find(file.joints.begin(), file.joints.end(), joint);
  REQUIRE(j != file.joints.end());
  std::size_t first = 0;
  for (auto k = file.joints.begin(); k != j; ++k)
    first += file.channel_names[static_cast<std::size_t>(k - file.joints.begin())].size();
  std::vector<std::size_t> rotations;
  const auto& names = file.channel_names[static_cast<std::size_t>(j - file.joints.begin())];
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k].find("rotation") != std::string::npos) rotations.push_back(first + k);
  REQUIRE(!rotations.empty());
  float lo = 1e30f, hi = -1e30f;
  for (const auto& row : file.rows)
    for (std::size_t c : rotations) lo = std::min(lo, row[c]), hi = std::max(hi, row[c]);
  const float pad = (hi - lo) * 0.08f;
  lo -= pad;
  hi += pad;
  const double t_last = double(file.rows.size() - 1) * file.frame_time;
  const float w = plot->GetWidth(), h = plot->GetHeight();
  const auto x_of = [&](double t) { return plot->Min.x + float(t / t_last) * w; };
  const float x_frame = x_of(double(frame) * file.frame_time);
  CHECK(std::abs(playhead->GetCenter().x - x_frame) <= 1.0f);
  for (const int dx : {-4, 4}) {
    // Pixel column x (its centre at x + 0.5): the file's value there, interpolated.
    const int x = static_cast<int>(std::floor(x_frame)) + dx;
    const double f = (x + 0.5 - plot->Min.x) / w * t_last / file.frame_time;
    const std::size_t f0 = static_cast<std::size_t>(std::floor(f));
    REQUIRE(f0 + 1 < file.rows.size());
    const float a = float(f - double(f0));
    const float v = file.rows[f0][rotations[0]] * (1 - a) + file.rows[f0 + 1][rotations[0]] * a;
    const float want_y = plot->Max.y - (v - lo) / (hi - lo) * h;
    // The curve's pixels in that column: within 40 counts of its colour (240, 110, 90).
    float sum = 0;
    int n = 0;
    for (int y = static_cast<int>(plot->Min.y); y < static_cast<int>(plot->Max.y); ++y) {
      const unsigned char* p = r.image.at(x, y);
      if (std::abs(p[0] - 240) < 40 && std::abs(p[1] - 110) < 40 && std::abs(p[2] - 90) < 40)
        sum += float(y) + 0.5f, ++n;
    }
    INFO("column " << x << ": the file's value " << v << " is at y " << want_y);
    REQUIRE(n > 0);
    CHECK(std::abs(sum / float(n) - want_y) <= 2.0f);
  }
}

}  // namespace mocap::test
