// A Viewer on a real OSMesa context for in-process tests, with one avatar (the Neuron
// T-pose until a test gives it another skeleton).
#pragma once
#include <doctest/doctest.h>

#include <memory>
#include <string>

#include "stream/model/neuron_skeleton.h"
#include "test_support.h"
#include "viewer/render/render_backend.h"
#include "viewer/viewer.h"

namespace mocap::test {

struct OffscreenViewer {
  std::unique_ptr<viewer::RenderBackend> backend;
  std::unique_ptr<viewer::Viewer> view;
  viewer::Scene scene;
  viewer::ConnectionView connection;

  explicit OffscreenViewer(viewer::ViewerSettings settings = {}, int w = 480, int h = 270) {
    std::string error;
    backend = viewer::make_offscreen_backend(w, h, error);
    REQUIRE_MESSAGE(backend, error);
    view = std::make_unique<viewer::Viewer>(*backend, settings);
    REQUIRE_MESSAGE(view->init(error), error);
    scene.avatars.emplace_back();
    scene.avatars.back().set_skeleton(neuron_skeleton({}));
  }
  void frame() { view->frame(scene, connection, 1.0f / 60.0f); }
  int joint(const char* name) const { return scene.avatars[0].skeleton.find(name); }
  glm::vec3 position(const char* name) const {
    return scene.avatars[0].joint_position(static_cast<std::size_t>(joint(name)));
  }
};

}  // namespace mocap::test
