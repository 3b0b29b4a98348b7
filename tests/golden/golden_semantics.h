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

// A viewer rendering in this process: its image, and its camera for projections.
struct InProcessRender {
  std::unique_ptr<viewer::RenderBackend> backend;
  std::unique_ptr<viewer::Viewer> view;
  Image image;
  std::vector<std::string> text_lines;  // the UI's text, one entry per line of glyphs
  std::vector<ImRect> windows;          // the panels drawn over the 3D view
};

// The rectangles of the ImGui windows shown in the last frame (panels, status line).
inline std::vector<ImRect> shown_windows() {
  std::vector<ImRect> rects;
  for (ImGuiWindow* w : GImGui->Windows)
    if (w->Active && !w->Hidden && !(w->Flags & ImGuiWindowFlags_NoBackground))
      rects.push_back(w->Rect());
  return rects;
}

// ImGui's last draw data as text: every glyph quad mapped back to its character through
// the font atlas, grouped into lines by position, a gap of more than one cell a space.
inline std::vector<std::string> drawn_text_lines() {
  ImDrawData* data = ImGui::GetDrawData();
  std::vector<std::string> lines;
  if (!data) return lines;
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
  struct Placed {
    float x, y;
    char c;
    bool at_edge;  // the next glyph would not fit before the clip rectangle's right edge
  };
  std::vector<Placed> glyphs;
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
        if (it == glyph_at_uv.end() || it->uv != uv || br.uv.x != it->u1 || br.uv.y != it->v1)
          continue;
        i += 5;
        // A glyph the clip rectangle cuts is unreadable: '?'. So is the end of a word at the
        // clip edge (ImGui drops the glyphs beyond it): '?' after it. A cut cell then reads
        // as no number.
        const ImVec4& c = cmd.ClipRect;
        const bool cut = tl.pos.x < c.x || tl.pos.y < c.y || br.pos.x > c.z || br.pos.y > c.w;
        const float advance = font->FallbackAdvanceX > 0 ? font->FallbackAdvanceX : 7.0f;
        glyphs.push_back({tl.pos.x - it->x0, tl.pos.y - it->y0, cut ? '?' : it->c,
                          tl.pos.x - it->x0 + advance > c.z});
      }
    }
  }
  std::sort(glyphs.begin(), glyphs.end(), [](const Placed& a, const Placed& b) {
    return std::lround(a.y) != std::lround(b.y) ? a.y < b.y : a.x < b.x;
  });
  const float cell = font->FallbackAdvanceX > 0 ? font->FallbackAdvanceX : 7.0f;
  long row_y = -1;
  float last_x = 0;
  for (const Placed& g : glyphs) {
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
  r.text_lines = drawn_text_lines();
  r.windows = shown_windows();
  glm::ivec2 size;
  r.view->read_pixels(r.image.rgba, size);
  r.image.width = size.x;
  r.image.height = size.y;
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
// `allowed_hidden` of them pass.
inline void check_joint_colours(const InProcessRender& twin, const viewer::Scene& scene,
                                const Image& img, std::size_t allowed_hidden = 0, int radius = 2) {
  const viewer::Viewer& view = *twin.view;
  std::size_t checked = 0;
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
      ++checked;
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
      if (!found) {
        ++missed;
        const unsigned char* c = img.at(x, y);
        missing += "avatar " + std::to_string(a) + " " + av.skeleton.joints[j].name + " at (" +
                   std::to_string(x) + "," + std::to_string(y) + ") is rgb(" +
                   std::to_string(c[0]) + "," + std::to_string(c[1]) + "," + std::to_string(c[2]) +
                   "); ";
      }
    }
  }
  INFO("joints not on their colour: " << missing);
  CHECK(checked > 0);
  CHECK(missed <= allowed_hidden);
}

// The value words of the bone-table line of `joint`: the words after its name, short name,
// sensor and (live) health, "-" (a channel it lacks) left out, up to the first that is no
// number; as many as the table's width shows. nullopt: no such line drawn.
inline std::optional<std::vector<std::string>> table_values(const std::vector<std::string>& lines,
                                                            const std::string& joint) {
  for (const std::string& line : lines) {
    std::vector<std::string> words;
    for (std::size_t at = 0; at < line.size();) {
      const std::size_t end = std::min(line.find(' ', at), line.size());
      words.push_back(line.substr(at, end - at));
      at = end + 1;
    }
    const auto name = std::find(words.begin(), words.end(), joint);
    if (name == words.end() || name == words.begin() || words.end() - name < 3) continue;
    auto w = name + 3;  // past the short name and the sensor
    if (w != words.end() && (*w == "ok" || *w == "JUMP" || *w == "FROZEN")) ++w;
    std::vector<std::string> values;
    for (; w != words.end(); ++w) {
      if (*w == "-") continue;
      float v = 0;
      const auto [end, ec] = std::from_chars(w->data(), w->data() + w->size(), v);
      if (ec != std::errc() || end != w->data() + w->size()) break;
      values.push_back(*w);
    }
    return values;
  }
  return std::nullopt;
}

// `v` as the table writes it: fixed point at `decimals` (viewer/number_format.h).
inline std::string fixed_text(float v, int decimals) {
  char buf[viewer::kFixedTextSize];
  return std::string(viewer::format_fixed(v, decimals, buf));
}

// The bone table (as drawn) holds, for every joint row it shows, the file's values of
// `frame` (strtof of the file's text) in the table's fixed-point format: rotations at
// `decimals`, positions in centimetres at `decimals` or in metres (x 0.01, as the table
// scales them) at `decimals` + 2 (the same step); rotation channels in the file's order,
// then X/Y/Z position. A row may be cut at the panel's edge: every value shown must match,
// the last one shown at least as a prefix (its end may be clipped), and at least the first
// rotation must show. At least `min_rows` rows must be found, `must_show` among them.
inline void check_table_matches_file(const std::vector<std::string>& lines, const BvhText& file,
                                     std::size_t frame, bool metres, std::size_t min_rows,
                                     const std::string& must_show, int decimals = 2) {
  REQUIRE(frame < file.rows.size());
  std::size_t first = 0, rows_found = 0;
  bool shown = false;
  for (std::size_t j = 0; j < file.joints.size(); ++j) {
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
    first += names.size();
    if (any_pos) want.insert(want.end(), pos, pos + 3);
    const auto got = table_values(lines, file.joints[j]);
    if (!got) continue;
    ++rows_found;
    shown |= file.joints[j] == must_show;
    INFO("joint " << file.joints[j]);
    REQUIRE(!got->empty());
    REQUIRE(got->size() <= want.size());
    for (std::size_t k = 0; k + 1 < got->size(); ++k) CHECK((*got)[k] == want[k]);
    const std::string& last = got->back();
    CHECK_MESSAGE(want[got->size() - 1].rfind(last, 0) == 0,
                  "shown " << last << ", the file says " << want[got->size() - 1]);
  }
  CHECK(rows_found >= min_rows);
  CHECK_MESSAGE(shown, must_show << "'s row is not drawn");
}

}  // namespace mocap::test
