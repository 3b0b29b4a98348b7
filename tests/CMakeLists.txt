# tests/: doctest suites run by CTest, golden images, benchmarks (print figures) and fuzzers.
#   unit/    stream/ logic, no threads, no GL          -> label unit
#   net/     real loopback sockets and threads          -> label net (also run under TSan)
#   threads/ the app's threads (LiveSource, loader, demo sender, video encoder), no GL -> label threads (TSan)
#   golden/  OSMesa screenshots against PNG baselines   -> label golden
#   viewer/  viewer/ logic without GL (number format)   -> label unit
#   bench/   one program per benchmark, not timed tests (run by tests/run-benchmarks.sh)
#   fuzz/    libFuzzer targets, clang with MOCAP_FUZZ=ON
set(MOCAP_SHARED_DATA ${PROJECT_SOURCE_DIR}/../shared/data CACHE PATH
    "The shared recordings (data/bvh); a git worktree elsewhere can point here")
# A doctest case that only skipped exits with this code (tests/doctest_main.cpp); CTest
# reports it skipped. 77 is the skip code of Automake and Meson, unused by doctest.
set(MOCAP_TEST_SKIP_EXIT_CODE 77)
add_library(mocap_test_support INTERFACE)
target_include_directories(mocap_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(mocap_test_support INTERFACE
  MOCAP_TEST_SKIP_EXIT_CODE=${MOCAP_TEST_SKIP_EXIT_CODE}
  MOCAP_SHARED_DATA_DIR="${MOCAP_SHARED_DATA}"
  MOCAP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MOCAP_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/output)
# support/: the one counting operator new (an OBJECT library, so linking it always replaces
# the global one) for the programs that check a path allocates nothing; proc_status.h (VmRSS,
# VmHWM) is header-only.
add_library(mocap_test_counting_new OBJECT support/counting_new.cpp)
target_include_directories(mocap_test_counting_new PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mocap_test_counting_new PRIVATE mocap_warnings)

if(MOCAP_BUILD_TESTS)
  if(MOCAP_DOCTEST_MODULE)  # a cross build: doctest::doctest is made in third_party/
    include(${MOCAP_DOCTEST_MODULE})
  else()
    find_package(doctest REQUIRED)  # here, so its module path reaches include(doctest)
    include(doctest)
  endif()
  # One doctest program per folder; every .cpp in it is a test file.
  function(mocap_test_suite name folder label)
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
    if(NOT sources)
      return()
    endif()
    # CTest splits a discovered test's name at ';' and the pieces then match no test, which
    # passes while running nothing: refuse such names outright.
    foreach(src ${sources})
      file(STRINGS ${src} bad REGEX "TEST_CASE\\(\"[^\"]*;")
      if(bad)
        message(FATAL_ERROR "${src}: a TEST_CASE name contains ';' (CTest would run nothing): ${bad}")
      endif()
    endforeach()
    add_executable(${name} ${sources} doctest_main.cpp)
    target_link_libraries(${name} PRIVATE mocap_stream mocap_app_options mocap_test_support doctest::doctest
                                          mocap_warnings ${ARGN})
    # Under Wine every program shares one wineserver, through which each socket and timer
    # call goes: a paced or timed net test beside another test measures that one's load.
    set(serial "")
    if(CMAKE_CROSSCOMPILING AND label STREQUAL "net")
      set(serial RUN_SERIAL ON)
    endif()
    doctest_discover_tests(${name} TEST_PREFIX "${label}: " ADD_LABELS 0
      PROPERTIES LABELS ${label} SKIP_RETURN_CODE ${MOCAP_TEST_SKIP_EXIT_CODE} ${serial}
      WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  endfunction()

  mocap_test_suite(mocap_unit_tests unit unit mocap_assets)
  mocap_test_suite(mocap_net_tests net net)
  if(NOT WIN32)  # the soak reads /proc (VmRSS); the Wine stage runs unit and net
    mocap_test_suite(mocap_soak_tests soak soak mocap_assets)
  endif()
  if(MOCAP_BUILD_VIEWER)
    mocap_test_suite(mocap_viewer_unit_tests viewer unit mocap_viewer)  # viewer/ logic, no GL
  endif()
  if(MOCAP_BUILD_VIEWER AND CMAKE_CROSSCOMPILING)
    # The Windows viewer is tested from Linux by tests/wine/*.sh (the Wine stage): its
    # golden scenes, a live take with the window open, the installer.
  elseif(MOCAP_BUILD_VIEWER)
    mocap_test_suite(mocap_thread_tests threads threads mocap_app)
    if(TARGET mocap_thread_tests AND MOCAP_BUILD_VIDEO)  # the encoder thread, decoded again
      target_compile_definitions(mocap_thread_tests PRIVATE MOCAP_HAS_VIDEO=1)
      target_link_libraries(mocap_thread_tests PRIVATE PkgConfig::FFMPEG)
    endif()
    mocap_test_suite(mocap_golden_tests golden golden mocap_viewer mocap_app)
    # The golden rule for the Windows build's images (tests/wine/golden_scenes_test.sh).
    add_executable(mocap_golden_compare wine/golden_compare.cpp)
    target_include_directories(mocap_golden_compare PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                            ${CMAKE_CURRENT_SOURCE_DIR}/golden)
    target_link_libraries(mocap_golden_compare PRIVATE mocap_test_support doctest::doctest
                                                       mocap_stb mocap_warnings)
    if(TARGET mocap_golden_tests)  # the golden tests run the real mocap-viewer binary
      target_compile_definitions(mocap_golden_tests PRIVATE MOCAP_VIEWER_EXE="$<TARGET_FILE:mocap-viewer>")
      add_dependencies(mocap_golden_tests mocap-viewer)
      target_link_libraries(mocap_golden_tests PRIVATE mocap_test_counting_new)
    endif()
    # Key taps shorter than a frame, at 10 fps, in the real window under Xvfb (xdotool).
    add_test(NAME "golden: window: every short key tap counts at 10 fps"
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden/window_keys_test.sh
                     $<TARGET_FILE:mocap-viewer> ${CMAKE_CURRENT_BINARY_DIR}/output)
    set_tests_properties("golden: window: every short key tap counts at 10 fps" PROPERTIES
      LABELS golden TIMEOUT 60 PASS_REGULAR_EXPRESSION "PASS: every tap counted")
    # Q during a take asks before it quits, in the real window under Xvfb (xdotool).
    add_test(NAME "golden: window: Q during a take asks, Esc keeps recording"
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden/window_quit_test.sh
                     $<TARGET_FILE:mocap-viewer> ${CMAKE_CURRENT_BINARY_DIR}/output)
    set_tests_properties("golden: window: Q during a take asks, Esc keeps recording" PROPERTIES
      LABELS golden TIMEOUT 180 PASS_REGULAR_EXPRESSION "PASS: Q during a take asks")
    # The Open dialog from the keyboard alone, in the real window under Xvfb (xdotool); each
    # key waits for the state the window reports, not for a guessed time.
    add_test(NAME "golden: window: the Open dialog works from the keyboard"
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden/open_dialog_keys_test.sh
                     $<TARGET_FILE:mocap-viewer> ${CMAKE_CURRENT_BINARY_DIR}/output
                     ${CMAKE_CURRENT_SOURCE_DIR}/../assets/demo.bvh)
    set_tests_properties("golden: window: the Open dialog works from the keyboard" PROPERTIES
      LABELS golden TIMEOUT 180 PASS_REGULAR_EXPRESSION "PASS: the Open dialog works from the keyboard")
    # Host, port and protocol across three runs of the window: --connect, plain, --demo.
    add_test(NAME "golden: window: connection settings persist and a plain start connects"
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/golden/connection_settings_test.sh
                     $<TARGET_FILE:mocap-viewer> $<TARGET_FILE:mocap-stream-sim>
                     ${CMAKE_CURRENT_SOURCE_DIR}/../assets/demo.bvh ${CMAKE_CURRENT_BINARY_DIR}/output)
    set_tests_properties("golden: window: connection settings persist and a plain start connects"
      PROPERTIES LABELS golden TIMEOUT 120 PASS_REGULAR_EXPRESSION "PASS: the real endpoint persists")
  endif()

  # The runner itself: a fixture's cases, each with a known verdict, run by CTest in a tree
  # of their own (beside this one, so their failures are not this suite's) with the same
  # skip property as every doctest suite; check_verdicts.sh checks what CTest reports.
  if(NOT CMAKE_CROSSCOMPILING)
    add_executable(mocap_runner_fixture runner/skip_fixture.cpp doctest_main.cpp)
    target_link_libraries(mocap_runner_fixture PRIVATE mocap_test_support doctest::doctest mocap_warnings)
    if(TARGET mocap_unit_tests)  # built wherever the unit tests are (the asan stage too)
      add_dependencies(mocap_unit_tests mocap_runner_fixture)
    endif()
    set(fixture_cases "fixture: a failing subcase beside a skipped one" "fixture: only a skip"
        "fixture: a skip beside a passing check" "fixture: a failing check after a skip message"
        "fixture: an exception beside a skip")
    set(fixture_tests "")
    foreach(case IN LISTS fixture_cases)
      string(APPEND fixture_tests
        "add_test([=[${case}]=] \"$<TARGET_FILE:mocap_runner_fixture>\" [=[--test-case=${case}]=])\n"
        "set_tests_properties([=[${case}]=] PROPERTIES SKIP_RETURN_CODE ${MOCAP_TEST_SKIP_EXIT_CODE})\n")
    endforeach()
    file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/runner/CTestTestfile.cmake CONTENT "${fixture_tests}")
    add_test(NAME "unit: runner: a skip is the test's own verdict, beside a pass or a failure"
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/runner/check_verdicts.sh ${CMAKE_CTEST_COMMAND}
                     ${CMAKE_CURRENT_BINARY_DIR}/runner)
    set_tests_properties("unit: runner: a skip is the test's own verdict, beside a pass or a failure"
      PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "PASS: every verdict as expected")
  endif()

  # Clips, GIFs and contact sheets: the encoder library, and the real mocap-viewer's output
  # decoded again with libavformat.
  if(MOCAP_BUILD_VIDEO)
    mocap_test_suite(mocap_video_tests video video mocap_video PkgConfig::FFMPEG)
    if(TARGET mocap_video_tests AND MOCAP_BUILD_VIEWER)
      target_compile_definitions(mocap_video_tests PRIVATE MOCAP_VIEWER_EXE="$<TARGET_FILE:mocap-viewer>")
      target_include_directories(mocap_video_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/golden)
      target_link_libraries(mocap_video_tests PRIVATE mocap_viewer)  # stb for the PNGs
      add_dependencies(mocap_video_tests mocap-viewer)
    endif()
  endif()

  # Installing: into a temporary prefix (programs run from there), and the .deb unpacked.
  if(MOCAP_BUILD_VIEWER AND MOCAP_BUILD_VIDEO AND NOT CMAKE_CROSSCOMPILING)
    add_test(NAME "install: cmake --install into a temporary prefix, programs run from there"
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_BINARY_DIR}
                     ${PROJECT_SOURCE_DIR})
    add_test(NAME "install: cpack -G DEB, unpacked with dpkg-deb -x"
             COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install/deb_test.sh ${PROJECT_BINARY_DIR}
                     ${PROJECT_SOURCE_DIR})
    set_tests_properties("install: cmake --install into a temporary prefix, programs run from there"
                         "install: cpack -G DEB, unpacked with dpkg-deb -x"
                         PROPERTIES LABELS install PASS_REGULAR_EXPRESSION "PASS\n"
                                    FAIL_REGULAR_EXPRESSION "FAIL:" RUN_SERIAL ON)
  endif()

  # Command-line contract of the one-shot file commands (exit codes and output format).
  set(good ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/bvh_reader/valid-neuron-180-2f.bvh)
  set(bad ${CMAKE_CURRENT_SOURCE_DIR}/corpus/bad_bvh/root-name-missing.bvh)
  set(viewer $<TARGET_FILE:mocap-viewer>)
  set(run "")  # a cross-built mocap-viewer.exe runs through the emulator (Wine)
  if(CMAKE_CROSSCOMPILING_EMULATOR)
    set(run "\"${CMAKE_CROSSCOMPILING_EMULATOR}\" ")
  endif()
  set(out ${CMAKE_CURRENT_BINARY_DIR}/output)
  add_test(NAME "cli: --info" COMMAND sh -c "${run}\"$0\" --info \"$1\"; echo exit=$?" ${viewer} ${good})
  set_tests_properties("cli: --info" PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION
    "joints: 59\nend sites: 13\nframes: 2\nframe time: 0.008\nframe rate: 125\nduration: 0.016\nvalues per frame: 180\nrotation orders: YXZ\nskeleton: Neuron \\(Axis Neuron\\), no displacement, no reference\ndetected layout: 180 values: no displacement, no reference\nexit=0")
  add_test(NAME "cli: --info on a bad file" COMMAND sh -c "${run}\"$0\" --info \"$1\" 2>&1; echo exit=$?" ${viewer} ${bad})
  set_tests_properties("cli: --info on a bad file" PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION
    "root-name-missing.bvh:2:5: expected a joint name after ROOT\nexit=1")
  add_test(NAME "cli: --export-positions" COMMAND sh -c "${run}\"$0\" --export-positions \"$2\" \"$1\" && head -n 1 \"$2\" | cut -c1-40 && wc -l < \"$2\"" ${viewer} ${good} ${out}/cli-positions.csv)
  set_tests_properties("cli: --export-positions" PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION
    "wrote 2 frames to .*cli-positions.csv\nframe,time,Hips.x,Hips.y,Hips.z,RightUpL\n3\n")
  add_test(NAME "cli: --export-angles" COMMAND sh -c "${run}\"$0\" --export-angles \"$2\" \"$1\" && head -n 1 \"$2\" | cut -c1-60 && wc -l < \"$2\"" ${viewer} ${good} ${out}/cli-angles.csv)
  set_tests_properties("cli: --export-angles" PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION
    "wrote 2 frames to .*cli-angles.csv\nframe,time,Hips.Xposition,Hips.Yposition,Hips.Zposition,Hips\n3\n")

  # A file name outside ASCII, read and written (Windows: the wide command line and API).
  set(utf8_clip "${out}/cli-clip-été-日本.bvh")
  set(utf8_csv "${out}/cli-angles-été-日本.csv")
  add_test(NAME "cli: a UTF-8 file name, read and written"
           COMMAND sh -c "rm -f \"$3\" && cp \"$1\" \"$2\" && ${run}\"$0\" --info \"$2\" | head -n 2 && ${run}\"$0\" --export-angles \"$3\" \"$2\" && wc -l < \"$3\""
                   ${viewer} ${good} ${utf8_clip} ${utf8_csv})
  set_tests_properties("cli: a UTF-8 file name, read and written" PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "file: [^\n]*cli-clip-été-日本.bvh\njoints: 59\nwrote 2 frames to [^\n]*cli-angles-été-日本.csv\n3\n")

  # The whole command line against what it was before the options table: every --help line,
  # and each case's exit code and first error line (tests/cli/cases.txt). Linux programs only.
  if(NOT CMAKE_CROSSCOMPILING)
    add_test(NAME "cli: every --help line kept" COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_help.sh ${viewer})
    add_test(NAME "cli: exit codes and errors of every option"
      COMMAND sh -c "sh \"$0\" \"$1\" \"$2\" \"$3\" > \"$3.txt\" && diff -u \"$4\" \"$3.txt\""
              ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_contract.sh ${viewer} ${good} ${out}/cli-contract
              ${CMAKE_CURRENT_SOURCE_DIR}/cli/expected.txt)
    set_tests_properties("cli: every --help line kept" "cli: exit codes and errors of every option"
      PROPERTIES LABELS unit)
  endif()

  # Benchmarks: one program each, named bench_<file> (Linux only: they read /proc).
  set(bench_sources "")
  if(NOT WIN32)
    file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  endif()
  foreach(src ${bench_sources})
    get_filename_component(stem ${src} NAME_WE)
    if(stem MATCHES "^render" AND NOT MOCAP_BUILD_VIEWER)
      continue()  # a render benchmark needs the viewer library
    endif()
    if(stem MATCHES "video" AND NOT MOCAP_BUILD_VIDEO)
      continue()  # and a video one the encoder
    endif()
    add_executable(bench_${stem} ${src})
    target_link_libraries(bench_${stem} PRIVATE mocap_stream mocap_test_support mocap_warnings)
    if(stem MATCHES "^render")
      target_link_libraries(bench_${stem} PRIVATE mocap_viewer)
    endif()
    if(stem MATCHES "video")
      target_link_libraries(bench_${stem} PRIVATE mocap_video mocap_assets)
    endif()
    if(stem MATCHES "^(frame_decoder|render_frame|stream_cpu|workflow_per_frame)$")
      target_link_libraries(bench_${stem} PRIVATE mocap_test_counting_new)
    endif()
  endforeach()
endif()

if(MOCAP_FUZZ)
  # The library under test needs coverage instrumentation too, or libFuzzer fuzzes blind.
  foreach(lib ${MOCAP_STREAM_LIBRARIES})
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
  endforeach()
  file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/*.cpp)
  foreach(src ${fuzz_sources})
    get_filename_component(stem ${src} NAME_WE)
    add_executable(fuzz_${stem} ${src})
    target_compile_options(fuzz_${stem} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz_${stem} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(fuzz_${stem} PRIVATE mocap_stream mocap_warnings)
  endforeach()
endif()
