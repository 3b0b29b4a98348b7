// File > Export: the dialog (screenshot, CSV table, clip, contact sheet). The viewer only asks
// (UiRequests::export_csv, export_clip); the app does the work.
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <glm/vec2.hpp>
#include <system_error>

#include "viewer/camera/camera_rig.h"
#include "viewer/dialogs/export_dialog.h"

namespace mocap::viewer {

void ExportDialog::request(int kind, bool positions) {
  kind_ = kind;
  if (kind == 1) positions_ = positions;
  requested_ = true;
}

void ExportDialog::draw(PanelContext& ctx) {
  const Scene& scene = ctx.scene;
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const ImVec2 centre(display.x * 0.5f, display.y * 0.5f);
  if (requested_) {
    requested_ = false;
    name_after_take(scene.file.path);
    ImGui::OpenPopup("Export");
  }
  ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (ImGui::BeginPopupModal(
          "Export", nullptr,
          ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
    draw_kind_choice(scene);
    const float field = std::min(420.0f, display.x - 160.0f);
    if (kind_ == kScreenshot) {
      ImGui::SetNextItemWidth(field);
      ImGui::InputText("path", screenshot_buffer_, sizeof screenshot_buffer_);
    } else if (kind_ == kCsv) {
      ImGui::SetNextItemWidth(field);
      ImGui::InputText("path", csv_buffer_, sizeof csv_buffer_);
      int what = positions_ ? 1 : 0;
      ImGui::RadioButton("angle table", &what, 0);
      ImGui::SameLine();
      ImGui::RadioButton("joint positions", &what, 1);
      positions_ = what == 1;
      int range = whole_clip_ ? 1 : 0;
      ImGui::RadioButton("current frame", &range, 0);
      ImGui::SameLine();
      if (scene.clip) {
        ImGui::RadioButton("whole clip", &range, 1);
      } else {
        ImGui::TextDisabled("(whole clip: open a file)");
        range = 0;
      }
      whole_clip_ = range == 1;
    } else {
      draw_clip_options(ctx);
    }
    if (ImGui::Button("Export")) {
      std::error_code ec;
      if (std::filesystem::exists(std::filesystem::path(target()), ec)) {
        ImGui::OpenPopup("Replace the file?");
      } else {
        submit(ctx);
        ImGui::CloseCurrentPopup();
      }
    }
    if (ImGui::BeginPopupModal(
            "Replace the file?", nullptr,
            ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings)) {
      ImGui::Text("%s already exists.", target());
      bool close_export = false;
      if (ImGui::Button("Replace it")) {
        submit(ctx);
        close_export = true;
        ImGui::CloseCurrentPopup();
      }
      ImGui::SameLine();
      if (ImGui::Button("Keep it (choose another name)")) ImGui::CloseCurrentPopup();
      ImGui::EndPopup();
      if (close_export) ImGui::CloseCurrentPopup();  // the Export dialog too
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

const char* ExportDialog::target() const {
  switch (kind_) {
    case kScreenshot:
      return screenshot_buffer_;
    case kCsv:
      return csv_buffer_;
    case kClip:
      return clip_buffer_;
    default:
      return sheet_buffer_;
  }
}

void ExportDialog::name_after_take(const std::string& take) {
  if (take.empty() || take == named_after_) return;
  named_after_ = take;
  std::filesystem::path stem(take);
  stem.replace_extension();
  const std::string base = stem.string();
  std::snprintf(screenshot_buffer_, sizeof screenshot_buffer_, "%s.png", base.c_str());
  std::snprintf(csv_buffer_, sizeof csv_buffer_, "%s-%s.csv", base.c_str(),
                positions_ ? "positions" : "angles");
  std::snprintf(clip_buffer_, sizeof clip_buffer_, "%s.mp4", base.c_str());
  std::snprintf(sheet_buffer_, sizeof sheet_buffer_, "%s-sheet.png", base.c_str());
}

void ExportDialog::submit(PanelContext& ctx) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  if (kind_ == kScreenshot) {
    ctx.screenshot_request = screenshot_buffer_;  // next frame, without this dialog
  } else if (kind_ == kCsv) {
    ctx.requests.export_csv = UiRequests::CsvExport{csv_buffer_, whole_clip_, positions_};
  } else {
    UiRequests::ClipExport e;
    e.contact_sheet = kind_ == kSheet;
    e.path = e.contact_sheet ? sheet_buffer_ : clip_buffer_;
    e.fps = clip_fps_;
    e.count = sheet_count_;
    e.panels = clip_panels_;
    const glm::ivec2 fallback =
        e.contact_sheet ? glm::ivec2(320, 180)
                        : glm::ivec2(static_cast<int>(display.x), static_cast<int>(display.y));
    e.width = clip_size_[0] > 0 ? clip_size_[0] : fallback.x;
    e.height = clip_size_[1] > 0 ? clip_size_[1] : fallback.y;
    e.orbit = ctx.camera.free_view();
    ctx.requests.export_clip = e;
  }
}

// What to export: a clip and a contact sheet only with a file open, a clip only in a build
// with a video encoder.
void ExportDialog::draw_kind_choice(const Scene& scene) {
  ImGui::RadioButton("screenshot (PNG)", &kind_, kScreenshot);
  ImGui::SameLine();
  ImGui::RadioButton("table (CSV)", &kind_, kCsv);
  if (!scene.clip) {
    if (kind_ >= kClip) kind_ = kScreenshot;
    return;
  }
  if (scene.can_export_clips) {
    ImGui::SameLine();
    ImGui::RadioButton("clip", &kind_, kClip);
  } else if (kind_ == kClip) {
    kind_ = kSheet;
  }
  ImGui::SameLine();
  ImGui::RadioButton("contact sheet", &kind_, kSheet);
  if (!scene.can_export_clips) ImGui::TextDisabled("(no clips: this build has no video encoder)");
}

// A clip or a contact sheet: the path (its extension picks the format), size, rate or tiles.
void ExportDialog::draw_clip_options(PanelContext& ctx) {
  const float field = std::min(420.0f, ImGui::GetIO().DisplaySize.x - 160.0f);
  ImGui::SetNextItemWidth(field);
  if (kind_ == kClip) {
    ImGui::InputText("path", clip_buffer_, sizeof clip_buffer_);
    ImGui::TextDisabled(".mp4 (H.264), .gif or .webm (VP9)");
    ImGui::SetNextItemWidth(120);
    ImGui::InputInt("frames/s (0: the take's)", &clip_fps_);
    clip_fps_ = std::clamp(clip_fps_, 0, 240);
  } else {
    ImGui::InputText("path", sheet_buffer_, sizeof sheet_buffer_);
    ImGui::SetNextItemWidth(120);
    ImGui::InputInt("tiles", &sheet_count_);
    sheet_count_ = std::clamp(sheet_count_, 1, 400);
  }
  ImGui::SetNextItemWidth(160);
  ImGui::InputInt2(kind_ == kClip ? "size (0: the window's)" : "tile size (0: 320x180)",
                   clip_size_);
  for (int& v : clip_size_) v = std::clamp(v, 0, 7680) & ~1;  // even: H.264 needs it
  ImGui::Checkbox("with the panels shown", &clip_panels_);
  const PlaybackView& p = ctx.scene.playback;
  ImGui::TextDisabled("frames %zu..%zu (the in/out range), this camera, labels and trail",
                      p.in_frame, p.out_frame);
}

}  // namespace mocap::viewer
