# Clips and contact sheets without GL: FFmpeg encoding of RGBA frames (H.264/MP4, GIF with a
# palette, VP9/WebM), the encoder thread, the contact sheet's grid, the progress bar.
if(MOCAP_BUILD_VIDEO)
  add_library(mocap_video STATIC video_encoder.cpp gif_palette.cpp video_encode_thread.cpp
                                 contact_sheet.cpp progress_bar.cpp)
  target_include_directories(mocap_video PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(mocap_video PUBLIC Threads::Threads mocap_platform
                                    PRIVATE PkgConfig::FFMPEG mocap_warnings)
endif()

# --video / --contact-sheet: rendered by the window session's viewer, encoded by mocap_video.
if(MOCAP_BUILD_VIEWER)
  if(MOCAP_BUILD_VIDEO)
    target_sources(mocap_app PRIVATE frame_export_file.cpp frame_export_live.cpp)
    target_link_libraries(mocap_app PUBLIC mocap_video PRIVATE PkgConfig::FFMPEG)
  else()
    target_sources(mocap_app PRIVATE frame_export_none.cpp)
  endif()
endif()
