// InputQueue: queueing and the one-change-per-frame replay.
#include "viewer/input/input_queue.h"

#include <glad/gl.h>
// clang-format off
#include <GLFW/glfw3.h>
// clang-format on

#include <algorithm>

namespace mocap::viewer {

void InputQueue::push(const Event& e) {
  if (events_.size() >= kCapacity) {
    ++dropped_;
    return;
  }
  events_.push_back(e);
}

void InputQueue::push_key(int key, int action) {
  if (action == GLFW_REPEAT || key < 0 || key >= static_cast<int>(keys_changed_.size())) return;
  push({Kind::Key, action == GLFW_PRESS, key, 0, 0});
}

void InputQueue::push_char(unsigned int codepoint) {
  push({Kind::Char, false, static_cast<int>(codepoint), 0, 0});
}

void InputQueue::push_button(int button, int action) {
  if (button < 0 || button >= 5) return;
  push({Kind::Button, action == GLFW_PRESS, button, 0, 0});
}

void InputQueue::push_scroll(double dx, double dy) {
  push({Kind::Scroll, false, 0, static_cast<float>(dx), static_cast<float>(dy)});
}

namespace {

bool is_modifier(int key) {
  switch (key) {
    case GLFW_KEY_LEFT_CONTROL:
    case GLFW_KEY_RIGHT_CONTROL:
    case GLFW_KEY_LEFT_SHIFT:
    case GLFW_KEY_RIGHT_SHIFT:
    case GLFW_KEY_LEFT_ALT:
    case GLFW_KEY_RIGHT_ALT:
    case GLFW_KEY_LEFT_SUPER:
    case GLFW_KEY_RIGHT_SUPER:
      return true;
    default:
      return false;
  }
}

}  // namespace

void InputQueue::replay(ImGuiIO& io) {
  keys_changed_.reset();
  bool buttons_changed[5] = {false, false, false, false, false};
  bool other_key_changed = false;
  std::size_t used = 0;
  for (; used < events_.size(); ++used) {
    const Event& e = events_[used];
    if (e.kind == Kind::Key) {
      const auto k = static_cast<std::size_t>(e.code);
      if (io.KeysDown[k] == e.down) continue;  // no change (a release after focus loss)
      if (keys_changed_[k]) break;             // this key changed already: next frame
      // A modifier changing after another key did waits for the next frame, so that the
      // key is seen with the modifiers it was pressed with: xdotool's ctrl+o (and a quick
      // hand) releases Ctrl before O, both between two frames.
      const bool modifier = is_modifier(e.code);
      if (modifier && other_key_changed) break;
      io.KeysDown[k] = e.down;
      keys_changed_[k] = true;
      other_key_changed = other_key_changed || !modifier;
    } else if (e.kind == Kind::Button) {
      const auto b = static_cast<std::size_t>(e.code);
      if (buttons_[b] == e.down) continue;
      if (buttons_changed[b]) break;
      buttons_[b] = e.down;
      buttons_changed[b] = true;
    } else if (e.kind == Kind::Char) {
      io.AddInputCharacter(static_cast<unsigned int>(e.code));
    } else {
      io.MouseWheelH += e.dx;
      io.MouseWheel += e.dy;
    }
  }
  events_.erase(events_.begin(), events_.begin() + static_cast<std::ptrdiff_t>(used));
  for (int b = 0; b < 5; ++b) io.MouseDown[b] = buttons_[b];
  io.KeyCtrl = io.KeysDown[GLFW_KEY_LEFT_CONTROL] || io.KeysDown[GLFW_KEY_RIGHT_CONTROL];
  io.KeyShift = io.KeysDown[GLFW_KEY_LEFT_SHIFT] || io.KeysDown[GLFW_KEY_RIGHT_SHIFT];
  io.KeyAlt = io.KeysDown[GLFW_KEY_LEFT_ALT] || io.KeysDown[GLFW_KEY_RIGHT_ALT];
  io.KeySuper = io.KeysDown[GLFW_KEY_LEFT_SUPER] || io.KeysDown[GLFW_KEY_RIGHT_SUPER];
}

}  // namespace mocap::viewer
