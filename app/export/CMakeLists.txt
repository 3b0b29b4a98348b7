# Clips and contact sheets without GL: the contact sheet's grid and the progress bar
# (mocap_frames, no FFmpeg), FFmpeg encoding of RGBA frames (H.264/MP4, GIF with a palette,
# VP9/WebM) and the encoder thread (mocap_video).
add_library(mocap_frames STATIC contact_sheet.cpp progress_bar.cpp)
target_include_directories(mocap_frames PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mocap_frames PUBLIC mocap_platform PRIVATE mocap_warnings)
if(CMAKE_CROSSCOMPILING)
  target_link_libraries(mocap_frames PRIVATE mocap_host_headers)  # <stb/stb_easy_font.h>
endif()
if(MOCAP_BUILD_VIDEO)
  add_library(mocap_video STATIC video_encoder.cpp gif_palette.cpp video_encode_thread.cpp)
  target_include_directories(mocap_video PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(mocap_video PUBLIC Threads::Threads mocap_platform mocap_frames
                                    PRIVATE PkgConfig::FFMPEG mocap_warnings)
endif()

# --video / --contact-sheet: rendered by the window session's viewer; clips encoded by
# mocap_video, or refused in one line without it.
if(MOCAP_BUILD_VIEWER)
  target_sources(mocap_app PRIVATE frame_export_sheet.cpp)
  target_link_libraries(mocap_app PUBLIC mocap_frames)
  if(MOCAP_BUILD_VIDEO)
    target_sources(mocap_app PRIVATE frame_export_file.cpp frame_export_live.cpp)
    target_link_libraries(mocap_app PUBLIC mocap_video PRIVATE PkgConfig::FFMPEG)
  else()
    target_sources(mocap_app PRIVATE frame_export_none.cpp)
  endif()
endif()
