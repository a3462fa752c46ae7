#include "sandbox/FrameRecorder.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "sandbox/CommandError.h"
#include "sandbox/OutputFile.h"

namespace tether::sandbox {

namespace fs = std::filesystem;

namespace {

std::string frameFileName(long index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06ld.png", index);
  return name;
}

void prepareFolder(const std::string& folder) {
  std::error_code ec;
  if (fs::exists(folder, ec) && !fs::is_directory(folder, ec)) {
    throw CommandError("--frames: '" + folder + "' exists and is not a folder");
  }
  fs::create_directories(folder, ec);
  if (ec) throw CommandError("--frames: cannot create the folder '" + folder + "': " + ec.message());
  // A trial file, removed again: an unwritable folder fails now, not after the run.
  OutputFile probe((fs::path(folder) / frameFileName(0)).string(), "frames");
}

}  // namespace

FrameRecorder::FrameRecorder(const FrameOutputs& outputs, const FrameSettings& settings, long steps, double dt)
    : outputs_(outputs),
      every_(outputs.every),
      frameCount_(outputs.every > 0 ? steps / outputs.every + 1 : 0),
      frames_(settings),
      lastProgress_(std::chrono::steady_clock::now()) {
  if (every_ < 1) throw CommandError("--every: expected a whole number >= 1, got " + std::to_string(every_));
  if (!outputs_.folder.empty()) prepareFolder(outputs_.folder);
  if (!outputs_.video.empty()) {
    video_ = std::make_unique<VideoEncoder>(outputs_.video, settings.width, settings.height, 1.0 / (dt * double(every_)));
  }
}

FrameRecorder::~FrameRecorder() {
  if (pendingPng_.valid()) pendingPng_.wait();  // an error is already being reported
}

void FrameRecorder::record(const render::DrawList& list, const FrameView& view) {
  render::Image image = frames_.render(list, view);
  if (video_) video_->addFrame(image);
  if (!outputs_.folder.empty()) {
    if (pendingPng_.valid()) pendingPng_.get();  // rethrows a failed write
    const std::string path = (fs::path(outputs_.folder) / frameFileName(recorded_)).string();
    pendingPng_ = std::async(std::launch::async, [path, frame = std::move(image)] {
      OutputFile file(path, "frame");
      file.stream() << render::encodePng(frame);
      file.commit();
    });
  }
  ++recorded_;
  const auto now = std::chrono::steady_clock::now();
  if (now - lastProgress_ > std::chrono::seconds(2)) {
    std::cerr << "sandbox: frame " << recorded_ << " of " << frameCount_ << " ("
              << (100 * recorded_) / std::max(frameCount_, 1L) << " %)\n";
    lastProgress_ = now;
  }
}

void FrameRecorder::finish() {
  if (pendingPng_.valid()) pendingPng_.get();
  if (video_) video_->finish();
  if (!outputs_.folder.empty()) {
    std::cout << "  " << recorded_ << " frames written to " << outputs_.folder << "/frame_NNNNNN.png\n";
  }
  if (video_) std::cout << "  video of " << video_->frameCount() << " frames written to " << video_->path() << '\n';
}

}  // namespace tether::sandbox
