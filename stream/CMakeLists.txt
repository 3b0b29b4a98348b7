# stream/: the motion model, BVH files, the Neuron wire formats and the network thread.
# Knows nothing of OpenGL. Every .cpp in this folder is part of the library.
file(GLOB MOCAP_STREAM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mocap_stream STATIC ${MOCAP_STREAM_SOURCES})
target_include_directories(mocap_stream PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mocap_stream PUBLIC glm::glm mocap_asio PRIVATE mocap_warnings)
target_compile_definitions(mocap_stream PUBLIC GLM_ENABLE_EXPERIMENTAL)
