// H.264 video files from RGBA frames: libx264 through libavcodec, MP4 through libavformat.
// Frames are numbered in the video's own time (frame i shows at i / fps seconds), never wall
// time. The file is written under a temporary name and committed by close() (engine/io: fsync,
// rename, folder fsync).
#pragma once

#include <cstdint>
#include <memory>
#include <string>

namespace engine {

/// Encoder settings (the defaults play everywhere: H.264 high profile, yuv420p).
struct VideoOptions {
  int crf = 20;                     ///< x264 constant rate factor: 0 lossless .. 51 worst
  std::string preset = "veryfast";  ///< x264 speed/size trade-off
  int keyframeSeconds = 2;          ///< longest distance between keyframes, seconds
  int threads = 0;                  ///< encoder threads, 0 = libx264 chooses
};

/// Encodes one video file; open, addFrame for each frame, close. open() sets FFmpeg's
/// process-wide log level to quiet if it is still at FFmpeg's default.
class VideoEncoder {
 public:
  VideoEncoder();
  ~VideoEncoder();  ///< an encoder not closed discards its temporary file
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  /// Starts path (an .mp4, or another container libavformat knows by extension) of
  /// width x height pixels (both even, as yuv420p needs) at fps frames per second.
  bool open(const std::string& path, int width, int height, int fps, std::string& error,
            const VideoOptions& options = {});
  /// Encodes one frame of width * height * 4 bytes, top row first.
  bool addFrame(const uint8_t* rgbaTopRowFirst, std::string& error);
  /// Flushes the encoder, finishes the file and commits it to the path given to open().
  bool close(std::string& error);

  /// True between a successful open() and close().
  bool isOpen() const;
  /// Frames added so far.
  int64_t frameCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace engine
