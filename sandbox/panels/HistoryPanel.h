#pragma once
// The history in the window's side bar: which steps are kept (WorldHistory), a button
// one step back, a slider to scrub to any kept step, and what it costs in memory. It
// only asks: the view session restores the worlds, and playing on from a restored step
// replays the run bit for bit (or, with other settings, runs a different future from
// the same past).

#include <cstddef>

namespace tether::sandbox {

struct HistoryStatus {
  long oldestStep = -1, newestStep = -1;  // the kept steps; -1: none
  long currentStep = 0;                   // the step the world is at
  size_t bytes = 0, budget = 0;           // the kept steps' memory and its budget
  bool insideStep = false;                // stepped by iteration or substep: restoring waits
};

struct HistoryRequest {
  long restoreStep = -1;  // a kept step to go back (or forward) to; -1: none
};

// Inside the current ImGui window (the side bar), under the playback buttons: a step
// back button and the slider on one line, what is kept on the next.
HistoryRequest drawHistoryPanel(const HistoryStatus& status);

}  // namespace tether::sandbox
