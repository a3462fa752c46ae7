#include "sandbox/output/FrameRecorder.h"

#include <cstdio>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "sandbox/commands/CommandError.h"
#include "sandbox/output/OutputFile.h"

namespace tether::sandbox {

namespace fs = std::filesystem;

namespace {

std::string frameFileName(long index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06ld.png", index);
  return name;
}

// Returns whether the folder was made now (and so is removed again if the run fails).
bool prepareFolder(const std::string& folder) {
  std::error_code ec;
  if (fs::exists(folder, ec) && !fs::is_directory(folder, ec)) {
    throw CommandError("--frames: '" + folder + "' exists and is not a folder");
  }
  const bool made = !fs::exists(folder, ec);
  fs::create_directories(folder, ec);
  if (ec) throw CommandError("--frames: cannot create the folder '" + folder + "': " + ec.message());
  // A trial file, removed again: an unwritable folder fails now, not after the run.
  OutputFile probe((fs::path(folder) / frameFileName(0)).string(), "frames");
  return made;
}

}  // namespace

FrameRecorder::FrameRecorder(const FrameOutputs& outputs, const FrameSettings& settings, long steps, double dt)
    : outputs_(outputs),
      every_(outputs.every),
      frameCount_(outputs.every > 0 ? steps / outputs.every + 1 : 0) {
  if (!outputs_.folder.empty()) madeFolder_ = prepareFolder(outputs_.folder);
  if (!outputs_.video.empty()) {
    video_ = std::make_unique<VideoEncoder>(outputs_.video, settings.width, settings.height, 1.0 / (dt * double(every_)));
  }
}

FrameRecorder::~FrameRecorder() {
  if (pendingPng_.valid()) pendingPng_.wait();  // an error is already being reported
  if (!committed_) {
    for (const PendingFrame& frame : written_) ::unlink(frame.temporary.c_str());
    std::error_code ec;
    if (madeFolder_) fs::remove(outputs_.folder, ec);  // only if empty: nothing else of anyone's
  }
}

void FrameRecorder::record(render::Image image) {
  if (video_) video_->addFrame(image);
  if (!outputs_.folder.empty()) {
    if (pendingPng_.valid()) pendingPng_.get();  // rethrows a failed write
    const fs::path final = fs::path(outputs_.folder) / frameFileName(recorded_);
    const std::string temporary =
        (final.parent_path() / ("." + final.filename().string() + ".tmp-" + std::to_string(::getpid()))).string();
    written_.push_back({temporary, final.string()});
    pendingPng_ = std::async(std::launch::async, [temporary, frame = std::move(image)] {
      std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
      file << render::encodePng(frame);
      file.flush();
      if (!file) throw CommandError("cannot write frame '" + temporary + "': " + systemErrorText());
    });
  }
  ++recorded_;
}

void FrameRecorder::finish() {
  if (pendingPng_.valid()) pendingPng_.get();
  if (video_) video_->finish();
}

void FrameRecorder::commit() {
  if (video_) video_->commit();
  for (const PendingFrame& frame : written_) {
    if (std::rename(frame.temporary.c_str(), frame.final.c_str()) != 0) {
      throw CommandError("cannot write frame '" + frame.final + "': " + systemErrorText());
    }
  }
  committed_ = true;
  if (!outputs_.folder.empty()) {
    std::cout << "  " << recorded_ << " frames written to " << outputs_.folder << "/frame_NNNNNN.png\n";
  }
  if (video_) std::cout << "  video of " << video_->frameCount() << " frames written to " << video_->path() << '\n';
}

}  // namespace tether::sandbox
