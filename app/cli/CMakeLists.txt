# mocap-viewer's options table (command line, by-name get/set) and settings.ini, its
# persisted rows; no GL (it names the viewer's plain settings struct, a header), so the
# unit tests use it too.
# Its man page and completion (viewer_docs.cpp) come with it, so the unit tests read them.
add_library(mocap_app_options STATIC viewer_options.cpp settings.cpp viewer_docs.cpp)
target_include_directories(mocap_app_options PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mocap_app_options PUBLIC mocap_model mocap_net mocap_docs
                                        PRIVATE mocap_warnings)

# Man pages and bash completions written from the programs' own command lines.
add_library(mocap_docs STATIC command_docs.cpp program_docs.cpp)
target_include_directories(mocap_docs PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(mocap_docs PRIVATE MOCAP_VERSION="${PROJECT_VERSION}")
target_link_libraries(mocap_docs PRIVATE mocap_cli11 mocap_warnings)
