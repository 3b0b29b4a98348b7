# The programs:
#   mocap-viewer          the viewer: command line, one-shot file commands, headless record,
#                         the window session (when the viewer library is built)
#   mocap-stream-sim      a sender emulator that speaks the wire as Axis Neuron does
#   mocap-make-demo-clip  writes the procedural demo clip checked in as assets/demo.bvh
add_executable(mocap-viewer viewer_main.cpp viewer_info.cpp viewer_export.cpp viewer_record.cpp
                            viewer_window.cpp)
target_include_directories(mocap-viewer PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(mocap-viewer PRIVATE mocap_stream mocap_app_demo mocap_app_options mocap_docs
                                           mocap_warnings)
if(MOCAP_BUILD_VIEWER)
  target_link_libraries(mocap-viewer PRIVATE mocap_viewer mocap_app)
  target_compile_definitions(mocap-viewer PRIVATE MOCAP_HAVE_VIEWER=1)
endif()

add_executable(mocap-stream-sim sim_main.cpp)
target_link_libraries(mocap-stream-sim PRIVATE mocap_stream mocap_docs mocap_warnings)

add_executable(mocap-make-demo-clip make_demo_clip.cpp)
target_link_libraries(mocap-make-demo-clip PRIVATE mocap_stream mocap_warnings)

# The programs stay in build/<preset>/app/, where the README and users' scripts run them.
set_target_properties(mocap-viewer mocap-stream-sim mocap-make-demo-clip PROPERTIES
                      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app)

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
