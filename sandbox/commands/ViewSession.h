#pragma once
// The window's session (`sandbox view`): the scene (or the scene under two to four solvers,
// in tiles stepped together), drawn in the part of the window the panels leave free; the
// control panel, the plots over time and the solver panel in their places; playback at a
// multiple of real time; the keys, the mouse and scripted input; recording; reloading the
// scene file when it changes.

#include <memory>

#include "sandbox/commands/ViewCommand.h"
#include "sandbox/window/Window.h"

namespace tether::sandbox {

class ViewSession {
 public:
  // Throws CommandError for a scene or input file that cannot be loaded.
  ViewSession(const ViewPlan& plan, window::Window& window);
  ~ViewSession();
  void run();

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace tether::sandbox
