#pragma once
// Where things go in the window: the panels have their own places, a side bar on the
// right (the control panel, plots over time, the history) and a dock along the bottom
// (the solver panel), and the scene is drawn in what they leave free and framed in it,
// so that no panel ever covers the scene. Sizes follow the font (and so the UI scale),
// within shares of the window, so a projector at 1920x1080 gets readable panels and a
// scene as large as before.

#include "sandbox/render/PixelRect.h"

namespace tether::sandbox {

using render::PixelRect;  // pixels from the window's top left corner

struct ViewLayout {
  PixelRect scene;
  PixelRect sideBar;     // empty (zero width) when the panels are hidden
  PixelRect bottomDock;  // its title bar alone when the dock is collapsed
};

// fontPixels: the panels' font size (it sets their sizes); dockOpen: the solver panel is
// unfolded; hidden: no panels at all (the scene takes the whole window).
ViewLayout layoutView(int width, int height, float fontPixels, bool dockOpen, bool hidden);

}  // namespace tether::sandbox
