#pragma once
// Plots over time in the window: kinetic, potential and total energy, and the largest
// constraint error |C|, one point per step, for the last few hundred steps.

#include <deque>

#include "physics/world/World.h"

namespace tether::sandbox {

class TimePlots {
 public:
  explicit TimePlots(size_t capacity = 600) : capacity_(capacity) {}

  template <int D>
  void record(const World<D>& world);
  void clear();
  // Drops the samples after `time` (the world went back to it).
  void forgetAfter(double time);
  // Inside the current ImGui window, as wide as it is.
  void draw() const;

 private:
  struct Sample {
    double time, kinetic, potential, maxError;
  };
  size_t capacity_;
  std::deque<Sample> samples_;
};

}  // namespace tether::sandbox
