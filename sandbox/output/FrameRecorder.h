#pragma once
// The frames of a run (`run --frames DIR --every N`, `run --video F`): step 0 and every
// Nth step after it, as DIR/frame_000000.png, frame_000001.png, ... and/or as the
// frames of a video.

#include <future>
#include <memory>
#include <string>
#include <vector>

#include "sandbox/drawing/FrameOptions.h"
#include "sandbox/output/VideoEncoder.h"
#include "sandbox/render/Image.h"

namespace tether::sandbox {

struct FrameOutputs {
  std::string folder;  // empty: no PNG frames
  std::string video;   // empty: no video
  long every = 1;
};

class FrameRecorder {
 public:
  // Checks everything (folder writable, video format, ffmpeg) before any step is run.
  // Throws CommandError.
  FrameRecorder(const FrameOutputs& outputs, const FrameSettings& settings, long steps, double dt);

  bool wantsFrame(long step) const { return step % every_ == 0; }
  // The number of frames a run of `steps` steps records.
  long frameCount() const { return frameCount_; }

  // A frame of settings' size, rendered by the caller (a single frame or a tiled one).
  void record(render::Image image);
  // The last PNG is waited for and the video encoded and checked; nothing has its name yet.
  void finish();
  // Every frame and the video take their names (after finish(), with the run's other
  // outputs). Without it, the destructor removes them.
  void commit();
  ~FrameRecorder();

 private:
  FrameOutputs outputs_;
  long every_;
  long frameCount_;
  long recorded_ = 0;
  std::unique_ptr<VideoEncoder> video_;
  // The previous frame's PNG, encoded and written on another thread while the next
  // frame is simulated and drawn.
  std::future<void> pendingPng_;
  // The frames written so far, under hidden temporary names until commit().
  struct PendingFrame {
    std::string temporary, final;
  };
  std::vector<PendingFrame> written_;
  bool committed_ = false;
  bool madeFolder_ = false;  // the folder did not exist before this run
};

}  // namespace tether::sandbox
