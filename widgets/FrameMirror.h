#pragma once
// A small copy of a frame for the instructor's mirror, taken on the GPU: the source framebuffer
// is scaled down with one glBlitFramebuffer into a framebuffer of the mirror's size and only that
// is read back, so a 10 Hz mirror costs the session a fraction of a millisecond per copy instead
// of a full-size readback. Call with the frame's OpenGL context current (View3DWidget's
// frameRendered, which is emitted inside paintGL).
#include <QImage>

#include <memory>

class QOpenGLFramebufferObject;

namespace fivrs {

class FrameMirror {
 public:
  FrameMirror();
  ~FrameMirror();
  FrameMirror(const FrameMirror&) = delete;
  FrameMirror& operator=(const FrameMirror&) = delete;

  // The framebuffer `source` (width x height) scaled to at most maxWidth pixels wide, aspect
  // kept, top row first; null when the context has no framebuffer blits. `restoreFramebuffer` is
  // bound again for drawing and reading afterwards (the widget's own).
  QImage capture(unsigned int source, int width, int height, int maxWidth, unsigned int restoreFramebuffer);

 private:
  std::unique_ptr<QOpenGLFramebufferObject> target_;
};

}  // namespace fivrs
