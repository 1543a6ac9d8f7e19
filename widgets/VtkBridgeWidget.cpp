#include "VtkBridgeWidget.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <QWheelEvent>
#include <QtMath>
#include <qopengl.h>  // GL enums only; every GL call goes through vtkOpenGLState

#include <vtkCommand.h>
#include <vtkOpenGLState.h>

namespace fivrs {

void VtkBridgeWidget::installDefaultSurfaceFormat() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setRedBufferSize(8);
  format.setGreenBufferSize(8);
  format.setBlueBufferSize(8);
  format.setAlphaBufferSize(8);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(8);
  // VTK renders into its own framebuffer and we blit with GL_NEAREST; a multisampled Qt
  // framebuffer would only cost memory and makes the blit fail.
  format.setSamples(0);
  QSurfaceFormat::setDefaultFormat(format);
}

VtkBridgeWidget::VtkBridgeWidget(QWidget* parent) : QOpenGLWidget(parent) {
  // Qt owns the context; VTK must not create a window or context of its own, and must not blit
  // at the end of Render(): paintGL does that into Qt's framebuffer.
  renderWindow_->SetOwnContext(0);
  renderWindow_->SetFrameBlitModeToNoBlit();
  renderWindow_->SetReadyForRendering(false);  // nothing to render into before initializeGL
  renderWindow_->SetMultiSamples(0);
  renderWindow_->SetIsDirect(1);
  renderWindow_->SetSupportsOpenGL(1);
  renderWindow_->SetMapped(1);
  // Core profiles reject glLineWidth > 1: make VTK draw wide lines with its own shader.
  renderWindow_->SetForceMaximumHardwareLineWidth(1.0f);
  makeCurrentTag_ = renderWindow_->AddObserver(vtkCommand::WindowMakeCurrentEvent, this,
                                               &VtkBridgeWidget::onMakeCurrent);
  isCurrentTag_ = renderWindow_->AddObserver(vtkCommand::WindowIsCurrentEvent, this,
                                             &VtkBridgeWidget::onIsCurrent);

  interactor_->SetRenderWindow(renderWindow_);
  // The interactor (and its styles and widgets) must never render by itself: that would happen
  // outside paintGL, with Qt's GL state. It asks for a frame through RenderEvent instead.
  interactor_->EnableRenderOff();
  renderTag_ = interactor_->AddObserver(vtkCommand::RenderEvent, this,
                                        &VtkBridgeWidget::onInteractorRender);
  interactor_->Initialize();

  setFocusPolicy(Qt::StrongFocus);  // key events ('r' and friends) need focus
  setMinimumSize(32, 32);
}

VtkBridgeWidget::~VtkBridgeWidget() {
  // ~QOpenGLWidget destroys the context after this object is gone: the slot must not run then.
  QObject::disconnect(contextDestroyed_);
  releaseGraphicsResources();
  renderWindow_->RemoveObserver(makeCurrentTag_);
  renderWindow_->RemoveObserver(isCurrentTag_);
  interactor_->RemoveObserver(renderTag_);
}

vtkGenericOpenGLRenderWindow* VtkBridgeWidget::renderWindow() const { return renderWindow_; }
vtkGenericRenderWindowInteractor* VtkBridgeWidget::interactor() const { return interactor_; }

QImage VtkBridgeWidget::grabRendered() {
  // grabFramebuffer runs paintGL itself, so the frame reflects the scene as it is now.
  return grabFramebuffer().convertToFormat(QImage::Format_RGB32);
}

void VtkBridgeWidget::releaseGraphicsResources() {
  if (!glReady_) return;
  makeCurrent();  // outside VTK's render, QOpenGLWidget::makeCurrent is the right call
  renderWindow_->Finalize();
  doneCurrent();
  glReady_ = false;
}

void VtkBridgeWidget::initializeGL() {
  // Qt makes the context current on an offscreen surface; VTK's make-current requests reuse it.
  surface_ = context()->surface();
  if (!renderWindow_->InitializeFromCurrentContext()) {
    qWarning("VtkBridgeWidget: VTK cannot use this OpenGL context (needs 3.2 core); 3D disabled");
    return;
  }
  glReady_ = true;
  updateVtkSize();
  QObject::disconnect(contextDestroyed_);
  // Reparenting to another top-level window recreates the context: free VTK's objects in the old
  // one, initializeGL will build them again in the new one.
  contextDestroyed_ = connect(context(), &QOpenGLContext::aboutToBeDestroyed, this,
                              [this] { releaseGraphicsResources(); }, Qt::DirectConnection);
}

void VtkBridgeWidget::resizeGL(int, int) { updateVtkSize(); }

void VtkBridgeWidget::updateVtkSize() {
  // VTK works in device pixels; Qt's event and widget coordinates are logical.
  const qreal dpr = devicePixelRatio();
  const int w = qMax(1, qRound(width() * dpr));
  const int h = qMax(1, qRound(height() * dpr));
  renderWindow_->SetSize(w, h);
  interactor_->SetSize(w, h);
}

void VtkBridgeWidget::paintGL() {
  if (!glReady_) return;
  updateVtkSize();
  const int w = renderWindow_->GetSize()[0];
  const int h = renderWindow_->GetSize()[1];
  vtkOpenGLState* state = renderWindow_->GetState();

  // Qt changed GL state behind VTK's cache: re-read it, keep a copy for Qt, render, give it back.
  state->Reset();
  state->Push();
  state->vtkglDepthFunc(GL_LEQUAL);  // Qt leaves GL_LESS; VTK's passes expect GL_LEQUAL
  renderWindow_->SetReadyForRendering(true);
  renderWindow_->Render();
  renderWindow_->SetReadyForRendering(false);
  state->Pop();

  // Copy VTK's display framebuffer into the widget's framebuffer (not necessarily FBO 0).
  state->PushFramebufferBindings();
  state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  {
    vtkOpenGLState::ScopedglViewport viewport(state);
    vtkOpenGLState::ScopedglScissor scissor(state);
    vtkOpenGLState::ScopedglEnableDisable scissorTest(state, GL_SCISSOR_TEST);
    state->vtkglDisable(GL_SCISSOR_TEST);  // glBlitFramebuffer honours the scissor box
    state->vtkglViewport(0, 0, w, h);
    renderWindow_->BlitDisplayFramebuffer(0, 0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT,
                                          GL_NEAREST);
    // VTK's background alpha is 0; Qt composes the widget with alpha, so force it opaque.
    vtkOpenGLState::ScopedglColorMask colorMask(state);
    vtkOpenGLState::ScopedglClearColor clearColor(state);
    state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    state->vtkglClearColor(0.f, 0.f, 0.f, 1.f);
    state->vtkglClear(GL_COLOR_BUFFER_BIT);
  }
  state->PopFramebufferBindings();
  emit frameRendered();
}

void VtkBridgeWidget::onMakeCurrent(vtkObject*, unsigned long, void*) {
  // Never QOpenGLWidget::makeCurrent() here: it rebinds Qt's FBO under VTK's feet (black frames).
  QOpenGLContext* ctx = context();
  if (ctx && surface_ && QOpenGLContext::currentContext() != ctx) ctx->makeCurrent(surface_);
}

void VtkBridgeWidget::onIsCurrent(vtkObject*, unsigned long, void* callData) {
  *static_cast<bool*>(callData) = context() && QOpenGLContext::currentContext() == context();
}

void VtkBridgeWidget::onInteractorRender(vtkObject*, unsigned long, void*) { update(); }

// ---- Qt events -> VTK interactor --------------------------------------------------------------

void VtkBridgeWidget::setMouseInfo(const QPointF& pos, Qt::KeyboardModifiers modifiers,
                                   int repeat) {
  const qreal dpr = devicePixelRatio();
  // FlipY: Qt's origin is top-left, VTK's bottom-left.
  interactor_->SetEventInformationFlipY(qRound(pos.x() * dpr), qRound(pos.y() * dpr),
                                        (modifiers & Qt::ControlModifier) ? 1 : 0,
                                        (modifiers & Qt::ShiftModifier) ? 1 : 0, 0, repeat);
  interactor_->SetAltKey((modifiers & Qt::AltModifier) ? 1 : 0);
}

static unsigned long buttonEvent(Qt::MouseButton b, bool press) {
  switch (b) {
    case Qt::LeftButton:
      return press ? vtkCommand::LeftButtonPressEvent : vtkCommand::LeftButtonReleaseEvent;
    case Qt::MiddleButton:
      return press ? vtkCommand::MiddleButtonPressEvent : vtkCommand::MiddleButtonReleaseEvent;
    case Qt::RightButton:
      return press ? vtkCommand::RightButtonPressEvent : vtkCommand::RightButtonReleaseEvent;
    default: return vtkCommand::NoEvent;
  }
}

void VtkBridgeWidget::mousePressEvent(QMouseEvent* e) {
  setMouseInfo(e->position(), e->modifiers(), 0);
  if (unsigned long id = buttonEvent(e->button(), true)) interactor_->InvokeEvent(id);
  e->accept();
}

void VtkBridgeWidget::mouseDoubleClickEvent(QMouseEvent* e) {
  setMouseInfo(e->position(), e->modifiers(), 1);  // VTK marks double clicks by repeat count
  if (unsigned long id = buttonEvent(e->button(), true)) interactor_->InvokeEvent(id);
  e->accept();
}

void VtkBridgeWidget::mouseReleaseEvent(QMouseEvent* e) {
  setMouseInfo(e->position(), e->modifiers(), 0);
  if (unsigned long id = buttonEvent(e->button(), false)) interactor_->InvokeEvent(id);
  e->accept();
}

void VtkBridgeWidget::mouseMoveEvent(QMouseEvent* e) {
  setMouseInfo(e->position(), e->modifiers(), 0);
  interactor_->InvokeEvent(vtkCommand::MouseMoveEvent);
  e->accept();
}

void VtkBridgeWidget::wheelEvent(QWheelEvent* e) {
  setMouseInfo(e->position(), e->modifiers(), 0);
  const QPoint d = e->angleDelta();
  if (d.y() > 0) interactor_->InvokeEvent(vtkCommand::MouseWheelForwardEvent);
  else if (d.y() < 0) interactor_->InvokeEvent(vtkCommand::MouseWheelBackwardEvent);
  else if (d.x() > 0) interactor_->InvokeEvent(vtkCommand::MouseWheelRightEvent);
  else if (d.x() < 0) interactor_->InvokeEvent(vtkCommand::MouseWheelLeftEvent);
  e->accept();
}

void VtkBridgeWidget::enterEvent(QEnterEvent* e) {
  setMouseInfo(e->position(), Qt::NoModifier, 0);
  interactor_->InvokeEvent(vtkCommand::EnterEvent);
}

void VtkBridgeWidget::leaveEvent(QEvent*) { interactor_->InvokeEvent(vtkCommand::LeaveEvent); }

// X11 keysym names for the keys VTK's styles and widgets look at; printable keys use their text.
static const char* keySym(int key) {
  switch (key) {
    case Qt::Key_Left: return "Left";
    case Qt::Key_Right: return "Right";
    case Qt::Key_Up: return "Up";
    case Qt::Key_Down: return "Down";
    case Qt::Key_PageUp: return "Prior";
    case Qt::Key_PageDown: return "Next";
    case Qt::Key_Home: return "Home";
    case Qt::Key_End: return "End";
    case Qt::Key_Escape: return "Escape";
    case Qt::Key_Return: return "Return";
    case Qt::Key_Enter: return "KP_Enter";
    case Qt::Key_Tab: return "Tab";
    case Qt::Key_Backspace: return "BackSpace";
    case Qt::Key_Delete: return "Delete";
    case Qt::Key_Space: return "space";
    case Qt::Key_Shift: return "Shift_L";
    case Qt::Key_Control: return "Control_L";
    case Qt::Key_Alt: return "Alt_L";
    default: return nullptr;
  }
}

void VtkBridgeWidget::forwardKey(QKeyEvent* e, bool press) {
  const QString text = e->text();
  const char ascii = (text.size() == 1 && text.at(0).unicode() < 128)
                         ? static_cast<char>(text.at(0).unicode())
                         : '\0';
  QByteArray sym = keySym(e->key()) ? QByteArray(keySym(e->key()))
                                    : (ascii > ' ' ? QByteArray(1, ascii) : QByteArray("None"));
  interactor_->SetKeyEventInformation((e->modifiers() & Qt::ControlModifier) ? 1 : 0,
                                      (e->modifiers() & Qt::ShiftModifier) ? 1 : 0, ascii,
                                      e->isAutoRepeat() ? 1 : 0, sym.constData());
  interactor_->SetAltKey((e->modifiers() & Qt::AltModifier) ? 1 : 0);
  if (press) {
    interactor_->InvokeEvent(vtkCommand::KeyPressEvent);
    if (ascii) interactor_->InvokeEvent(vtkCommand::CharEvent);
  } else {
    interactor_->InvokeEvent(vtkCommand::KeyReleaseEvent);
  }
  e->accept();
}

void VtkBridgeWidget::keyPressEvent(QKeyEvent* e) { forwardKey(e, true); }
void VtkBridgeWidget::keyReleaseEvent(QKeyEvent* e) { forwardKey(e, false); }

}  // namespace fivrs
