// Shader sources embedded at build time from the .vert/.frag files in this folder.
#pragma once
#include <string_view>

namespace mocap::shaders {
// The text of the shader file with this name (e.g. "bone.vert"); empty if there is none.
std::string_view source(std::string_view file_name);
}  // namespace mocap::shaders
