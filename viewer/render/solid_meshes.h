// The solid meshes of the skeleton as vertex soups (position, normal; triangles), in the
// two-point instance form the solid shader takes: y in 0..1 from the start to the end.
#pragma once
#include <vector>

namespace mocap::viewer {

// A tapered bone: narrow at the joint, widest near the parent end, tapering to the child.
std::vector<float> bone_mesh_data();
// A UV sphere (start = centre - r, end = centre + r).
std::vector<float> sphere_mesh_data();

}  // namespace mocap::viewer
