# stream/: everything about motion data that is not drawing, one library per job.
# Knows nothing of OpenGL. The dependencies run one way: net -> bvh -> model, net -> analysis -> model,
# and every file access goes through platform/ (bvh -> platform, net -> platform).
#   model/     the motion model: skeletons, Euler orders, forward kinematics, the Neuron
#              skeleton and stream layouts, interpolation, the playback clock, the demo clip
#   bvh/       BVH files: reader, writer, the one motion-line parser, CSV export
#   net/       the Neuron wire: frame decoder and encoder, the client (network thread),
#              the sender emulator's server, the triple buffer and the take recorder
#   analysis/  what is derived from a stream: sensor health, trails, angle history, its rate
#   platform/  the one system layer: file reads, take files, the process's UTF-8
#              arguments, the Ctrl+C flag of long commands, child processes (file_io.cpp
#              once; system_posix.cpp or system_win32.cpp, child_posix.cpp or child_win32.cpp beneath)
if(WIN32)
  set(MOCAP_PLATFORM_SOURCES platform/system_win32.cpp platform/child_win32.cpp)
else()
  set(MOCAP_PLATFORM_SOURCES platform/system_posix.cpp platform/child_posix.cpp)
endif()
add_library(mocap_platform STATIC platform/file_io.cpp platform/interrupt.cpp ${MOCAP_PLATFORM_SOURCES})
target_include_directories(mocap_platform PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mocap_platform PRIVATE mocap_warnings)
if(WIN32)
  target_link_libraries(mocap_platform PRIVATE shell32)  # CommandLineToArgvW
endif()

add_library(mocap_model STATIC
  model/euler.cpp model/skeleton.cpp model/pose.cpp model/neuron_skeleton.cpp
  model/interpolation.cpp model/playback_clock.cpp model/demo_clip.cpp)
target_include_directories(mocap_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mocap_model PUBLIC glm::glm PRIVATE mocap_warnings)
target_compile_definitions(mocap_model PUBLIC GLM_ENABLE_EXPERIMENTAL)

add_library(mocap_bvh STATIC
  bvh/bvh_reader.cpp bvh/bvh_lexer.cpp bvh/bvh_hierarchy.cpp bvh/bvh_motion.cpp bvh/bvh_writer.cpp bvh/motion_line.cpp bvh/csv_export.cpp)
target_link_libraries(mocap_bvh PUBLIC mocap_model mocap_platform PRIVATE mocap_warnings)

add_library(mocap_net STATIC
  net/frame_decoder.cpp net/frame_decoder_text.cpp net/frame_decoder_binary.cpp net/frame_encoder.cpp net/stream_client.cpp net/stream_client_connection.cpp net/stream_client_status.cpp net/stream_server.cpp
  net/recorder.cpp net/take_writer.cpp)
target_link_libraries(mocap_net PUBLIC mocap_bvh mocap_model mocap_analysis mocap_platform mocap_asio PRIVATE mocap_warnings)

add_library(mocap_analysis STATIC
  analysis/sensor_health.cpp analysis/trail.cpp analysis/angle_history.cpp analysis/rate_estimator.cpp)
target_link_libraries(mocap_analysis PUBLIC mocap_model PRIVATE mocap_warnings)

# All of stream/, for programs and tests that use most of it.
add_library(mocap_stream INTERFACE)
target_link_libraries(mocap_stream INTERFACE mocap_net mocap_bvh mocap_analysis mocap_model mocap_platform)
set(MOCAP_STREAM_LIBRARIES mocap_model mocap_bvh mocap_net mocap_analysis mocap_platform PARENT_SCOPE)
