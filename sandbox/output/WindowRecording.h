#pragma once
// What the window shows, recorded frame by frame (the V key in `sandbox view`): a video
// through ffmpeg (.mp4 or .gif) when the path says so and ffmpeg is installed, else PNG
// frames in a folder. The video appears whole when the recording stops.

#include <memory>
#include <string>

#include "sandbox/output/VideoEncoder.h"
#include "sandbox/render/Image.h"

namespace tether::sandbox {

class WindowRecording {
 public:
  // Throws CommandError when the path cannot be written.
  WindowRecording(const std::string& path, int width, int height, double framesPerSecond);
  void addFrame(const render::Image& frame);
  // Finishes and names the video (or leaves the frames). Throws CommandError.
  void finish();
  const std::string& path() const { return path_; }
  int width() const { return width_; }
  int height() const { return height_; }
  long frames() const { return frames_; }

 private:
  std::string path_;
  int width_, height_;
  std::unique_ptr<VideoEncoder> video_;  // none: PNG frames in the folder path_
  long frames_ = 0;
};

// A path for the next recording: tether_recording_N.mp4 (with ffmpeg) or the folder
// tether_recording_N, N the first number not used in the current folder.
std::string nextRecordingPath();

}  // namespace tether::sandbox
