#pragma once
// MP4 video through FFmpeg's libavcodec/libavformat (Debian's libav* packages): H.264 by libx264
// when libavcodec has it (Debian's does), else any other H.264 encoder, else MPEG-4 Part 2 with a
// warning on stderr. Frames are RGB images of one size; the file appears only when finish()
// succeeds (written to a temporary name beside it and renamed), as every output of the project.

#include <filesystem>
#include <memory>
#include <string>

#include "engine/render/image.h"

namespace unipoint {

struct VideoOptions {
  int fps = 25;         // frames per second of playback
  int crf = 23;         // x264 constant rate factor: 0 lossless .. 51 worst (H.264 only)
  std::string preset = "veryfast";  // x264 speed/size trade-off
  std::string codec;    // force an encoder by name ("libx264", "mpeg4"); "" picks as above
};

class VideoWriter {
 public:
  // Opens the encoder; throws std::runtime_error naming the file and the libav error, or an odd
  // width/height (4:2:0 needs even sizes).
  VideoWriter(std::filesystem::path path, int width, int height, const VideoOptions& options = {});
  ~VideoWriter();  // without finish(): the temporary file is removed, the destination untouched
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Encodes one frame (same size as the writer's).
  void write(const RgbImage& frame);
  // Flushes the encoder, writes the trailer and renames onto the destination.
  void finish();

  int frames_written() const;
  // The encoder in use, e.g. "libx264".
  std::string codec_name() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Writes one image as PNG (libavcodec's PNG encoder), atomically.
void write_png(const std::filesystem::path& path, const RgbImage& image);

// What a video file holds, as libavformat/libavcodec decode it.
struct VideoInfo {
  int width = 0, height = 0;
  double fps = 0.0;        // the stream's average frame rate
  int frames = 0;          // frames decoded
  double duration_s = 0.0; // frames / fps
  std::string codec;       // decoder name, e.g. "h264"
};

// Decodes every frame of a video (or image) file; with `frames` set, also returns them as RGB.
// Throws std::runtime_error naming the file when it cannot be opened or decoded.
VideoInfo read_video(const std::filesystem::path& path, std::vector<RgbImage>* frames = nullptr);

}  // namespace unipoint
