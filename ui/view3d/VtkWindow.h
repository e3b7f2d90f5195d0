#pragma once
// Our Qt6 host of a VTK render window (TOOLCHAIN.md items 1 and 5: Debian's VTK Qt module is built
// for Qt5). A QOpenGLWindow without partial updates owns the OpenGL context; VTK renders into it
// through a vtkGenericOpenGLRenderWindow that does not own a context and asks us to make it
// current. Qt's mouse, wheel, key and enter/leave events are translated into the events of a
// vtkGenericRenderWindowInteractor. Embed it with QWidget::createWindowContainer (ShaftView
// does); Qt widgets cannot be drawn over it, so overlays belong in the VTK scene.
//
// Rendering always goes through paintGL: the interactor does not render itself (EnableRender is
// off), its render requests become update(), which Qt coalesces into one frame per refresh.

#include <vtkNew.h>
#include <vtkSmartPointer.h>

#include <QImage>
#include <QOpenGLWindow>
#include <QPoint>

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkRenderWindow;
class vtkRenderWindowInteractor;

namespace sw::ui {

// 3.2 core, 8-bit RGBA, 24-bit depth, no multisampling: what VTK 9.1 needs and what rendered
// correctly under Xvfb/Mesa (TOOLCHAIN.md item 5).
QSurfaceFormat vtkSurfaceFormat();
// Makes vtkSurfaceFormat() the default; call before the QApplication exists.
void setDefaultVtkSurfaceFormat();

class VtkWindow : public QOpenGLWindow {
  Q_OBJECT

 public:
  explicit VtkWindow(QWindow* parent = nullptr);
  ~VtkWindow() override;

  vtkRenderWindow* renderWindow() const;
  vtkRenderWindowInteractor* interactor() const;

  // Renders now, swaps, and returns when done (for measurements; normal code calls update()).
  void renderNow();
  // The picture as drawn (rendered afresh), opaque; null before the window was exposed.
  QImage grabImage();
  // Milliseconds the last render took (VTK's Render(), read back included when grabbing).
  double lastFrameMilliseconds() const { return m_last_frame_ms; }

 signals:
  void frameRendered(double milliseconds);
  // A left click without drag, in device pixels, origin top left.
  void clicked(QPoint device_pos);
  // The render window took a new size (device pixels).
  void resized();

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;

  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void keyReleaseEvent(QKeyEvent* event) override;
  bool event(QEvent* event) override;  // enter and leave

 private:
  void render();
  void releaseVtk();
  // A press or, with repeat 1, the second press of a double click.
  void press(QMouseEvent* event, int repeat);
  // Mouse position in VTK's convention: device pixels, origin bottom left.
  void setEventPosition(const QPointF& pos, Qt::KeyboardModifiers modifiers, int repeat = 0);

  vtkSmartPointer<vtkGenericOpenGLRenderWindow> m_render_window;
  vtkSmartPointer<vtkGenericRenderWindowInteractor> m_interactor;
  unsigned long m_make_current_tag = 0, m_is_current_tag = 0, m_render_request_tag = 0;
  bool m_vtk_initialized = false;
  double m_last_frame_ms = 0;
  QPoint m_press_pos;
  bool m_left_down = false;
  bool m_dragged = false;
  int m_wheel_pending = 0;  // eighths of a degree not yet sent
};

}  // namespace sw::ui
