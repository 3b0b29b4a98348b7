// What a golden image means, checked apart from its baseline: every joint's 2D projection
// (forward kinematics through the viewer's own camera) lands on a pixel of that joint's
// colour, and the bone table's text (read back from ImGui's draw lists, glyph by glyph)
// holds the values of the file (read by the test-side reader, tests/bvh_text_reader.h) in
// the table's fixed-point format.
#pragma once
#include <imgui.h>
#include <imgui_internal.h>  // the windows of the last frame (what covers the 3D view)

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bvh_text_reader.h"
#include "image_compare.h"
#include "viewer/number_format.h"
#include "viewer/render_backend.h"
#include "viewer/scene_renderer.h"
#include "viewer/viewer.h"

namespace mocap::test {

// One glyph ImGui drew: its pen position on the baseline and its character ('?' where the
// clip rectangle cuts it); at_edge: the next glyph would not fit before the clip edge.
struct DrawnGlyph {
  float x, y;
  char c;
  bool at_edge;
};

// An ImGui window shown in the last frame: its name ("Bones", "##status") and rectangle.
struct ShownWindow {
  std::string name;
  ImRect rect;
  bool background = true;  // false: a window without background (drawn over the 3D view)
};

// A viewer rendering in this process: its image, and its camera for projections.
struct InProcessRender {
  std::unique_ptr<viewer::RenderBackend> backend;
  std::unique_ptr<viewer::Viewer> view;
  Image image;
  std::vector<std::string> text_lines;  // the UI's text, one entry per line of glyphs
  std::vector<ImRect> windows;          // the panels drawn over the 3D view
  std::vector<ShownWindow> shown;       // every window shown, with its name
  std::vector<DrawnGlyph> glyphs;       // every glyph drawn
  std::vector<ImVec4> labels;           // the overlay labels' boxes (x0, y0, x1, y1)
  std::vector<ImVec4> rings;            // the no-sensor rings' boxes (a ring 3 to 6 px out)
  std::vector<ImDrawVert> vertices;     // every vertex ImGui drew (position, colour)
  // The text lines drawn inside the window named `name` (none if it is not shown).
  std::vector<std::string> lines_in(const std::string& name) const;
};

// The ImGui windows shown in the last frame (panels, status line, dialogs).
inline std::vector<ShownWindow> shown_window_list() {
  std::vector<ShownWindow> list;
  for (ImGuiWindow* w : GImGui->Windows)
    if (w->Active && !w->Hidden)
      list.push_back({w->Name, w->Rect(), !(w->Flags & ImGuiWindowFlags_NoBackground)});
  return list;
}

// The rectangles of the ImGui windows shown in the last frame (panels, status line).
inline std::vector<ImRect> shown_windows() {
  std::vector<ImRect> rects;
  for (const ShownWindow& w : shown_window_list())
    if (w.background) rects.push_back(w.rect);
  return rects;
}

// ImGui's last draw data as glyphs: every glyph quad mapped back to its character through
// the font atlas.
inline std::vector<DrawnGlyph> drawn_glyphs() {
  ImDrawData* data = ImGui::GetDrawData();
  std::vector<DrawnGlyph> glyphs;
  if (!data) return glyphs;
  ImFont* font = ImGui::GetIO().Fonts->Fonts[0];
  // (U0, V0) of every visible ASCII glyph, sorted for lookup (a vector: the golden tests
  // replace operator new, and GCC then warns on a std::map's nodes). A quad's top-left
  // corner less the glyph's X0/Y0 is the pen position on the baseline.
  struct Known {
    std::pair<float, float> uv;
    char c;
    float x0, y0, u1, v1;
  };
  std::vector<Known> glyph_at_uv;
  for (const ImFontGlyph& g : font->Glyphs)
    if (g.Visible && g.Codepoint < 128)
      glyph_at_uv.push_back({{g.U0, g.V0}, static_cast<char>(g.Codepoint), g.X0, g.Y0, g.U1, g.V1});
  std::sort(glyph_at_uv.begin(), glyph_at_uv.end(),
            [](const Known& a, const Known& b) { return a.uv < b.uv; });
  for (int l = 0; l < data->CmdListsCount; ++l) {
    const ImDrawList* list = data->CmdLists[l];
    for (const ImDrawCmd& cmd : list->CmdBuffer) {
      const unsigned end = cmd.IdxOffset + cmd.ElemCount;
      // Other shapes use any number of indices: a glyph is found where its quad is (top-left
      // and bottom-right corners with that glyph's texture corners), not by counting.
      for (unsigned i = cmd.IdxOffset; i + 5 < end; ++i) {
        const ImDrawVert& tl = list->VtxBuffer[int(cmd.VtxOffset + list->IdxBuffer[int(i)])];
        const ImDrawVert& br = list->VtxBuffer[int(cmd.VtxOffset + list->IdxBuffer[int(i + 2)])];
        const std::pair<float, float> uv{tl.uv.x, tl.uv.y};
        const auto it = std::lower_bound(glyph_at_uv.begin(), glyph_at_uv.end(), uv,
                                         [](const Known& e, const auto& k) { return e.uv < k; });
        // ImGui cuts a glyph at a clip rectangle's right or bottom edge on the CPU: its quad
        // and texture corner there move (the top-left corner stays).
        if (it == glyph_at_uv.end() || it->uv != uv || (br.uv.x != it->u1 && br.uv.y != it->v1))
          continue;
        i += 5;
        // A glyph the clip rectangle cuts is unreadable: '?'. So is the end of a word at the
        // clip edge (ImGui drops the glyphs beyond it): '?' after it. A cut cell then reads
        // as no number.
        const ImVec4& c = cmd.ClipRect;
        const bool cut = tl.pos.x < c.x || tl.pos.y < c.y || br.pos.x > c.z || br.pos.y > c.w ||
                         br.uv.x != it->u1 || br.uv.y != it->v1;
        const float advance = font->FallbackAdvanceX > 0 ? font->FallbackAdvanceX : 7.0f;
        glyphs.push_back({tl.pos.x - it->x0, tl.pos.y - it->y0, cut ? '?' : it->c,
                          tl.pos.x - it->x0 + advance > c.z});
      }
    }
  }
  return glyphs;
}

// Glyphs as text: grouped into lines by position, a gap of more than one cell a space; only
// the glyphs whose pen position is inside `within` when given.
inline std::vector<std::string> text_lines_of(std::vector<DrawnGlyph> glyphs,
                                              const ImRect* within = nullptr) {
  if (within)
    glyphs.erase(
        std::remove_if(glyphs.begin(), glyphs.end(),
                       [&](const DrawnGlyph& g) { return !within->Contains(ImVec2(g.x, g.y)); }),
        glyphs.end());
  std::sort(glyphs.begin(), glyphs.end(), [](const DrawnGlyph& a, const DrawnGlyph& b) {
    return std::lround(a.y) != std::lround(b.y) ? a.y < b.y : a.x < b.x;
  });
  ImFont* font = ImGui::GetIO().Fonts->Fonts[0];
  const float cell = font->FallbackAdvanceX > 0 ? font->FallbackAdvanceX : 7.0f;
  std::vector<std::string> lines;
  long row_y = -1;
  float last_x = 0;
  for (const DrawnGlyph& g : glyphs) {
    if (lines.empty() || std::lround(g.y) > row_y + 2) {
      lines.emplace_back();
      row_y = std::lround(g.y);
    } else if (g.x - last_x > cell * 1.5f) {
      lines.back() += ' ';
    }
    lines.back() += g.c;
    if (g.at_edge) lines.back() += '?';
    last_x = g.x;
  }
  return lines;
}

// ImGui's last draw data as text lines (drawn_glyphs, text_lines_of).
inline std::vector<std::string> drawn_text_lines() {
  return text_lines_of(drawn_glyphs());
}

inline std::vector<std::string> InProcessRender::lines_in(const std::string& name) const {
  for (const ShownWindow& w : shown)
    if (w.name == name) return text_lines_of(glyphs, &w.rect);
  return {};
}

// What the last frame of `r.view` drew: its pixels, glyphs, text lines, windows and labels.
inline void capture_frame(InProcessRender& r) {
  r.glyphs = drawn_glyphs();
  r.text_lines = text_lines_of(r.glyphs);
  r.shown = shown_window_list();
  r.windows = shown_windows();
  const auto labels = r.view->label_rects(), rings = r.view->ring_rects();
  r.labels.assign(labels.begin(), labels.end());
  r.rings.assign(rings.begin(), rings.end());
  r.vertices.clear();
  if (const ImDrawData* data = ImGui::GetDrawData())
    for (int l = 0; l < data->CmdListsCount; ++l)
      r.vertices.insert(r.vertices.end(), data->CmdLists[l]->VtxBuffer.begin(),
                        data->CmdLists[l]->VtxBuffer.end());
  glm::ivec2 size;
  r.view->read_pixels(r.image.rgba, size);
  r.image.width = size.x;
  r.image.height = size.y;
}

// Whether `twin` (rendered in this process) shows what `shot` (the binary's image) shows,
// by the golden tolerance: the same camera, panels and text (a changed digit is dense in
// one 16 x 16 tile and fails GoldenTolerance::max_per_tile).
inline void check_twin_agrees(const Image& shot, const InProcessRender& twin) {
  const GoldenTolerance tolerance;
  const CompareResult r = compare_images(shot, twin.image, tolerance.channel);
  CHECK_MESSAGE(passes(r, tolerance), "the in-process twin renders another image than the binary: "
                                          << r.differing << " pixels differ, " << r.worst_tile
                                          << " in the tile at (" << r.worst_tile_x << ", "
                                          << r.worst_tile_y << ")");
}

// Renders `scene` with `settings` (deterministic) at w x h: three frames, as the app does.
inline InProcessRender render_in_process(viewer::Scene& scene, viewer::ViewerSettings settings,
                                         int w, int h,
                                         const viewer::ConnectionView& connection = {}) {
  InProcessRender r;
  std::string error;
  r.backend = viewer::make_offscreen_backend(w, h, error);
  REQUIRE_MESSAGE(r.backend, error);
  settings.deterministic = true;
  r.view = std::make_unique<viewer::Viewer>(*r.backend, settings);
  REQUIRE_MESSAGE(r.view->init(error), error);
  for (int i = 0; i < 3; ++i) r.view->frame(scene, connection, 1.0f / 60.0f);
  capture_frame(r);
  return r;
}

// Pixel colour near an expected one: the same chromaticity (lighting scales brightness,
// not hue) within `slack`, and not dark.
inline bool has_colour_of(const unsigned char* p, const glm::vec3& want, float slack = 0.05f) {
  const float sum = float(p[0]) + float(p[1]) + float(p[2]);
  if (sum < 90.0f) return false;
  const float wsum = want.r + want.g + want.b;
  for (int c = 0; c < 3; ++c)
    if (std::abs(float(p[c]) / sum - want[c] / wsum) > slack) return false;
  return true;
}

// The colour of the bones joint `j` owns (as SceneRenderer picks it): selected, alert, side.
inline glm::vec3 owner_colour(const viewer::Scene& scene, std::size_t a, std::size_t j) {
  const viewer::Avatar& av = scene.avatars[a];
  if (static_cast<int>(a) == scene.selected_avatar && static_cast<int>(j) == scene.selected_joint)
    return viewer::kSelectedColour;
  if (j < av.alerts.size())
    if (const glm::vec3* alert = viewer::alert_colour(av.alerts[j])) return *alert;
  return viewer::side_colour(av.joints[j].side, av.colour);
}

// The colour a joint's sphere is drawn in: its owner colour, lightened unless selected or
// alerted.
inline glm::vec3 joint_colour(const viewer::Scene& scene, std::size_t a, std::size_t j) {
  const glm::vec3 own = owner_colour(scene, a, j);
  return own == viewer::side_colour(scene.avatars[a].joints[j].side, scene.avatars[a].colour)
             ? glm::mix(own, glm::vec3(1.0f), 0.35f)
             : own;
}

// Every joint inside the image and not under a panel lands on (within `radius` px of) a
// pixel of its colour in `img`, projected through `twin`'s camera (the same scene and
// settings rendered in process). Joints hidden behind others are listed: at most
// `allowed_hidden` of them pass. A joint not on its colour with an overlay label or a
// no-sensor ring over it, or the trail's end on it, is excused and counted: more joints must
// be found on their colour than are excused.
inline void check_joint_colours(const InProcessRender& twin, const viewer::Scene& scene,
                                const Image& img, std::size_t allowed_hidden = 0, int radius = 2) {
  const viewer::Viewer& view = *twin.view;
  std::size_t checked = 0, under_label = 0;
  std::string missing;
  std::size_t missed = 0;
  for (std::size_t a = 0; a < scene.avatars.size(); ++a) {
    const viewer::Avatar& av = scene.avatars[a];
    for (std::size_t j = 0; j < av.skeleton.joints.size(); ++j) {
      const glm::vec2 p = view.project(av.joint_position(j));
      const int x = static_cast<int>(std::lround(p.x)), y = static_cast<int>(std::lround(p.y));
      if (x < radius || y < radius || x >= img.width - radius || y >= img.height - radius) continue;
      if (std::any_of(twin.windows.begin(), twin.windows.end(),
                      [&](const ImRect& w) { return w.Contains(ImVec2(p.x, p.y)); }))
        continue;  // under a panel
      // A label's box (with its margin of a pixel) or a no-sensor ring (3 to 6 px from its
      // joint, within a pixel and a half) over the joint's own pixel: the label may hide it.
      const auto label_over = [&](const ImVec4& l) {
        return l.x < float(x) && float(x) < l.z && l.y < float(y) && float(y) < l.w;
      };
      const auto ring_over = [&](const ImVec4& box) {
        const float cx = 0.5f * (box.x + box.z) - x, cy = 0.5f * (box.y + box.w) - y;
        const float outer = 0.5f * (box.z - box.x), inner = outer * 0.5f;
        const float d = std::sqrt(cx * cx + cy * cy);
        return d <= outer + 1.5f && d >= inner - 1.5f;
      };
      // The trail ends at its joint, drawn over it (transparent: a blend of the two colours).
      const bool trail_end = scene.trail.avatar == static_cast<int>(a) &&
                             scene.trail.joint == static_cast<int>(j) &&
                             scene.trail.trail.size() > 1;
      const bool under = std::any_of(twin.labels.begin(), twin.labels.end(), label_over) ||
                         std::any_of(twin.rings.begin(), twin.rings.end(), ring_over) || trail_end;
      // Its sphere, or where the sphere is smaller than the bones meeting there (finger tips,
      // far away) the bone it owns or the parent's bone that ends in it: all of them this
      // joint's or its parent's colour, none another joint's.
      const int parent = av.skeleton.joints[j].parent;
      const glm::vec3 wants[] = {
          joint_colour(scene, a, j), owner_colour(scene, a, j),
          owner_colour(scene, a, parent >= 0 ? static_cast<std::size_t>(parent) : j)};
      bool found = false;
      for (int dy = -radius; dy <= radius && !found; ++dy)
        for (int dx = -radius; dx <= radius && !found; ++dx)
          for (const glm::vec3& want : wants)
            found = found || has_colour_of(img.at(x + dx, y + dy), want);
      if (found) {
        ++checked;
      } else if (under) {
        ++under_label;  // hidden by a label or the trail: excused, counted
      } else {
        ++missed;
        const unsigned char* c = img.at(x, y);
        missing += "avatar " + std::to_string(a) + " " + av.skeleton.joints[j].name + " at (" +
                   std::to_string(x) + "," + std::to_string(y) + ") is rgb(" +
                   std::to_string(c[0]) + "," + std::to_string(c[1]) + "," + std::to_string(c[2]) +
                   "); ";
      }
    }
  }
  MESSAGE("joint colours: " << checked << " joints on their colour, " << under_label
                            << " under a label or the trail excused, " << missed
                            << " not on their colour");
  INFO("joints not on their colour: " << missing);
  CHECK(checked > 0);
  CHECK(checked > under_label);
  CHECK(missed <= allowed_hidden);
}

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
