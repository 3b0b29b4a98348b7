// Viewer: the per-frame sequence, input routing (ImGui first, then the camera), camera
// presets and screenshots.
#include "viewer/viewer.h"
#include "viewer/panels/help_panel.h"
#include "viewer/panels/live_banner.h"
#include "viewer/panels/status_line.h"

#include <glad/gl.h>
// clang-format off
#include <GLFW/glfw3.h>
// clang-format on
#include <imgui_impl_opengl3.h>
#include <stb_image_write.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>

namespace mocap::viewer {
namespace {

using Clock = std::chrono::steady_clock;
double ms_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

}  // namespace

std::string_view to_string(ConnectionView::State s) {
  switch (s) {
    case ConnectionView::State::Disconnected:
      return "disconnected";
    case ConnectionView::State::Connecting:
      return "connecting";
    case ConnectionView::State::Connected:
      return "connected";
    case ConnectionView::State::Error:
      return "error";
    case ConnectionView::State::Retrying:
      return "retrying";
  }
  return "?";
}

namespace {
// The panel names of --panels and settings.ini, in PanelSet order: the one mapping.
constexpr std::pair<std::string_view, bool PanelSet::*> kPanelNames[] = {
    {"connection", &PanelSet::connection},
    {"settings", &PanelSet::settings},
    {"bones", &PanelSet::bones},
    {"status", &PanelSet::status},
    {"help", &PanelSet::help},
    {"timeline", &PanelSet::timeline},
    {"curves", &PanelSet::curves},
    {"menu", &PanelSet::menu}};
}  // namespace

bool parse_panels(std::string_view list, PanelSet& out, std::string& error) {
  out = PanelSet{};
  std::size_t pos = 0;
  while (pos <= list.size()) {
    const std::size_t comma = std::min(list.find(',', pos), list.size());
    const std::string_view name = list.substr(pos, comma - pos);
    pos = comma + 1;
    if (name.empty() || name == "none") continue;
    if (name == "all") {
      for (const auto& [panel, member] : kPanelNames) out.*member = true;
      continue;
    }
    const auto* known = std::find_if(std::begin(kPanelNames), std::end(kPanelNames),
                                     [&](const auto& p) { return p.first == name; });
    if (known == std::end(kPanelNames)) {
      error = "unknown panel '" + std::string(name) +
              "' (expected connection, settings, bones, status, help, timeline, curves, menu, "
              "all or none)";
      return false;
    }
    out.*(known->second) = true;
  }
  return true;
}

std::string panels_to_list(const PanelSet& panels) {
  std::string list;
  for (const auto& [name, member] : kPanelNames) {
    if (!(panels.*member)) continue;
    if (!list.empty()) list += ',';
    list += name;
  }
  return list.empty() ? "none" : list;
}

Viewer::Viewer(RenderBackend& backend, ViewerSettings settings)
    : backend_(backend), settings_(settings) {}

Viewer::~Viewer() {
  if (!imgui_) return;
  ImGui::SetCurrentContext(imgui_);
  if (initialised_) ImGui_ImplOpenGL3_Shutdown();
  backend_.imgui_shutdown();
  ImGui::DestroyContext(imgui_);
}

bool Viewer::init(std::string& error) {
  if (!avatars_.init(error, settings_.msaa_samples)) return false;
  IMGUI_CHECKVERSION();
  imgui_ = ImGui::CreateContext();
  ImGui::SetCurrentContext(imgui_);  // CreateContext only does that for the first context
  ImGuiIO& io = ImGui::GetIO();
  // Window layout persists only where the app says (window mode); a screenshot's layout
  // comes from the command line alone.
  io.IniFilename = settings_.imgui_ini.empty() ? nullptr : settings_.imgui_ini.c_str();
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 3.0f;
  style.WindowBorderSize = 0.0f;
  style.Colors[ImGuiCol_WindowBg].w = 0.90f;
  layout_.register_ini_handler();  // before the first frame loads imgui.ini
  backend_.imgui_init();
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
    error = "ImGui OpenGL3 backend failed to initialise";
    return false;
  }
  initialised_ = true;
  return true;
}

glm::mat4 Viewer::view_projection() const {
  return rig_.camera().projection(layout_.view_aspect()) * rig_.camera().view();
}

glm::vec2 Viewer::project(const glm::vec3& world) const {
  const glm::vec4 clip = view_projection() * glm::vec4(world, 1.0f);
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  const glm::vec4& r = layout_.view_rect();
  return {r.x + (ndc.x * 0.5f + 0.5f) * r.z, r.y + (0.5f - ndc.y * 0.5f) * r.w};
}

std::optional<SolidOwner> Viewer::pick_at(glm::vec2 p) const {
  return avatars_.pick_at(p, view_projection(), layout_);
}

void Viewer::select(Scene& scene, int avatar, int joint) {
  select_joint(scene, avatar, joint);
  bone_table_.reveal_selection();
}

void Viewer::draw_panels(Scene& scene, const ConnectionView& connection) {
  PanelContext ctx{scene,   connection,          settings_, requests_,   rig_,
                   layout_, pending_screenshot_, message_,  smoothed_dt_};
  const PanelSet& open = settings_.panels;
  LiveBanner::draw(ctx);
  if (open.connection) connection_panel_.draw(ctx);
  if (open.settings) settings_panel_.draw(ctx);
  if (open.bones) bone_table_.draw(ctx);
  if (open.status) StatusLine::draw(ctx);
  if (open.menu) file_menu_.draw_menu_bar(ctx);
  if (open.timeline) timeline_.draw(ctx);
  if (open.curves) curves_.draw(ctx);
  if (open.help) HelpPanel::draw(ctx);
  layout_.draw_splitters();
  file_menu_.draw_popups(ctx);
  // Q, File > Quit or the window's close box: asked first while a take is recorded.
  const bool asked = requests_.quit || backend_.should_close();
  requests_.quit = !backend_.interactive() ? asked : quit_dialog_.draw(ctx, asked);
  if (asked && !requests_.quit) backend_.cancel_close();
}

const UiRequests& Viewer::frame(Scene& scene, const ConnectionView& connection,
                                float delta_seconds) {
  requests_.clear();
  const auto t0 = Clock::now();
  ImGui::SetCurrentContext(imgui_);
  backend_.poll_events();
  if (settings_.deterministic) delta_seconds = 1.0f / 60.0f;
  smoothed_dt_ += (std::max(delta_seconds, 1e-4f) - smoothed_dt_) * 0.1f;
  backend_.imgui_new_frame(delta_seconds);
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  const auto t_new_frame = Clock::now();
  for (std::string dropped; backend_.take_dropped_path(dropped);) requests_.open_path = dropped;

  // The curves strip makes room for every plot it shows: the pinned bones and the curve bone.
  const bool curve_apart =
      scene.curve_joint >= 0 && !scene.curve_pinned(scene.curve_avatar, scene.curve_joint);
  layout_.update(backend_.display_size(), settings_.panels,
                 static_cast<int>(scene.pinned_curves.size()) + (curve_apart ? 1 : 0));
  handle_input(scene);
  rig_.update(scene, delta_seconds);
  avatars_.build(scene);
  const auto t_scene = Clock::now();

  avatars_.draw_labels(scene, settings_, view_projection(), layout_);
  avatars_.draw_name_tags(scene, view_projection(), layout_);
  draw_panels(scene, connection);
  ImGui::Render();
  const auto t_ui = Clock::now();

  avatars_.draw(rig_.camera(), backend_.framebuffer_size(), backend_.display_size(),
                layout_.view_rect(), scene);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (!pending_screenshot_.empty()) capture_screenshot();  // before the swap: the back buffer
  const auto t_gl = Clock::now();
  backend_.present();
  const auto t_end = Clock::now();

  timings_.scene_ms = ms_between(t_new_frame, t_scene);
  timings_.ui_ms = ms_between(t0, t_new_frame) + ms_between(t_scene, t_ui);
  timings_.gl_ms = ms_between(t_ui, t_gl);
  timings_.present_ms = ms_between(t_gl, t_end);
  timings_.total_ms = ms_between(t0, t_end);
  ++frame_number_;
  return requests_;
}

std::string Viewer::ui_state() const {
  const OpenDialog& open = file_menu_.open_dialog();
  std::string s = "focused=" + std::to_string(backend_.focused() ? 1 : 0);
  // Where ImGui last saw the mouse: the window gets the display's events once it is there.
  const ImVec2 mouse = imgui_ ? ImGui::GetIO().MousePos : ImVec2(-1, -1);
  if (ImGui::IsMousePosValid(&mouse))
    s += " mouse=" + std::to_string(static_cast<int>(mouse.x)) + "," +
         std::to_string(static_cast<int>(mouse.y));
  s += " dialog=" + std::string(open.shown() ? "open" : "closed");
  if (open.shown()) {
    s += " typing=" + std::to_string(open.typing() ? 1 : 0);
    s += " folder=" + open.folder() + " highlight=" + open.highlighted();
  }
  s += " panels=" + panels_to_list(settings_.panels);
  s += " quit=" + std::string(quit_dialog_.asking() ? "asking" : "no");
  if (quit_dialog_.asking())
    s += " stop_button=" + std::to_string(static_cast<int>(quit_dialog_.stop_button_x())) + "," +
         std::to_string(static_cast<int>(quit_dialog_.stop_button_y()));
  return s;
}

void Viewer::capture_screenshot() {
  std::vector<unsigned char> rgba;
  glm::ivec2 size;
  read_pixels(rgba, size);
  std::string error;
  if (write_png(pending_screenshot_, rgba, size, error))
    message_ = "wrote " + pending_screenshot_;
  else
    message_ = error;
  pending_screenshot_.clear();
}

void Viewer::empty_frame() {
  const glm::ivec2 fb = backend_.framebuffer_size();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, fb.x, fb.y);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(0.115f, 0.125f, 0.145f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  backend_.present();
}

void Viewer::read_pixels(std::vector<unsigned char>& rgba, glm::ivec2& size) const {
  size = backend_.framebuffer_size();
  const std::size_t row = static_cast<std::size_t>(size.x) * 4;
  rgba.resize(row * static_cast<std::size_t>(size.y));
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, size.x, size.y, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  // GL rows come bottom-up.
  std::vector<unsigned char> tmp(row);
  for (int y = 0; y < size.y / 2; ++y) {
    unsigned char* a = rgba.data() + static_cast<std::size_t>(y) * row;
    unsigned char* b = rgba.data() + static_cast<std::size_t>(size.y - 1 - y) * row;
    std::copy(a, a + row, tmp.data());
    std::copy(b, b + row, a);
    std::copy(tmp.data(), tmp.data() + row, b);
  }
  for (std::size_t i = 3; i < rgba.size(); i += 4) rgba[i] = 255;  // opaque PNGs
}

bool write_png(const std::filesystem::path& path, const std::vector<unsigned char>& rgba,
               glm::ivec2 size, std::string& error) {
  if (rgba.size() < static_cast<std::size_t>(size.x) * static_cast<std::size_t>(size.y) * 4) {
    error = "image buffer too small";
    return false;
  }
  if (!stbi_write_png(path.string().c_str(), size.x, size.y, 4, rgba.data(), size.x * 4)) {
    error = "cannot write " + path.string();
    return false;
  }
  return true;
}

}  // namespace mocap::viewer
