#include "sandbox/commands/Progress.h"

#include <unistd.h>

#include <algorithm>
#include <iostream>
#include <sstream>

namespace tether::sandbox {

Progress::Progress(std::string label, long total, double quietSeconds)
    : label_(std::move(label)),
      total_(std::max(total, 1L)),
      quietSeconds_(quietSeconds),
      terminal_(isatty(2)),
      start_(Clock::now()),
      last_(start_) {}

Progress::~Progress() {
  if (terminal_ && shown_) std::cerr << '\n';
}

void Progress::show(long done, const std::string& detail) {
  const auto now = Clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (elapsed < quietSeconds_) return;
  const double sinceLast = std::chrono::duration<double>(now - last_).count();
  if (shown_ && sinceLast < (terminal_ ? 0.1 : 10.0) && done < total_) return;
  last_ = now;
  shown_ = true;
  const double fraction = std::clamp(double(done) / double(total_), 0.0, 1.0);
  constexpr int width = 30;
  const int filled = int(fraction * width);
  std::ostringstream line;
  line << label_ << " [" << std::string(size_t(filled), '#') << std::string(size_t(width - filled), '.') << "] " << done
       << '/' << total_;
  if (done > 0 && done < total_) {
    const double remaining = elapsed / fraction - elapsed;
    line << ", about "
         << (remaining < 90 ? std::to_string(int(remaining)) + " s" : std::to_string(int(remaining / 60)) + " min")
         << " left";
  }
  if (!detail.empty()) line << "  " << detail;
  std::string text = line.str();
  if (terminal_) {
    const size_t length = text.size();
    text.resize(std::max(length, width_), ' ');  // cover a longer line before it
    width_ = length;
    std::cerr << '\r' << text << std::flush;
  } else {
    std::cerr << text << '\n';
  }
}

}  // namespace tether::sandbox
