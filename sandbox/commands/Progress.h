#pragma once
// Progress of a long command on stderr: a bar redrawn in place on a terminal, a line every
// few seconds otherwise, with the count done and an estimate of the time left. Nothing is
// shown for a command that finishes before quietSeconds.

#include <chrono>
#include <string>

namespace tether::sandbox {

class Progress {
 public:
  // label: what is counted ("bench", "run"); total: how many there are.
  Progress(std::string label, long total, double quietSeconds = 0.0);
  ~Progress();  // ends the line of a bar

  void show(long done, const std::string& detail = "");

 private:
  using Clock = std::chrono::steady_clock;
  std::string label_;
  long total_;
  double quietSeconds_;
  bool terminal_;
  Clock::time_point start_, last_;
  size_t width_ = 0;
  bool shown_ = false;
};

}  // namespace tether::sandbox
