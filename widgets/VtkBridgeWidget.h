#pragma once
// A QOpenGLWidget that hosts a VTK render window. VTK 9.1's own Qt widget is built against Qt 5
// on Debian, so the workstation carries this small bridge (STACK.md, "Hosting VTK in a Qt 6
// widget"): VTK renders into its own offscreen framebuffer inside Qt's context, and paintGL blits
// the result into the widget's framebuffer.
#include <QImage>
#include <QMetaObject>
#include <QOpenGLWidget>

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkNew.h>

class QSurface;

namespace fivrs {

class VtkBridgeWidget : public QOpenGLWidget {
  Q_OBJECT
 public:
  explicit VtkBridgeWidget(QWidget* parent = nullptr);
  ~VtkBridgeWidget() override;

  // OpenGL 3.2 core, RGBA8, depth 24, stencil 8, no multisampling. Call before QApplication
  // exists: the top-level window and every QOpenGLWidget must agree on the format.
  static void installDefaultSurfaceFormat();

  vtkGenericOpenGLRenderWindow* renderWindow() const;
  vtkGenericRenderWindowInteractor* interactor() const;

  // Renders now (through paintGL) and returns the frame as RGB32. Works while hidden too.
  QImage grabRendered();

  // Frees VTK's GL objects while the context can still be made current. Owners of props call it
  // before they go away; the destructor calls it too. Safe to call more than once.
  void releaseGraphicsResources();

 signals:
  // After each completed paintGL, i.e. once the VTK frame is in the widget's framebuffer.
  void frameRendered();

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;

  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void keyReleaseEvent(QKeyEvent* event) override;
  void enterEvent(QEnterEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  void onMakeCurrent(vtkObject*, unsigned long, void*);
  void onIsCurrent(vtkObject*, unsigned long, void* callData);
  void onInteractorRender(vtkObject*, unsigned long, void*);
  void setMouseInfo(const QPointF& pos, Qt::KeyboardModifiers modifiers, int repeat);
  void forwardKey(QKeyEvent* event, bool press);
  void updateVtkSize();

  vtkNew<vtkGenericOpenGLRenderWindow> renderWindow_;
  vtkNew<vtkGenericRenderWindowInteractor> interactor_;
  QSurface* surface_ = nullptr;  // the offscreen surface Qt made current in initializeGL
  bool glReady_ = false;
  unsigned long makeCurrentTag_ = 0, isCurrentTag_ = 0, renderTag_ = 0;
  QMetaObject::Connection contextDestroyed_;
};

}  // namespace fivrs
