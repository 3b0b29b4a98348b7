# tests/: doctest suites run by CTest, golden images, benchmarks (print figures) and fuzzers.
#   unit/    stream/ logic, no threads, no GL          -> label unit
#   net/     real loopback sockets and threads          -> label net (also run under TSan)
#   golden/  OSMesa screenshots against PNG baselines   -> label golden
#   bench/   one program per benchmark, not timed tests (run by tests/run-benchmarks.sh)
#   fuzz/    libFuzzer targets, clang with MOCAP_FUZZ=ON
set(MOCAP_SHARED_DATA ${PROJECT_SOURCE_DIR}/../shared/data CACHE PATH
    "The shared recordings (data/bvh); a git worktree elsewhere can point here")
add_library(mocap_test_support INTERFACE)
target_include_directories(mocap_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(mocap_test_support INTERFACE
  MOCAP_SHARED_DATA_DIR="${MOCAP_SHARED_DATA}"
  MOCAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MOCAP_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/output)

if(MOCAP_BUILD_TESTS)
  find_package(doctest REQUIRED)  # here, so its module path reaches include(doctest)
  include(doctest)
  # One doctest program per folder; every .cpp in it is a test file.
  function(mocap_test_suite name folder label)
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
    if(NOT sources)
      return()
    endif()
    add_executable(${name} ${sources} doctest_main.cpp)
    target_link_libraries(${name} PRIVATE mocap_stream mocap_test_support doctest::doctest
                                          mocap_warnings ${ARGN})
    doctest_discover_tests(${name} TEST_PREFIX "${label}: " ADD_LABELS 0
      PROPERTIES LABELS ${label} SKIP_REGULAR_EXPRESSION "SKIPPED:"
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endfunction()

  mocap_test_suite(mocap_unit_tests unit unit)
  mocap_test_suite(mocap_net_tests net net)
  if(MOCAP_BUILD_VIEWER)
    mocap_test_suite(mocap_golden_tests golden golden mocap_viewer)
    if(TARGET mocap_golden_tests)  # the golden tests run the real mocap-viewer binary
      target_compile_definitions(mocap_golden_tests PRIVATE MOCAP_VIEWER_EXE="$<TARGET_FILE:mocap-viewer>")
      add_dependencies(mocap_golden_tests mocap-viewer)
    endif()
  endif()

  # Benchmarks: one program each, named bench_<file>.
  file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  foreach(src ${bench_sources})
    get_filename_component(stem ${src} NAME_WE)
    add_executable(bench_${stem} ${src})
    target_link_libraries(bench_${stem} PRIVATE mocap_stream mocap_test_support mocap_warnings)
    if(MOCAP_BUILD_VIEWER AND stem MATCHES "^render")
      target_link_libraries(bench_${stem} PRIVATE mocap_viewer)
    endif()
  endforeach()
endif()

if(MOCAP_FUZZ)
  file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/*.cpp)
  foreach(src ${fuzz_sources})
    get_filename_component(stem ${src} NAME_WE)
    add_executable(fuzz_${stem} ${src})
    target_compile_options(fuzz_${stem} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz_${stem} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(fuzz_${stem} PRIVATE mocap_stream mocap_warnings)
  endforeach()
endif()
