#include "FrameMirror.h"

#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QOpenGLFramebufferObject>

#include <algorithm>
#include <cmath>

namespace fivrs {

FrameMirror::FrameMirror() = default;
FrameMirror::~FrameMirror() = default;  // a context must be current (the owner's teardown makes it so)

QImage FrameMirror::capture(unsigned int source, int width, int height, int maxWidth, unsigned int restore) {
  QOpenGLContext* context = QOpenGLContext::currentContext();
  if (!context || width <= 0 || height <= 0 || maxWidth <= 0) return {};
  QOpenGLExtraFunctions* gl = context->extraFunctions();
  const int w = std::min(width, maxWidth);
  const int h = std::max(1, int(std::lround(double(height) * w / width)));
  if (!target_ || target_->width() != w || target_->height() != h)
    target_ = std::make_unique<QOpenGLFramebufferObject>(w, h, QOpenGLFramebufferObject::NoAttachment, GL_TEXTURE_2D, GL_RGBA8);
  if (!target_->isValid()) return {};
  gl->glBindFramebuffer(GL_READ_FRAMEBUFFER, source);
  gl->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target_->handle());
  gl->glDisable(GL_SCISSOR_TEST);
  gl->glBlitFramebuffer(0, 0, width, height, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_LINEAR);
  gl->glBindFramebuffer(GL_READ_FRAMEBUFFER, target_->handle());
  QImage image(w, h, QImage::Format_RGBA8888);
  gl->glPixelStorei(GL_PACK_ALIGNMENT, 4);
  gl->glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, image.bits());
  gl->glBindFramebuffer(GL_READ_FRAMEBUFFER, restore);
  gl->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, restore);
  // OpenGL's rows start at the bottom; VTK leaves alpha 0 where nothing was drawn.
  return image.mirrored().convertToFormat(QImage::Format_RGB888);
}

}  // namespace fivrs
