// InputQueue with synthetic GLFW events: a tap whose press and release arrive between the
// same two frames is down for one frame and up the next; events keep their order; a held
// button stays down; the queue is bounded.
#include <doctest/doctest.h>
#include <imgui.h>

#include <GLFW/glfw3.h>

#include "viewer/input/input_queue.h"

using mocap::viewer::InputQueue;

namespace {
struct ImGuiFixture {
  ImGuiContext* ctx = ImGui::CreateContext();
  ~ImGuiFixture() { ImGui::DestroyContext(ctx); }
  ImGuiIO& io() { return ImGui::GetIO(); }
};
}  // namespace

TEST_CASE("input queue: a tap inside one frame is down one frame, up the next") {
  ImGuiFixture f;
  InputQueue q;
  q.push_key(GLFW_KEY_F12, GLFW_PRESS);
  q.push_key(GLFW_KEY_F12, GLFW_RELEASE);
  q.push_key(GLFW_KEY_F12, GLFW_PRESS);  // a second tap before the next frame
  q.push_key(GLFW_KEY_F12, GLFW_RELEASE);
  q.replay(f.io());
  CHECK(f.io().KeysDown[GLFW_KEY_F12]);
  q.replay(f.io());
  CHECK_FALSE(f.io().KeysDown[GLFW_KEY_F12]);
  q.replay(f.io());
  CHECK(f.io().KeysDown[GLFW_KEY_F12]);  // the second tap counts too
  q.replay(f.io());
  CHECK_FALSE(f.io().KeysDown[GLFW_KEY_F12]);
  CHECK(q.pending() == 0);
}

TEST_CASE("input queue: different keys change in the same frame, repeats are ignored") {
  ImGuiFixture f;
  InputQueue q;
  q.push_key(GLFW_KEY_LEFT_CONTROL, GLFW_PRESS);
  q.push_key(GLFW_KEY_O, GLFW_PRESS);
  q.push_key(GLFW_KEY_O, GLFW_REPEAT);
  q.replay(f.io());
  CHECK(f.io().KeysDown[GLFW_KEY_O]);
  CHECK(f.io().KeyCtrl);
  CHECK(q.pending() == 0);
}

TEST_CASE("input queue: Ctrl released before O between two frames still makes Ctrl+O") {
  // xdotool key ctrl+o releases in the order it pressed: Ctrl up comes before O up.
  ImGuiFixture f;
  InputQueue q;
  q.push_key(GLFW_KEY_LEFT_CONTROL, GLFW_PRESS);
  q.push_key(GLFW_KEY_O, GLFW_PRESS);
  q.push_key(GLFW_KEY_LEFT_CONTROL, GLFW_RELEASE);
  q.push_key(GLFW_KEY_O, GLFW_RELEASE);
  q.replay(f.io());
  CHECK(f.io().KeysDown[GLFW_KEY_O]);
  CHECK(f.io().KeyCtrl);    // the frame that sees O down sees Ctrl down too
  CHECK(q.pending() == 2);  // Ctrl's release waits for the next frame
  q.replay(f.io());
  CHECK_FALSE(f.io().KeyCtrl);
  CHECK_FALSE(f.io().KeysDown[GLFW_KEY_O]);
  CHECK(q.pending() == 0);
}

TEST_CASE("input queue: a short click and a held button, in order") {
  ImGuiFixture f;
  InputQueue q;
  q.push_button(0, GLFW_PRESS);
  q.push_button(0, GLFW_RELEASE);
  q.push_button(1, GLFW_PRESS);  // after the release: waits for it
  q.push_scroll(0.0, 2.0);
  q.replay(f.io());
  CHECK(f.io().MouseDown[0]);
  CHECK_FALSE(f.io().MouseDown[1]);
  q.replay(f.io());
  CHECK_FALSE(f.io().MouseDown[0]);
  CHECK(f.io().MouseDown[1]);
  CHECK(f.io().MouseWheel == 2.0f);
  q.replay(f.io());
  CHECK(f.io().MouseDown[1]);  // held
}

TEST_CASE("input queue: bounded, the excess counted") {
  InputQueue q;
  for (std::size_t i = 0; i < InputQueue::kCapacity + 10; ++i) q.push_char('a');
  CHECK(q.pending() == InputQueue::kCapacity);
  CHECK(q.dropped() == 10);
}
