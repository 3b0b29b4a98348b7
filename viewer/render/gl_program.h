// A shader program from two of the embedded GLSL sources (shaders/), compiled and linked.
#pragma once
#include <string>
#include <string_view>

namespace mocap::viewer {

// The program's GL name, or 0 with `error` naming the shader and its log.
unsigned link_program(std::string_view vert, std::string_view frag, std::string& error);

}  // namespace mocap::viewer
