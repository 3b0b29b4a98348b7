# app/: the programs. mocap-viewer wires stream/ to viewer/; mocap-stream-sim is a sender.
file(GLOB MOCAP_VIEWER_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/viewer_*.cpp)
add_executable(mocap-viewer ${MOCAP_VIEWER_APP_SOURCES})
target_link_libraries(mocap-viewer PRIVATE mocap_stream mocap_warnings)
target_include_directories(mocap-viewer PRIVATE ${PROJECT_SOURCE_DIR})
if(MOCAP_BUILD_VIEWER)
  # The window session's logic (playback, background opens, settings), shared with the tests.
  add_library(mocap_app STATIC playback_source.cpp session_settings.cpp)
  target_include_directories(mocap_app PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(mocap_app PUBLIC mocap_viewer mocap_stream Threads::Threads
                        PRIVATE mocap_warnings)
  target_link_libraries(mocap-viewer PRIVATE mocap_viewer mocap_app)
  target_compile_definitions(mocap-viewer PRIVATE MOCAP_HAVE_VIEWER=1)
endif()

file(GLOB MOCAP_SIM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sim_*.cpp)
if(MOCAP_SIM_SOURCES)
  add_executable(mocap-stream-sim ${MOCAP_SIM_SOURCES})
  target_link_libraries(mocap-stream-sim PRIVATE mocap_stream mocap_warnings)
endif()

# Writes the procedural demo clip; its output is checked in as assets/demo.bvh.
add_executable(mocap-make-demo-clip make_demo_clip.cpp)
target_link_libraries(mocap-make-demo-clip PRIVATE mocap_stream mocap_warnings)
