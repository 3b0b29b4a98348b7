# The in-process demo sender, shared with the tests; needs no viewer (headless --record).
add_library(mocap_app_demo STATIC demo_source.cpp)
target_include_directories(mocap_app_demo PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mocap_app_demo PUBLIC mocap_stream mocap_assets PRIVATE mocap_warnings)

if(MOCAP_BUILD_VIEWER)
  # The window session's logic (playback, background opens, settings) and the live wiring,
  # shared with the tests; the export child and --video live in ../export.
  add_library(mocap_app STATIC playback_source.cpp live_source.cpp session.cpp
                               ../export/window_export.cpp)
  target_include_directories(mocap_app PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(mocap_app PUBLIC mocap_viewer mocap_stream mocap_app_demo mocap_app_options
                                         Threads::Threads PRIVATE mocap_warnings)
  target_compile_definitions(mocap_app PRIVATE MOCAP_HAVE_VIEWER=1)
endif()
