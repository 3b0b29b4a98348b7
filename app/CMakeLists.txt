# app/: the programs and the wiring between stream/ and viewer/. Every file is listed by name.
#   mocap-viewer          the viewer: command line, one-shot file commands, headless record,
#                         the window session (when the viewer library is built)
#   mocap-stream-sim      a sender emulator that speaks the wire as Axis Neuron does
#   mocap-make-demo-clip  writes the procedural demo clip checked in as assets/demo.bvh

# mocap-viewer's options table (command line, by-name get/set) and settings.ini, its
# persisted rows; no GL (it names the viewer's plain settings struct, a header), so the
# unit tests use it too.
add_library(mocap_app_options STATIC viewer_options.cpp settings.cpp)
target_include_directories(mocap_app_options PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mocap_app_options PUBLIC mocap_model mocap_net PRIVATE mocap_warnings)

# The in-process demo sender, shared with the tests; needs no viewer (headless --record).
add_library(mocap_app_demo STATIC demo_source.cpp)
target_include_directories(mocap_app_demo PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mocap_app_demo PUBLIC mocap_stream mocap_assets PRIVATE mocap_warnings)

add_executable(mocap-viewer viewer_main.cpp viewer_info.cpp viewer_export.cpp viewer_record.cpp
                            viewer_window.cpp)
target_include_directories(mocap-viewer PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(mocap-viewer PRIVATE mocap_stream mocap_app_demo mocap_app_options
                                           mocap_warnings)
if(MOCAP_BUILD_VIEWER)
  # The window session's logic (playback, background opens, settings) and the live wiring,
  # shared with the tests.
  add_library(mocap_app STATIC playback_source.cpp live_source.cpp session.cpp)
  target_include_directories(mocap_app PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(mocap_app PUBLIC mocap_viewer mocap_stream mocap_app_demo mocap_app_options
                                         Threads::Threads PRIVATE mocap_warnings)
  target_compile_definitions(mocap_app PRIVATE MOCAP_HAVE_VIEWER=1)
  target_link_libraries(mocap-viewer PRIVATE mocap_viewer mocap_app)
  target_compile_definitions(mocap-viewer PRIVATE MOCAP_HAVE_VIEWER=1)
endif()

add_executable(mocap-stream-sim sim_main.cpp)
target_link_libraries(mocap-stream-sim PRIVATE mocap_stream mocap_warnings)

add_executable(mocap-make-demo-clip make_demo_clip.cpp)
target_link_libraries(mocap-make-demo-clip PRIVATE mocap_stream mocap_warnings)
