#pragma once
// A video file made by piping raw RGBA frames into ffmpeg (when it is installed): H.264
// in MP4, or an animated GIF with a palette made for the clip. The file appears whole
// when finish() succeeds, or not at all.

#include <cstdio>
#include <memory>
#include <string>

#include "sandbox/output/OutputFile.h"
#include "sandbox/render/Image.h"

namespace tether::sandbox {

class VideoEncoder {
 public:
  // Throws CommandError when the extension is not .mp4 or .gif, when ffmpeg is not on
  // PATH, or when the file cannot be written.
  VideoEncoder(const std::string& path, int width, int height, double framesPerSecond);
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;
  ~VideoEncoder();

  void addFrame(const render::Image& frame);
  // Waits for ffmpeg and checks what it wrote (a whole MP4 or GIF); throws CommandError
  // if it failed. The file takes its name with commit().
  void finish();
  void commit() { output_.commit(); }
  const std::string& path() const { return output_.path(); }
  long frameCount() const { return frames_; }

 private:
  std::string ffmpegSaid() const;  // the first line ffmpeg wrote, as ": ffmpeg said ..."

  OutputFile output_;
  std::string messagesPath_;  // ffmpeg's stderr
  int width_, height_;
  std::FILE* pipe_ = nullptr;
  long frames_ = 0;
};

// The ffmpeg program on PATH, or empty when there is none.
std::string findFfmpeg();

// "mp4", "gif", or empty for anything else (case-insensitive).
std::string videoFormat(const std::string& path);

// Whether bytes are a whole file of the format: an MP4 whose top-level boxes fill the file
// and include the movie header ('moov', which a full disk cuts off), or a GIF from its
// header to its trailer byte.
bool isWholeVideo(const std::string& bytes, const std::string& format);

}  // namespace tether::sandbox
