// GLFW's key, char, mouse-button and scroll events queued as they arrive and replayed into
// ImGui once a frame: ImGui 1.86 has no input queue, so a tap between two frames would never
// be seen. Each frame applies events until one would change a key or button a second time;
// the rest wait, so every press is seen down for a frame, with the modifiers it was pressed with.
#pragma once
#include <imgui.h>

#include <bitset>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace mocap::viewer {

class InputQueue {
 public:
  static constexpr std::size_t kCapacity = 1024;  // beyond this, new events are dropped

  InputQueue() { events_.reserve(kCapacity); }
  // GLFW actions: GLFW_PRESS (1), GLFW_RELEASE (0), GLFW_REPEAT (2, ignored: ImGui repeats
  // held keys itself).
  void push_key(int key, int action);
  void push_char(unsigned int codepoint);
  void push_button(int button, int action);
  void push_scroll(double dx, double dy);
  // After the platform backend's NewFrame: applies this frame's share of the events to `io`
  // and sets io.MouseDown from the replayed button state.
  void replay(ImGuiIO& io);
  std::size_t pending() const { return events_.size(); }
  std::uint64_t dropped() const { return dropped_; }

 private:
  enum class Kind : std::uint8_t { Key, Char, Button, Scroll };
  struct Event {
    Kind kind;
    bool down;
    int code;  // key, button or codepoint
    float dx, dy;
  };
  void push(const Event& e);

  std::vector<Event> events_;
  bool buttons_[5] = {false, false, false, false, false};
  std::bitset<512> keys_changed_;
  std::uint64_t dropped_ = 0;
};

}  // namespace mocap::viewer
