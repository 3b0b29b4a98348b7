// The in-process twin of a `mocap-viewer --headless --screenshot` run: the same command line
// parsed by the options table, the same Session (file, start options, --select, --trail) and
// the same three frames as app/programs/viewer_window.cpp's write_screenshot, so a golden test can
// check what the binary's image means through the twin's camera, text and labels (after
// check_twin_agrees has shown that the two images are the same).
#pragma once
#include <CLI/CLI.hpp>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "app/session/session.h"
#include "app/cli/viewer_options.h"
#include "golden_semantics.h"

namespace mocap::test {

// The words of a command line as a shell splits it: spaces separate, '...' quotes.
inline std::vector<std::string> split_command_line(const std::string& text) {
  std::vector<std::string> words;
  std::string word;
  bool quoted = false, any = false;
  for (const char c : text) {
    if (c == '\'') {
      quoted = !quoted;
      any = true;
    } else if (c == ' ' && !quoted) {
      if (any) words.push_back(word);
      word.clear();
      any = false;
    } else {
      word += c;
      any = true;
    }
  }
  if (any) words.push_back(word);
  return words;
}

struct CommandLineTwin {
  std::unique_ptr<app::Session> session;
  InProcessRender render;
  viewer::Scene& scene() { return session->scene(); }
};

// Renders `args` (the screenshot's options, without --headless --screenshot) in process.
inline CommandLineTwin render_command_line(const std::string& args) {
  app::ViewerOptions o;
  CLI::App cli;
  cli.allow_windows_style_options(false);
  app::add_command_line(cli, o);
  std::vector<std::string> words = split_command_line(args);
  words.insert(words.begin(), {"--headless", "--screenshot", "twin.png"});
  std::reverse(words.begin(), words.end());  // CLI11 takes them last first
  cli.parse(words);
  app::finish_command_line(cli, o);
  viewer::ViewerSettings& settings = o.view;
  std::string error;
  REQUIRE_MESSAGE(
      viewer::parse_panels(o.panels.empty() ? "none" : o.panels, settings.panels, error), error);
  settings.deterministic = true;
  CommandLineTwin t;
  t.session = std::make_unique<app::Session>(std::nullopt, o);
  REQUIRE(t.session->open_start_scene(o, settings) == 0);
  InProcessRender& r = t.render;
  r.backend = viewer::make_offscreen_backend(o.width, o.height, error);
  REQUIRE_MESSAGE(r.backend, error);
  r.view = std::make_unique<viewer::Viewer>(*r.backend, settings);
  REQUIRE_MESSAGE(r.view->init(error), error);
  viewer::Scene& scene = t.session->scene();
  if (scene.selected_joint >= 0) r.view->select(scene, 0, scene.selected_joint);
  REQUIRE(t.session->start_live(o, r.view->settings()) == 0);
  for (int i = 0; i < 3; ++i) {  // as write_screenshot: --play moves the fixed clock
    if (i) t.session->step_playback(1.0 / 60.0);
    r.view->frame(scene, t.session->connection(), 1.0f / 60.0f);
  }
  capture_frame(r);
  return t;
}

// The twin of the binary's image `shot` made with `args`, checked to agree with it.
inline CommandLineTwin twin_of(const Image& shot, const std::string& args) {
  CommandLineTwin t = render_command_line(args);
  check_twin_agrees(shot, t.render);
  return t;
}

}  // namespace mocap::test
