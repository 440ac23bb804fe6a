# engine_video_tests: encodes known frames and checks the file with ffprobe / ffmpeg.
find_program(RLPR_FFPROBE ffprobe)
find_program(RLPR_FFMPEG ffmpeg)
rlpr_test(engine_video_tests SOURCES video_encoder_test.cpp DEPS engine_video engine_render
  engine_io)
target_compile_definitions(engine_video_tests PRIVATE RLPR_FFPROBE="${RLPR_FFPROBE}"
  RLPR_FFMPEG="${RLPR_FFMPEG}")
