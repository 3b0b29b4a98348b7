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

# Desktop integration, installed with the programs: the menu entry (validated by
# desktop-file-validate in tests), the icon and the shared-MIME type of .bvh files, so a
# file manager opens takes with mocap-viewer. Debian's triggers refresh both databases.
if(NOT WIN32)  # the desktop entry, icon and MIME type; Windows: the installer's registry
  install(FILES mocap-viewer.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
  install(FILES mocap-viewer.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
  install(FILES mocap-viewer-bvh.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages
          RENAME mocap-viewer.xml)
endif()
