#pragma once
// Where a frame is drawn: a 4x multisampled framebuffer for the scene (anti-aliased
// edges), resolved into a single-sample one that text and panels are drawn on and that
// is read back as an image or copied to a window. Off-screen and window frames take the
// same path, so they come out the same.

#include <glad/gl.h>

#include "sandbox/render/Image.h"

namespace tether::render {

class FrameTarget {
 public:
  FrameTarget(int width, int height);
  FrameTarget(const FrameTarget&) = delete;
  FrameTarget& operator=(const FrameTarget&) = delete;
  ~FrameTarget();

  int width() const { return width_; }
  int height() const { return height_; }

  void bindForScene() const;        // the multisampled buffer, with depth
  void resolveAndBindForOverlay();  // multisample -> single-sample, then bind that
  Image read() const;               // the single-sample buffer, rows from the top
  void copyToWindow() const;        // the single-sample buffer -> framebuffer 0
  // The same, to a rectangle of framebuffer 0 with its top left corner at (x, y) pixels from
  // the window's top left (the window is windowHeight pixels high).
  void copyToWindow(int x, int y, int windowHeight) const;

 private:
  int width_, height_;
  GLuint sceneFramebuffer_ = 0, sceneColour_ = 0, sceneDepth_ = 0;
  GLuint resolvedFramebuffer_ = 0, resolvedColour_ = 0;
};

// Reads the bound read framebuffer (rows from the top).
Image readFramebuffer(int width, int height);

}  // namespace tether::render
