# viewer/: OpenGL 3.3 rendering, cameras, ImGui panels, window and offscreen contexts.
# Knows nothing of sockets.
add_library(mocap_viewer STATIC
  render_backend.cpp scene.cpp scene_renderer.cpp orbit_camera.cpp picking.cpp
  layout.cpp camera_rig.cpp avatar_layer.cpp labels.cpp gl_program.cpp solid_meshes.cpp
  viewer.cpp viewer_input.cpp input_queue.cpp
  panel_connection.cpp live_banner.cpp panel_settings.cpp bone_table.cpp panel_file.cpp panel_export.cpp panel_timeline.cpp
  panel_curves.cpp number_format.cpp)
target_include_directories(mocap_viewer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mocap_viewer PUBLIC mocap_model mocap_analysis mocap_imgui mocap_glad glfw
                                   PkgConfig::OSMESA mocap_shaders PRIVATE mocap_warnings)
