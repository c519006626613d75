#pragma once
// H.264 MP4 encoding through libavcodec/libavformat (libx264, yuv420p: plays in browsers), written atomically: the
// frames go to a temporary file next to the target, renamed over it only by finish(). Destroying an unfinished
// encoder removes the temporary file, so a failed run never leaves a half-written video under the target name.
#include <memory>
#include <string>

#include "render/image.h"

namespace stride::render {

struct VideoOptions {
  int fps = 30;
  int crf = 23;                      ///< x264 constant rate factor (x264's default)
  std::string preset = "veryfast";   ///< x264 speed preset
};

class VideoEncoder {
 public:
  /// Opens the encoder for width x height frames (even sizes); throws std::runtime_error naming the path.
  VideoEncoder(const std::string& path, int width, int height, const VideoOptions& options = {});
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  void addFrame(const Image& frame);
  /// Flushes the encoder, closes the file and renames it over the target.
  void finish();
  int frames() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// What a decoded video holds (for tests and checks): frames, size, duration.
struct VideoInfo {
  int frames = 0, width = 0, height = 0;
  double duration = 0;  ///< s
  std::string codec, pixel_format;
};

/// Decodes the whole file with libavformat/libavcodec and counts frames; throws std::runtime_error on failure.
VideoInfo probeVideo(const std::string& path);

}  // namespace stride::render
