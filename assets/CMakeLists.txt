# Embeds the project's own data files (the demo clip) into the binary, as shaders/ does,
# so mocap-viewer --demo runs from any directory.
file(GLOB MOCAP_ASSET_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.bvh)
set(EMBEDDED_CPP ${CMAKE_CURRENT_BINARY_DIR}/assets_embedded.cpp)
add_custom_command(
  OUTPUT ${EMBEDDED_CPP}
  COMMAND ${CMAKE_COMMAND} -DOUT=${EMBEDDED_CPP} "-DFILES=${MOCAP_ASSET_FILES}" -DNAMESPACE=mocap::assets
          -P ${PROJECT_SOURCE_DIR}/third_party/embed_files.cmake
  DEPENDS ${MOCAP_ASSET_FILES} ${PROJECT_SOURCE_DIR}/third_party/embed_files.cmake
  COMMENT "Embedding assets"
  VERBATIM)
add_library(mocap_assets STATIC ${EMBEDDED_CPP} embedded_assets.h)
target_include_directories(mocap_assets PUBLIC ${PROJECT_SOURCE_DIR})
