# Top level of the Perception Neuron live viewer: one folder = one library or program.
cmake_minimum_required(VERSION 3.25)
project(mocap_viewer VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# ccache where installed: several work trees and the sanitizer stages share compiled objects.
find_program(MOCAP_CCACHE ccache)
if(MOCAP_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${MOCAP_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${MOCAP_CCACHE})
endif()
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MOCAP_BUILD_VIEWER "Build the OpenGL viewer (needs GLFW, ImGui, OSMesa)" ON)
option(MOCAP_BUILD_TESTS "Build the tests and benchmarks" ON)
option(MOCAP_BUILD_VIDEO "Build --video and --contact-sheet (needs FFmpeg's libraries)" ON)
option(MOCAP_FUZZ "Build libFuzzer targets (clang only)" OFF)
set(MOCAP_SANITIZE "" CACHE STRING "Sanitizers, e.g. address,undefined or thread")

# Warnings on and kept at zero; third-party headers come in as SYSTEM.
add_library(mocap_warnings INTERFACE)
if(MSVC)
  target_compile_options(mocap_warnings INTERFACE /W4)
else()
  target_compile_options(mocap_warnings INTERFACE -Wall -Wextra)
endif()

if(MOCAP_SANITIZE)
  add_compile_options(-fsanitize=${MOCAP_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${MOCAP_SANITIZE})
endif()

if(MOCAP_FUZZ)
  # libFuzzer needs coverage feedback from the library code too, not only from the targets.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/third_party)
add_subdirectory(third_party)
add_subdirectory(shaders)
add_subdirectory(assets)
add_subdirectory(stream)
if(MOCAP_BUILD_VIEWER)
  add_subdirectory(viewer)
endif()
add_subdirectory(app)
if(MOCAP_BUILD_TESTS OR MOCAP_FUZZ)
  enable_testing()
  add_subdirectory(tests)
endif()

# cmake --install: the programs, their man pages and bash completions, the desktop entry,
# icon and .bvh MIME type. cpack -G DEB: a .deb of the same, its Depends worked out by
# dpkg-shlibdeps from the Debian libraries the programs link. Windows: an NSIS installer and
# a ZIP (third_party/windows_package.cmake).
set(CPACK_PACKAGE_NAME mocap-viewer)
set(CPACK_PACKAGE_VENDOR "mocap-viewer")
set(CPACK_PACKAGE_CONTACT "mocap-viewer maintainers <mocap-viewer@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "live Perception Neuron motion capture viewer and BVH player")
set(CPACK_PACKAGE_DESCRIPTION
    "Shows the 59-bone Perception Neuron skeleton live from Axis Neuron / Perception Axis\n\
(TCP or UDP BVH stream), records it losslessly to .bvh, plays .bvh files, renders\n\
screenshots, clips (MP4, GIF, WebM) and contact sheets headless.")
set(CPACK_STRIP_FILES ON)
if(WIN32)
  include(third_party/windows_package.cmake)  # cpack -G NSIS, cpack -G ZIP
else()
  set(CPACK_GENERATOR DEB)
  set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
  set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
  set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
endif()
include(CPack)
