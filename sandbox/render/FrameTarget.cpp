#include "sandbox/render/FrameTarget.h"

#include <algorithm>
#include <string>

#include "sandbox/render/RenderError.h"

namespace tether::render {

namespace {

constexpr GLsizei sampleCount = 4;

void checkComplete(const char* which) {
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw RenderError(std::string("the ") + which + " framebuffer is incomplete (status " +
                      std::to_string(status) + ")");
  }
}

}  // namespace

FrameTarget::FrameTarget(int width, int height) : width_(width), height_(height) {
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  if (width < 1 || height < 1 || width > maxSize || height > maxSize) {
    throw RenderError("a frame of " + std::to_string(width) + "x" + std::to_string(height) +
                      " is outside what OpenGL offers here (1 to " + std::to_string(maxSize) + " pixels a side)");
  }
  glGenRenderbuffers(1, &sceneColour_);
  glBindRenderbuffer(GL_RENDERBUFFER, sceneColour_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, sampleCount, GL_RGBA8, width, height);
  glGenRenderbuffers(1, &sceneDepth_);
  glBindRenderbuffer(GL_RENDERBUFFER, sceneDepth_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, sampleCount, GL_DEPTH_COMPONENT24, width, height);
  glGenFramebuffers(1, &sceneFramebuffer_);
  glBindFramebuffer(GL_FRAMEBUFFER, sceneFramebuffer_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, sceneColour_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, sceneDepth_);
  checkComplete("multisampled scene");

  glGenRenderbuffers(1, &resolvedColour_);
  glBindRenderbuffer(GL_RENDERBUFFER, resolvedColour_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  glGenFramebuffers(1, &resolvedFramebuffer_);
  glBindFramebuffer(GL_FRAMEBUFFER, resolvedFramebuffer_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolvedColour_);
  checkComplete("resolved");
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

FrameTarget::~FrameTarget() {
  glDeleteFramebuffers(1, &sceneFramebuffer_);
  glDeleteFramebuffers(1, &resolvedFramebuffer_);
  glDeleteRenderbuffers(1, &sceneColour_);
  glDeleteRenderbuffers(1, &sceneDepth_);
  glDeleteRenderbuffers(1, &resolvedColour_);
}

void FrameTarget::bindForScene() const {
  glBindFramebuffer(GL_FRAMEBUFFER, sceneFramebuffer_);
  glViewport(0, 0, width_, height_);
}

void FrameTarget::resolveAndBindForOverlay() {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, sceneFramebuffer_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolvedFramebuffer_);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, resolvedFramebuffer_);
  glViewport(0, 0, width_, height_);
}

Image FrameTarget::read() const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolvedFramebuffer_);
  return readFramebuffer(width_, height_);
}

void FrameTarget::copyToWindow() const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolvedFramebuffer_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void FrameTarget::copyToWindow(int x, int y, int windowHeight) const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolvedFramebuffer_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  const int bottom = windowHeight - y - height_;  // OpenGL counts rows from the bottom
  glBlitFramebuffer(0, 0, width_, height_, x, bottom, x + width_, bottom + height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

Image readFramebuffer(int width, int height) {
  Image image;
  image.width = width;
  image.height = height;
  image.rgba.resize(size_t(width) * size_t(height) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.rgba.data());
  // Frames are opaque: blending text onto the frame leaves partial alpha behind.
  for (size_t i = 3; i < image.rgba.size(); i += 4) image.rgba[i] = 255;
  // OpenGL's rows start at the bottom; images start at the top.
  const size_t rowBytes = size_t(width) * 4;
  for (int y = 0; y < height / 2; ++y) {
    std::swap_ranges(image.rgba.begin() + std::ptrdiff_t(size_t(y) * rowBytes),
                     image.rgba.begin() + std::ptrdiff_t(size_t(y + 1) * rowBytes),
                     image.rgba.begin() + std::ptrdiff_t(size_t(height - 1 - y) * rowBytes));
  }
  return image;
}

}  // namespace tether::render
