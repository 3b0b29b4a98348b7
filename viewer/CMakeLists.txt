# viewer/: OpenGL 3.3 rendering, cameras, ImGui panels, window and offscreen contexts.
# Knows nothing of sockets. Every .cpp in this folder is part of the library.
file(GLOB MOCAP_VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mocap_viewer STATIC ${MOCAP_VIEWER_SOURCES})
target_include_directories(mocap_viewer PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mocap_viewer PUBLIC mocap_stream mocap_imgui mocap_glad glfw PkgConfig::OSMESA
                                   mocap_shaders PRIVATE mocap_warnings)
