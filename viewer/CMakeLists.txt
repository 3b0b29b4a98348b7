# viewer/: OpenGL 3.3 rendering, cameras, ImGui panels, window and offscreen contexts.
# Knows nothing of sockets. One library; its files are grouped by job:
#   (top)     the Viewer's frame, the Scene it is handed, the docked layout, number text
#   render/   render backends (window, offscreen), shader programs, meshes, the scene renderer,
#             the avatars' drawing and labels
#   camera/   the orbit camera and the rig that frames and follows the actor
#   input/    the input queue (ImGui 1.86 has none) and picking
#   panels/   the docked panels, one header and one source each
#   dialogs/  the main menu, File > Open and File > Export
add_library(mocap_viewer STATIC
  viewer.cpp viewer_input.cpp scene.cpp layout.cpp number_format.cpp
  render/render_backend.cpp render/gl_program.cpp render/scene_renderer.cpp
  render/solid_meshes.cpp render/avatar_layer.cpp render/labels.cpp
  camera/orbit_camera.cpp camera/camera_rig.cpp
  input/input_queue.cpp input/picking.cpp
  panels/connection_panel.cpp panels/live_banner.cpp panels/settings_panel.cpp
  panels/status_line.cpp panels/help_panel.cpp panels/bone_table.cpp
  panels/timeline_panel.cpp panels/curves_panel.cpp
  dialogs/file_menu.cpp dialogs/open_dialog.cpp dialogs/export_dialog.cpp
  dialogs/quit_dialog.cpp)
# The offscreen context is the system's: OSMesa, or an invisible window where there is none.
if(WIN32)
  target_sources(mocap_viewer PRIVATE render/render_backend_hidden.cpp)
else()
  target_sources(mocap_viewer PRIVATE render/render_backend_osmesa.cpp)
endif()
target_include_directories(mocap_viewer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mocap_viewer PUBLIC mocap_model mocap_analysis mocap_imgui mocap_glad glfw
                                   mocap_offscreen_gl mocap_stb mocap_shaders PRIVATE mocap_warnings)
