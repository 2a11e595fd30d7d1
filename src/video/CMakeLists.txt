# video/ — MP4 and GIF files of a lab's frames, encoded by Debian's ffmpeg program (no GL).
cglab_library(video SOURCES video_encoder.cpp DEPS cglab::core)
