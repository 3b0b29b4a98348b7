// What a golden image means, checked apart from its baseline: every joint's 2D projection
// (forward kinematics through the viewer's own camera) lands on a pixel of that joint's
// colour; the UI's text is read back from ImGui's draw lists, glyph by glyph, for the panel
// checks in golden_panels.h (included at the end: the bone table against the file, read by
// the test-side reader tests/bvh_text_reader.h, the timeline, the curves).
#pragma once
#include <imgui.h>
#include <imgui_internal.h>  // the windows of the last frame (what covers the 3D view)

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "image_compare.h"
#include "viewer/render/render_backend.h"
#include "viewer/render/scene_renderer.h"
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

// The joints of a hand (a joint with four or more children: the hand's five fingers), the
// hand itself and the joint above it (the forearm): where joints crowd closer together than
// a label box is wide, so only there can another joint's label or ring cover a joint.
inline std::vector<bool> crowded_joints(const Skeleton& skeleton) {
  const std::size_t n = skeleton.joints.size();
  std::vector<int> children(n, 0);
  for (const Joint& joint : skeleton.joints)
    if (joint.parent >= 0) ++children[static_cast<std::size_t>(joint.parent)];
  std::vector<bool> in_hand(n, false), crowded(n, false);
  for (std::size_t j = 0; j < n; ++j) {  // a parent comes before its children
    const int parent = skeleton.joints[j].parent;
    const bool hand = children[j] >= 4;
    in_hand[j] = hand || (parent >= 0 && in_hand[static_cast<std::size_t>(parent)]);
    if (in_hand[j]) crowded[j] = true;
    if (hand && parent >= 0) crowded[static_cast<std::size_t>(parent)] = true;
  }
  return crowded;
}

// Every joint inside the image and not under a panel lands on (within `radius` px of) a
// pixel of its colour in `img`, projected through `twin`'s camera (the same scene and
// settings rendered in process). Joints hidden behind others are listed: at most
// `allowed_hidden` of them pass. A joint not on its colour is excused (and counted) only
// where it can be hidden: the trail's end on it, or an overlay label or a no-sensor ring
// over it in a hand (crowded_joints); every other joint must be on its colour, and more
// joints must be found on their colour than are excused (the densest golden, every label at
// 800x600, excuses 25 of 59: the hands' joints and the selected forearm beside them).
inline void check_joint_colours(const InProcessRender& twin, const viewer::Scene& scene,
                                const Image& img, std::size_t allowed_hidden = 0, int radius = 2) {
  const viewer::Viewer& view = *twin.view;
  std::size_t checked = 0, under_label = 0;
  std::string missing, excused;
  std::size_t missed = 0;
  for (std::size_t a = 0; a < scene.avatars.size(); ++a) {
    const viewer::Avatar& av = scene.avatars[a];
    const std::vector<bool> crowded = crowded_joints(av.skeleton);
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
      const bool under =
          trail_end ||
          (crowded[j] && (std::any_of(twin.labels.begin(), twin.labels.end(), label_over) ||
                          std::any_of(twin.rings.begin(), twin.rings.end(), ring_over)));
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
        excused += av.skeleton.joints[j].name + " ";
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
                            << " not on their colour; excused: " << excused);
  INFO("joints not on their colour: " << missing);
  CHECK(checked > 0);
  CHECK(checked > under_label);
  CHECK(missed <= allowed_hidden);
}

}  // namespace mocap::test

#include "golden_panels.h"  // IWYU pragma: export
