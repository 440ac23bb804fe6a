# engine_video: H.264/MP4 encoding of rendered frames (FFmpeg 5.1).
rlpr_library(engine_video SOURCES video_encoder.cpp DEPS)
target_link_libraries(engine_video PRIVATE engine_io PkgConfig::FFMPEG)
