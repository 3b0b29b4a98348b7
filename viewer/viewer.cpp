// Viewer: the per-frame sequence, input routing (ImGui first, then the camera), camera
// presets and screenshots.
#include "viewer/viewer.h"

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

#include "viewer/picking.h"

namespace mocap::viewer {
namespace {

using Clock = std::chrono::steady_clock;
double ms_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

bool contains_ci(std::string_view text, std::string_view lower_word) {
  for (std::size_t i = 0; i + lower_word.size() <= text.size(); ++i) {
    bool same = true;
    for (std::size_t k = 0; k < lower_word.size() && same; ++k)
      same = std::tolower(static_cast<unsigned char>(text[i + k])) == lower_word[k];
    if (same) return true;
  }
  return false;
}

// The hand joint on one side: the Neuron hand bone, or a "...Hand" joint named for that side.
int hand_joint(const Avatar& av, Side side) {
  if (av.neuron) return av.neuron->joint_of_bone[side == Side::Left ? 39 : 16];
  for (std::size_t j = 0; j < av.skeleton.joints.size(); ++j) {
    const std::string& name = av.skeleton.joints[j].name;
    if (av.joints[j].side == side && !av.joints[j].finger && contains_ci(name, "hand") &&
        !contains_ci(name, "end"))
      return static_cast<int>(j);
  }
  for (std::size_t j = 0; j < av.skeleton.joints.size(); ++j)  // "LeftWrist" style
    if (av.joints[j].side == side && contains_ci(av.skeleton.joints[j].name, "wrist"))
      return static_cast<int>(j);
  return -1;
}

int hips_joint(const Avatar& av) {
  if (av.neuron) return av.neuron->joint_of_bone[0];
  return av.skeleton.joints.empty() ? -1 : 0;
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
    {"connection", &PanelSet::connection}, {"settings", &PanelSet::settings},
    {"bones", &PanelSet::bones},           {"status", &PanelSet::status},
    {"help", &PanelSet::help},             {"timeline", &PanelSet::timeline},
    {"curves", &PanelSet::curves},         {"menu", &PanelSet::menu}};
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
  if (!renderer_.init(error, settings_.msaa_samples)) return false;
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
  backend_.imgui_init();
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) {
    error = "ImGui OpenGL3 backend failed to initialise";
    return false;
  }
  initialised_ = true;
  label_items_.reserve(512);
  placed_rects_.reserve(1024);
  table_rows_.reserve(512);
  if (settings_.camera == CameraPreset::Front && settings_.follow_hips) follow_active_ = false;
  return true;
}

void Viewer::frame_all(const Scene& scene) {
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const Avatar& av : scene.avatars) {
    for (std::size_t j = 0; j < av.skeleton.joints.size(); ++j) {
      if (av.joints[j].hidden) continue;
      lo = glm::min(lo, av.joint_position(j));
      hi = glm::max(hi, av.joint_position(j));
    }
    for (const glm::vec3& p : av.pose.end_site_position) {
      lo = glm::min(lo, p + av.offset);
      hi = glm::max(hi, p + av.offset);
    }
  }
  if (lo.x > hi.x) return;
  // Some room so the ground shadow and a raised hand stay in view.
  camera_.frame_box(lo, hi, view_aspect(), 1.12f);
}

void Viewer::frame_hand(const Scene& scene, Side side) {
  if (scene.avatars.empty()) return;
  const int a = std::clamp(scene.selected_avatar, 0, static_cast<int>(scene.avatars.size()) - 1);
  const Avatar& av = scene.avatars[static_cast<std::size_t>(a)];
  const int hand = hand_joint(av, side);
  if (hand < 0) {
    frame_all(scene);
    return;
  }
  // The hand and everything below it (depth-first order: descendants follow their parent).
  const auto& joints = av.skeleton.joints;
  std::vector<char> below(joints.size(), 0);
  below[static_cast<std::size_t>(hand)] = 1;
  glm::vec3 lo = av.joint_position(static_cast<std::size_t>(hand)), hi = lo;
  for (std::size_t j = static_cast<std::size_t>(hand) + 1; j < joints.size(); ++j) {
    if (joints[j].parent < 0 || !below[static_cast<std::size_t>(joints[j].parent)]) continue;
    below[j] = 1;
    lo = glm::min(lo, av.joint_position(j));
    hi = glm::max(hi, av.joint_position(j));
  }
  for (std::size_t e = 0; e < av.skeleton.end_sites.size(); ++e) {
    if (!below[static_cast<std::size_t>(av.skeleton.end_sites[e].parent)]) continue;
    lo = glm::min(lo, av.pose.end_site_position[e] + av.offset);
    hi = glm::max(hi, av.pose.end_site_position[e] + av.offset);
  }
  // Prefer the back of the hand seen from a little in front: in the T-pose the palm faces
  // down and the thumb points forward (+z), so every finger and the thumb are apart on
  // screen. With the arms down that view can look through the thigh or the torso, so take
  // the first of a few directions whose line of sight no other bone comes near.
  const glm::mat3 r(av.pose.joint_global[static_cast<std::size_t>(hand)]);
  const glm::vec3 centre = 0.5f * (lo + hi);
  const glm::vec3 back = glm::normalize(r * glm::vec3(0.0f, 1.0f, 0.55f));
  glm::vec3 outward = centre - av.joint_position(0);
  outward.y = 0.0f;
  outward = glm::length(outward) > 1e-3f ? glm::normalize(outward) : glm::vec3(1, 0, 0);
  const glm::vec3 front(0.0f, 0.0f, 1.0f), up(0.0f, 1.0f, 0.0f);
  const glm::vec3 candidates[] = {back, glm::normalize(back + outward),
                                  glm::normalize(outward + 0.6f * front + 0.3f * up),
                                  glm::normalize(front + 0.3f * outward + 0.3f * up),
                                  glm::normalize(outward - 0.6f * front + 0.3f * up)};
  // Score a direction by how much of the rest of the body stands between that camera and
  // the hand, inside the view cone: sample every other bone and count the samples in front.
  const float radius = 0.5f * glm::length(hi - lo) * 1.15f + 1.0f;
  const float distance = 2.6f * radius;
  const float cone = std::cos(glm::radians(32.0f));
  auto occluders = [&](const glm::vec3& d) {
    const glm::vec3 eye = centre + d * distance;
    int count = 0;
    for (std::size_t j = 0; j < joints.size(); ++j) {
      const int parent = joints[j].parent;
      if (parent < 0 || below[j] || av.joints[j].hidden || static_cast<int>(j) == hand) continue;
      const glm::vec3 a = av.joint_position(static_cast<std::size_t>(parent)),
                      b = av.joint_position(j);
      for (int k = 0; k <= 8; ++k) {
        const glm::vec3 to = glm::mix(a, b, static_cast<float>(k) / 8.0f) - eye;
        const float depth = glm::dot(to, -d);
        if (depth > 0.0f && depth < distance - 0.3f * radius && depth > cone * glm::length(to))
          ++count;
      }
    }
    return count;
  };
  glm::vec3 best = candidates[0];
  int best_count = 1 << 30;
  for (const glm::vec3& d : candidates) {
    const int c = occluders(d);
    if (c < best_count) best = d, best_count = c;
    if (c == 0) break;
  }
  camera_.look_along(-best);
  camera_.frame_box(lo, hi, view_aspect(), 1.15f);
}

void Viewer::apply_camera_preset(CameraPreset preset, const Scene& scene) {
  settings_.camera = preset;
  switch (preset) {
    case CameraPreset::Front:
      camera_.set_angles(0.0f, 8.0f);
      frame_all(scene);
      break;
    case CameraPreset::Side:
      camera_.set_angles(90.0f, 8.0f);
      frame_all(scene);
      break;
    case CameraPreset::Top:
      camera_.set_angles(0.0f, 89.0f);
      frame_all(scene);
      break;
    case CameraPreset::LeftHand:
      frame_hand(scene, Side::Left);
      break;
    case CameraPreset::RightHand:
      frame_hand(scene, Side::Right);
      break;
  }
  follow_active_ = false;  // re-anchor the follow offset to the new view
}

void Viewer::update_follow(const Scene& scene) {
  if (!settings_.follow_hips || scene.avatars.empty()) {
    follow_active_ = false;
    return;
  }
  const int a = std::clamp(scene.selected_avatar, 0, static_cast<int>(scene.avatars.size()) - 1);
  const Avatar& av = scene.avatars[static_cast<std::size_t>(a)];
  const int hips = hips_joint(av);
  if (hips < 0) return;
  const glm::vec3 p = av.joint_position(static_cast<std::size_t>(hips));
  if (!follow_active_) {
    follow_offset_ = camera_.target - p;
    follow_active_ = true;
  }
  camera_.target = p + follow_offset_;
}

void Viewer::update_view_rect() {
  // The bone table docks on the right and the status line at the bottom: the 3D view uses
  // what is left, so neither hides the skeleton. Other panels float over the view.
  const glm::ivec2 display = backend_.display_size();
  float w = static_cast<float>(display.x), h = static_cast<float>(display.y);
  // The Connection and Settings panels stand in a column on the left: the view starts
  // right of it (a floating panel over the skeleton hides what the operator came to see).
  // When the bone table is open too and the window is narrow, a column would leave the
  // view a sliver: then the left panels float over it instead.
  const float display_w = w;
  if (settings_.panels.bones) w -= bone_table_width(w) + 16.0f;
  float left = settings_.panels.connection || settings_.panels.settings
                   ? side_panel_width(display_w) + 16.0f
                   : 0.0f;
  if (w - left < 0.4f * display_w) left = 0.0f;
  w -= left;
  if (settings_.panels.status) h -= status_line_height();
  if (settings_.panels.timeline) h -= timeline_height();
  const float top = menu_height();
  h -= top;
  view_rect_ = glm::vec4(left, top, std::max(w, 16.0f), std::max(h, 16.0f));
}

glm::mat4 Viewer::view_projection() const {
  return camera_.projection(view_aspect()) * camera_.view();
}

glm::vec2 Viewer::project(const glm::vec3& world) const {
  const glm::vec4 clip = view_projection() * glm::vec4(world, 1.0f);
  const glm::vec2 ndc = glm::vec2(clip) / clip.w;
  return {view_rect_.x + (ndc.x * 0.5f + 0.5f) * view_rect_.z,
          view_rect_.y + (0.5f - ndc.y * 0.5f) * view_rect_.w};
}

std::optional<SolidOwner> Viewer::pick_at(glm::vec2 p) const {
  if (p.x < view_rect_.x || p.y < view_rect_.y || p.x > view_rect_.x + view_rect_.z ||
      p.y > view_rect_.y + view_rect_.w)
    return std::nullopt;
  const Ray ray = screen_ray(view_projection(), p - glm::vec2(view_rect_.x, view_rect_.y),
                             glm::vec2(view_rect_.z, view_rect_.w));
  return pick(renderer_, ray);
}

float Viewer::view_aspect() const {
  return view_rect_.z / std::max(view_rect_.w, 1.0f);
}

void Viewer::select(Scene& scene, int avatar, int joint) {
  scene.selected_avatar = avatar;
  scene.selected_joint = joint;
  scroll_to_selection_ = true;
}

void Viewer::handle_input(Scene& scene) {
  ImGuiIO& io = ImGui::GetIO();
  if (!io.WantCaptureMouse) {
    const glm::vec4 rect = view_rect_;
    if (io.MouseDown[0] && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0) &&
        io.MouseDragMaxDistanceSqr[0] > 9.0f)
      camera_.rotate(io.MouseDelta.x, io.MouseDelta.y);
    if ((io.MouseDown[1] || io.MouseDown[2]) && (io.MouseDelta.x != 0 || io.MouseDelta.y != 0))
      camera_.pan(io.MouseDelta.x, io.MouseDelta.y, rect.w);
    if (io.MouseWheel != 0.0f) camera_.zoom(io.MouseWheel);
    // A click (press and release without dragging) picks.
    if (io.MouseReleased[0] && io.MouseDragMaxDistanceSqr[0] <= 9.0f) {
      if (auto hit = pick_at({io.MousePos.x, io.MousePos.y}))
        select(scene, hit->avatar, hit->joint);
      else
        scene.selected_joint = -1;
    }
  }
  if (io.WantCaptureKeyboard || !backend_.interactive()) return;
  auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
  if (pressed(GLFW_KEY_F)) frame_all(scene);
  if (pressed(GLFW_KEY_1)) apply_camera_preset(CameraPreset::Front, scene);
  if (pressed(GLFW_KEY_2)) apply_camera_preset(CameraPreset::Side, scene);
  if (pressed(GLFW_KEY_3)) apply_camera_preset(CameraPreset::Top, scene);
  if (pressed(GLFW_KEY_4) || pressed(GLFW_KEY_L))
    apply_camera_preset(CameraPreset::LeftHand, scene);
  if (pressed(GLFW_KEY_5) || pressed(GLFW_KEY_R))
    apply_camera_preset(CameraPreset::RightHand, scene);
  if (pressed(GLFW_KEY_H)) settings_.follow_hips = !settings_.follow_hips;
  if (pressed(GLFW_KEY_N))
    settings_.overlay = static_cast<OverlayMode>((static_cast<int>(settings_.overlay) + 1) % 4);
  if (pressed(GLFW_KEY_B)) settings_.panels.bones = !settings_.panels.bones;
  if (pressed(GLFW_KEY_C)) settings_.panels.connection = !settings_.panels.connection;
  if (pressed(GLFW_KEY_S)) settings_.panels.settings = !settings_.panels.settings;
  if (pressed(GLFW_KEY_T)) settings_.panels.status = !settings_.panels.status;
  if (pressed(GLFW_KEY_F1) || pressed(GLFW_KEY_SLASH))
    settings_.panels.help = !settings_.panels.help;
  if (pressed(GLFW_KEY_SPACE)) requests_.toggle_pause = true;
  if (ImGui::IsKeyPressed(GLFW_KEY_RIGHT, true)) requests_.step_frames = 1;
  if (ImGui::IsKeyPressed(GLFW_KEY_LEFT, true)) requests_.step_frames = -1;
  handle_playback_keys(scene);
  if (pressed(GLFW_KEY_ESCAPE)) scene.selected_joint = -1;
  if (pressed(GLFW_KEY_Q)) requests_.quit = true;
}

void Viewer::handle_playback_keys(const Scene& scene) {
  auto pressed = [](int key) { return ImGui::IsKeyPressed(key, false); };
  const ImGuiIO& io = ImGui::GetIO();
  const PlaybackView& p = scene.playback;
  if (p.frame_count > 0 && !io.KeyCtrl) {
    if (pressed(GLFW_KEY_HOME)) requests_.seek_frame = static_cast<double>(p.in_frame);
    if (pressed(GLFW_KEY_END)) requests_.seek_frame = static_cast<double>(p.out_frame);
    if (pressed(GLFW_KEY_I)) requests_.range = {std::min(p.frame, p.out_frame), p.out_frame};
    if (pressed(GLFW_KEY_O)) requests_.range = {p.in_frame, std::max(p.frame, p.in_frame)};
  }
  if (pressed(GLFW_KEY_F12)) {
    char name[64];
    std::snprintf(name, sizeof name, "mocap-viewer-%03d.png", ++screenshot_count_);
    request_screenshot(name);
  }
  if (io.KeyCtrl && pressed(GLFW_KEY_O)) open_dialog_requested_ = true;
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

  update_view_rect();
  if (camera_pending_ && !scene.avatars.empty()) {
    apply_camera_preset(settings_.camera, scene);
    camera_pending_ = false;
  }
  handle_input(scene);
  update_follow(scene);
  renderer_.build(scene);
  const auto t_scene = Clock::now();

  const glm::mat4 view_proj = camera_.projection(view_aspect()) * camera_.view();
  draw_labels(scene, view_proj);
  if (settings_.panels.connection) draw_connection_panel(connection);
  if (settings_.panels.settings) draw_settings_panel(scene);
  if (settings_.panels.bones) draw_bone_table(scene);
  if (settings_.panels.status) draw_status_line(scene);
  if (settings_.panels.menu) draw_main_menu(scene);
  if (settings_.panels.timeline) draw_timeline_panel(scene);
  if (settings_.panels.curves) draw_curves_panel(scene);
  if (settings_.panels.help) draw_help_panel();  // after the panels: on top of them
  draw_file_popups(scene);
  ImGui::Render();
  const auto t_ui = Clock::now();

  const glm::ivec2 fb = backend_.framebuffer_size();
  glm::vec3 grid_centre(0.0f);
  if (!scene.avatars.empty()) {
    const Avatar& av = scene.avatars[0];
    const int hips = hips_joint(av);
    if (hips >= 0) grid_centre = av.joint_position(static_cast<std::size_t>(hips));
  }
  // The 3D view's rectangle in framebuffer pixels (GL counts rows from the bottom).
  const glm::ivec2 display = backend_.display_size();
  const float sx = static_cast<float>(fb.x) / static_cast<float>(std::max(display.x, 1));
  const float sy = static_cast<float>(fb.y) / static_cast<float>(std::max(display.y, 1));
  const glm::ivec4 viewport(
      static_cast<int>(view_rect_.x * sx),
      static_cast<int>(static_cast<float>(fb.y) - (view_rect_.y + view_rect_.w) * sy),
      static_cast<int>(view_rect_.z * sx), static_cast<int>(view_rect_.w * sy));
  renderer_.draw(camera_, fb, viewport, grid_centre);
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
  if (backend_.should_close()) requests_.quit = true;
  return requests_;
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
