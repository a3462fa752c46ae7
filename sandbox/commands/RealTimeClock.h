#pragma once
// Playback at a multiple of real time: each frame, the wall time it lasted times the
// multiple is owed to the simulation and paid in whole steps of dt; what is left is carried
// to the next frame. A frame runs at most maxStepsPerFrame steps: a scene slower than real
// time falls behind (and says so) instead of locking the window up.

#include <algorithm>
#include <cmath>

namespace tether::sandbox {

class RealTimeClock {
 public:
  explicit RealTimeClock(double multiple = 1.0, long maxStepsPerFrame = 200)
      : multiple_(multiple), maxSteps_(maxStepsPerFrame) {}

  void setMultiple(double multiple) { multiple_ = multiple; }
  double multiple() const { return multiple_; }

  // Whole steps of dt for a frame that lasted frameSeconds of wall time.
  long stepsFor(double frameSeconds, double dt) {
    owed_ += std::max(frameSeconds, 0.0) * multiple_;
    const double whole = std::floor(owed_ / dt + 1e-9);
    long steps = long(std::max(whole, 0.0));
    behind_ = steps > maxSteps_;
    if (behind_) {
      steps = maxSteps_;
      owed_ = 0.0;  // what cannot be caught up is let go, not piled up
    } else {
      owed_ = std::max(owed_ - double(steps) * dt, 0.0);
    }
    return steps;
  }

  // The last frame could not keep up with the multiple.
  bool fellBehind() const { return behind_; }
  void reset() { owed_ = 0.0; }

 private:
  double multiple_;
  long maxSteps_;
  double owed_ = 0.0;
  bool behind_ = false;
};

}  // namespace tether::sandbox
