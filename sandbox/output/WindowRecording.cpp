#include "sandbox/output/WindowRecording.h"

#include <cstdio>
#include <filesystem>

#include "sandbox/commands/CommandError.h"
#include "sandbox/output/OutputFile.h"

namespace tether::sandbox {

namespace fs = std::filesystem;

WindowRecording::WindowRecording(const std::string& path, int width, int height, double framesPerSecond)
    : path_(path), width_(width), height_(height) {
  if (!videoFormat(path).empty()) {
    video_ = std::make_unique<VideoEncoder>(path, width, height, framesPerSecond);
    return;
  }
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec || !fs::is_directory(path, ec)) throw CommandError("cannot record into the folder '" + path + "'");
}

void WindowRecording::addFrame(const render::Image& frame) {
  if (video_) {
    video_->addFrame(frame);
  } else {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06ld.png", frames_);
    OutputFile file((fs::path(path_) / name).string(), "recorded frame");
    file.stream() << render::encodePng(frame);
    file.commit();
  }
  ++frames_;
}

void WindowRecording::finish() {
  if (!video_) return;
  video_->finish();
  video_->commit();
}

std::string nextRecordingPath() {
  const bool video = !findFfmpeg().empty();
  for (int n = 1;; ++n) {
    const std::string path = "tether_recording_" + std::to_string(n) + (video ? ".mp4" : "");
    std::error_code ec;
    if (!fs::exists(path, ec)) return path;
  }
}

}  // namespace tether::sandbox
