# Embeds every shader file into the binary, so the program runs from any directory.
file(GLOB MOCAP_SHADER_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.vert
     ${CMAKE_CURRENT_SOURCE_DIR}/*.frag)
set(EMBEDDED_CPP ${CMAKE_CURRENT_BINARY_DIR}/shaders_embedded.cpp)
add_custom_command(
  OUTPUT ${EMBEDDED_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${EMBEDDED_CPP} "-DFILES=${MOCAP_SHADER_FILES}" -DNAMESPACE=mocap::shaders
          -P ${PROJECT_SOURCE_DIR}/third_party/embed_files.cmake
  DEPENDS ${MOCAP_SHADER_FILES} ${PROJECT_SOURCE_DIR}/third_party/embed_files.cmake
  COMMENT "Embedding shaders"
  VERBATIM)
add_library(mocap_shaders STATIC ${EMBEDDED_CPP} embedded_shaders.h)
target_include_directories(mocap_shaders PUBLIC ${PROJECT_SOURCE_DIR})
