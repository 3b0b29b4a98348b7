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

# The one Ctrl+C / SIGTERM flag of the long one-shot commands (headless record, exports).
add_library(mocap_interrupt STATIC interrupt.cpp)
target_include_directories(mocap_interrupt PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mocap_interrupt PRIVATE mocap_warnings)

# Clips and contact sheets without GL: FFmpeg encoding of RGBA frames (H.264/MP4, GIF with a
# palette, VP9/WebM), the encoder thread, the contact sheet's grid, the progress bar.
if(MOCAP_BUILD_VIDEO)
  add_library(mocap_video STATIC video_encoder.cpp gif_palette.cpp video_encode_thread.cpp
                                 contact_sheet.cpp progress_bar.cpp)
  target_include_directories(mocap_video PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(mocap_video PUBLIC Threads::Threads mocap_interrupt mocap_platform PRIVATE PkgConfig::FFMPEG
                                                                    mocap_warnings)
endif()

# Man pages and bash completions written from the programs' own command lines.
add_library(mocap_docs STATIC command_docs.cpp program_docs.cpp)
target_include_directories(mocap_docs PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(mocap_docs PRIVATE MOCAP_VERSION="${PROJECT_VERSION}")
target_link_libraries(mocap_docs PRIVATE mocap_cli11 mocap_warnings)
if(MOCAP_BUILD_VIDEO)
  target_link_libraries(mocap_video PUBLIC mocap_platform)  # the progress bar's is_terminal
endif()

add_executable(mocap-viewer viewer_main.cpp viewer_info.cpp viewer_export.cpp viewer_record.cpp
                            viewer_window.cpp viewer_docs.cpp)
target_include_directories(mocap-viewer PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(mocap-viewer PRIVATE mocap_stream mocap_app_demo mocap_app_options mocap_docs
                                           mocap_interrupt mocap_warnings)
if(MOCAP_BUILD_VIEWER)
  # The window session's logic (playback, background opens, settings) and the live wiring,
  # shared with the tests.
  add_library(mocap_app STATIC playback_source.cpp live_source.cpp session.cpp window_export.cpp)
  target_include_directories(mocap_app PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(mocap_app PUBLIC mocap_viewer mocap_stream mocap_app_demo mocap_app_options
                                         Threads::Threads PRIVATE mocap_warnings)
  # --video / --contact-sheet: rendered here, encoded by mocap_video.
  if(MOCAP_BUILD_VIDEO)
    target_sources(mocap_app PRIVATE frame_export_file.cpp frame_export_live.cpp)
    target_link_libraries(mocap_app PUBLIC mocap_video PRIVATE PkgConfig::FFMPEG)
  else()
    target_sources(mocap_app PRIVATE frame_export_none.cpp)
  endif()
  target_compile_definitions(mocap_app PRIVATE MOCAP_HAVE_VIEWER=1)
  target_link_libraries(mocap-viewer PRIVATE mocap_viewer mocap_app)
  target_compile_definitions(mocap-viewer PRIVATE MOCAP_HAVE_VIEWER=1)
endif()

add_executable(mocap-stream-sim sim_main.cpp)
target_link_libraries(mocap-stream-sim PRIVATE mocap_stream mocap_docs mocap_warnings)

add_executable(mocap-make-demo-clip make_demo_clip.cpp)
target_link_libraries(mocap-make-demo-clip PRIVATE mocap_stream mocap_warnings)

# The installed programs (mocap-make-demo-clip only builds assets/demo.bvh: not installed).
install(TARGETS mocap-viewer mocap-stream-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Each installed program prints its man page and bash completion; the build keeps them.
if(NOT CMAKE_CROSSCOMPILING)
  set(docs_dir ${CMAKE_CURRENT_BINARY_DIR}/docs)
  set(doc_files)
  foreach(program mocap-viewer mocap-stream-sim)
    foreach(kind man-page bash-completion)
      set(out ${docs_dir}/${program}.1)
      if(kind STREQUAL "bash-completion")
        set(out ${docs_dir}/completions/${program})
      endif()
      add_custom_command(
        OUTPUT ${out}
        COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${program}> -DARG=--print-${kind} -DOUT=${out}
                -P ${PROJECT_SOURCE_DIR}/third_party/run_to_file.cmake
        DEPENDS ${program} ${PROJECT_SOURCE_DIR}/third_party/run_to_file.cmake
        COMMENT "Writing the ${kind} of ${program}"
        VERBATIM)
      list(APPEND doc_files ${out})
    endforeach()
    install(FILES ${docs_dir}/${program}.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
    install(FILES ${docs_dir}/completions/${program}
            DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
  endforeach()
  add_custom_target(mocap_docs_files ALL DEPENDS ${doc_files})
endif()
