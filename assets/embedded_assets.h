// Data files embedded at build time from this folder: demo.bvh, the demo clip that
// mocap-viewer --demo streams (written by mocap-make-demo-clip from stream/demo_clip.cpp).
#pragma once
#include <string_view>

namespace mocap::assets {
// The contents of the asset file with this name (e.g. "demo.bvh"); empty if there is none.
std::string_view source(std::string_view file_name);
}  // namespace mocap::assets
