# app/: the programs and the wiring between stream/ and viewer/, one folder a job:
#   cli/       the options table and its value codecs, settings.ini, the man pages and completions
#   session/   a window session's data side: the session, the live, playback and demo sources
#   export/    clips (FFmpeg), GIF palettes, contact sheets, the progress bar, the export child
#   programs/  the three mains: mocap-viewer, mocap-stream-sim, mocap-make-demo-clip
# Layering: programs -> export, session -> cli -> stream/ (and viewer/ where the window is built).
add_subdirectory(cli)
add_subdirectory(session)
add_subdirectory(export)
add_subdirectory(programs)
