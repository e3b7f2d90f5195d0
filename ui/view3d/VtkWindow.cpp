#include "ui/view3d/VtkWindow.h"

#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>

#include <QElapsedTimer>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QSurfaceFormat>
#include <QWheelEvent>
#include <cstring>
#include <string>

#include "ui/view3d/VtkCallback.h"
#include "ui/view3d/VtkGlState.h"

namespace sw::ui {
namespace {

// Mouse travel (device pixels) beyond which a press-release is a drag, not a click.
constexpr int kClickSlop = 4;

// X11 key symbols of the keys VTK's interactor styles know by name.
const char* keySym(int key) {
  switch (key) {
    case Qt::Key_Left:
      return "Left";
    case Qt::Key_Right:
      return "Right";
    case Qt::Key_Up:
      return "Up";
    case Qt::Key_Down:
      return "Down";
    case Qt::Key_PageUp:
      return "Prior";
    case Qt::Key_PageDown:
      return "Next";
    case Qt::Key_Home:
      return "Home";
    case Qt::Key_End:
      return "End";
    case Qt::Key_Escape:
      return "Escape";
    case Qt::Key_Return:
    case Qt::Key_Enter:
      return "Return";
    case Qt::Key_Space:
      return "space";
    case Qt::Key_Shift:
      return "Shift_L";
    case Qt::Key_Control:
      return "Control_L";
    case Qt::Key_Alt:
      return "Alt_L";
    default:
      return nullptr;
  }
}

}  // namespace

QSurfaceFormat vtkSurfaceFormat() {
  QSurfaceFormat format;
  format.setRenderableType(QSurfaceFormat::OpenGL);
  format.setVersion(3, 2);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
  format.setRedBufferSize(8);
  format.setGreenBufferSize(8);
  format.setBlueBufferSize(8);
  format.setAlphaBufferSize(8);
  format.setDepthBufferSize(24);
  format.setStencilBufferSize(0);
  format.setSamples(0);
  return format;
}

void setDefaultVtkSurfaceFormat() {
  QSurfaceFormat::setDefaultFormat(vtkSurfaceFormat());
}

VtkWindow::VtkWindow(QWindow* parent) : QOpenGLWindow(NoPartialUpdate, parent) {
  setFormat(vtkSurfaceFormat());
  m_render_window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  // Qt owns the context; VTK must not create or destroy one, and must not render before
  // initializeGL made it exist.
  m_render_window->SetOwnContext(false);
  m_render_window->SetReadyForRendering(false);
  m_render_window->SetMultiSamples(0);
  // Qt's core profile context is forward compatible, where glLineWidth > 1 is an error and lines
  // stay one pixel wide. Saying the hardware draws only thin lines makes VTK draw wide ones
  // itself (a geometry shader).
  m_render_window->SetForceMaximumHardwareLineWidth(1);

  m_interactor = vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
  m_interactor->SetRenderWindow(m_render_window);
  // The interactor's renders become paint requests (see the header).
  m_interactor->EnableRenderOff();
  m_render_request_tag = observe(m_interactor, vtkCommand::RenderEvent,
                                 [this](vtkObject*, unsigned long, void*) { update(); });
  m_interactor->Initialize();
}

VtkWindow::~VtkWindow() {
  releaseVtk();
  m_interactor->RemoveObserver(m_render_request_tag);
}

vtkRenderWindow* VtkWindow::renderWindow() const {
  return m_render_window;
}
vtkRenderWindowInteractor* VtkWindow::interactor() const {
  return m_interactor;
}

void VtkWindow::initializeGL() {
  // VTK asks whether its context is current and to make it current, e.g. when a mapper frees its
  // buffers outside paintGL.
  m_make_current_tag = observe(m_render_window, vtkCommand::WindowMakeCurrentEvent,
                               [this](vtkObject*, unsigned long, void*) {
                                 if (context() != nullptr) makeCurrent();
                               });
  m_is_current_tag =
      observe(m_render_window, vtkCommand::WindowIsCurrentEvent,
              [this](vtkObject*, unsigned long, void* call_data) {
                *static_cast<bool*>(call_data) =
                    context() != nullptr && QOpenGLContext::currentContext() == context();
              });
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &VtkWindow::releaseVtk,
          Qt::DirectConnection);
  m_render_window->SetReadyForRendering(true);
  m_render_window->SetMapped(1);
  const qreal dpr = devicePixelRatio();
  m_interactor->UpdateSize(static_cast<int>(width() * dpr), static_cast<int>(height() * dpr));
  m_render_window->OpenGLInitContext();
  m_vtk_initialized = true;
}

void VtkWindow::releaseVtk() {
  if (!m_vtk_initialized) return;
  m_vtk_initialized = false;
  if (context() != nullptr) makeCurrent();
  m_render_window->Finalize();
  m_render_window->SetReadyForRendering(false);
  m_render_window->RemoveObserver(m_make_current_tag);
  m_render_window->RemoveObserver(m_is_current_tag);
  if (context() != nullptr) doneCurrent();
}

void VtkWindow::resizeGL(int, int) {
  // The arguments are in device-independent pixels; VTK works in device pixels.
  const qreal dpr = devicePixelRatio();
  m_interactor->UpdateSize(static_cast<int>(width() * dpr), static_cast<int>(height() * dpr));
  Q_EMIT resized();
}

void VtkWindow::render() {
  if (!m_vtk_initialized) return;
  QElapsedTimer timer;
  timer.start();
  vtkgl::resetFramebufferBindings(m_render_window);
  m_render_window->Render();
  const int* size = m_render_window->GetSize();
  vtkgl::makeAlphaOpaque(m_render_window, size[0], size[1]);
  // Wait for the rasteriser, so that the time is the frame's and not only its submission.
  vtkgl::finish(m_render_window);
  m_last_frame_ms = static_cast<double>(timer.nsecsElapsed()) * 1e-6;
}

void VtkWindow::paintGL() {
  render();
  if (m_vtk_initialized) Q_EMIT frameRendered(m_last_frame_ms);
}

void VtkWindow::renderNow() {
  if (!isExposed() || context() == nullptr) return;
  makeCurrent();
  paintGL();
  context()->swapBuffers(this);
}

QImage VtkWindow::grabImage() {
  if (!isExposed() || context() == nullptr || !m_vtk_initialized) return {};
  makeCurrent();
  render();
  const int* size = m_render_window->GetSize();
  const int w = size[0], h = size[1];
  const std::vector<std::uint8_t> rgba = vtkgl::readDefaultFramebuffer(m_render_window, w, h);
  if (rgba.empty()) return {};
  QImage image(w, h, QImage::Format_RGBX8888);
  const auto row_bytes = static_cast<std::size_t>(w) * 4;
  for (int y = 0; y < h; ++y) {
    // OpenGL's rows start at the bottom.
    uchar* dst = image.scanLine(y);
    std::memcpy(dst, rgba.data() + static_cast<std::size_t>(h - 1 - y) * row_bytes, row_bytes);
    for (int x = 0; x < w; ++x)
      dst[4 * x + 3] = 255;
  }
  image.setDevicePixelRatio(devicePixelRatio());
  return image;
}

void VtkWindow::setEventPosition(const QPointF& pos, Qt::KeyboardModifiers modifiers, int repeat) {
  const qreal dpr = devicePixelRatio();
  m_interactor->SetAltKey((modifiers & Qt::AltModifier) != 0 ? 1 : 0);
  m_interactor->SetEventInformationFlipY(static_cast<int>(pos.x() * dpr),
                                         static_cast<int>(pos.y() * dpr),
                                         (modifiers & Qt::ControlModifier) != 0 ? 1 : 0,
                                         (modifiers & Qt::ShiftModifier) != 0 ? 1 : 0, 0, repeat);
}

void VtkWindow::mousePressEvent(QMouseEvent* event) {
  press(event, 0);
}

void VtkWindow::mouseDoubleClickEvent(QMouseEvent* event) {
  // Qt sends a double click in place of the second press.
  press(event, 1);
}

void VtkWindow::press(QMouseEvent* event, int repeat) {
  setEventPosition(event->position(), event->modifiers(), repeat);
  switch (event->button()) {
    case Qt::LeftButton:
      m_left_down = true;
      m_dragged = false;
      m_press_pos = event->position().toPoint();
      m_interactor->InvokeEvent(vtkCommand::LeftButtonPressEvent, nullptr);
      break;
    case Qt::MiddleButton:
      m_interactor->InvokeEvent(vtkCommand::MiddleButtonPressEvent, nullptr);
      break;
    case Qt::RightButton:
      m_interactor->InvokeEvent(vtkCommand::RightButtonPressEvent, nullptr);
      break;
    default:
      break;
  }
  event->accept();
}

void VtkWindow::mouseReleaseEvent(QMouseEvent* event) {
  setEventPosition(event->position(), event->modifiers());
  switch (event->button()) {
    case Qt::LeftButton: {
      m_interactor->InvokeEvent(vtkCommand::LeftButtonReleaseEvent, nullptr);
      const bool click = m_left_down && !m_dragged;
      m_left_down = false;
      if (click) {
        const QPointF device = event->position() * devicePixelRatio();
        Q_EMIT clicked(device.toPoint());
      }
      break;
    }
    case Qt::MiddleButton:
      m_interactor->InvokeEvent(vtkCommand::MiddleButtonReleaseEvent, nullptr);
      break;
    case Qt::RightButton:
      m_interactor->InvokeEvent(vtkCommand::RightButtonReleaseEvent, nullptr);
      break;
    default:
      break;
  }
  event->accept();
}

void VtkWindow::mouseMoveEvent(QMouseEvent* event) {
  if (m_left_down && (event->position().toPoint() - m_press_pos).manhattanLength() > kClickSlop)
    m_dragged = true;
  setEventPosition(event->position(), event->modifiers());
  m_interactor->InvokeEvent(vtkCommand::MouseMoveEvent, nullptr);
  event->accept();
}

void VtkWindow::wheelEvent(QWheelEvent* event) {
  setEventPosition(event->position(), event->modifiers());
  // One VTK wheel event per notch (120 eighths of a degree); touchpads send smaller steps, which
  // add up.
  m_wheel_pending += event->angleDelta().y();
  while (m_wheel_pending >= 120) {
    m_interactor->InvokeEvent(vtkCommand::MouseWheelForwardEvent, nullptr);
    m_wheel_pending -= 120;
  }
  while (m_wheel_pending <= -120) {
    m_interactor->InvokeEvent(vtkCommand::MouseWheelBackwardEvent, nullptr);
    m_wheel_pending += 120;
  }
  event->accept();
}

void VtkWindow::keyPressEvent(QKeyEvent* event) {
  const Qt::KeyboardModifiers mods = event->modifiers();
  const QByteArray text = event->text().toLatin1();
  const char code = text.size() == 1 ? text.at(0) : '\0';
  const char* sym = keySym(event->key());
  const std::string sym_text = sym != nullptr ? std::string(sym) : std::string(1, code);
  m_interactor->SetKeyEventInformation((mods & Qt::ControlModifier) != 0 ? 1 : 0,
                                       (mods & Qt::ShiftModifier) != 0 ? 1 : 0, code,
                                       event->isAutoRepeat() ? 1 : 0, sym_text.c_str());
  m_interactor->SetAltKey((mods & Qt::AltModifier) != 0 ? 1 : 0);
  m_interactor->InvokeEvent(vtkCommand::KeyPressEvent, nullptr);
  if (code != '\0') m_interactor->InvokeEvent(vtkCommand::CharEvent, nullptr);
  event->accept();
}

void VtkWindow::keyReleaseEvent(QKeyEvent* event) {
  const Qt::KeyboardModifiers mods = event->modifiers();
  const QByteArray text = event->text().toLatin1();
  const char code = text.size() == 1 ? text.at(0) : '\0';
  const char* sym = keySym(event->key());
  const std::string sym_text = sym != nullptr ? std::string(sym) : std::string(1, code);
  m_interactor->SetKeyEventInformation((mods & Qt::ControlModifier) != 0 ? 1 : 0,
                                       (mods & Qt::ShiftModifier) != 0 ? 1 : 0, code, 0,
                                       sym_text.c_str());
  m_interactor->InvokeEvent(vtkCommand::KeyReleaseEvent, nullptr);
  event->accept();
}

bool VtkWindow::event(QEvent* event) {
  switch (event->type()) {
    case QEvent::Enter:
      m_interactor->InvokeEvent(vtkCommand::EnterEvent, nullptr);
      break;
    case QEvent::Leave:
      m_interactor->InvokeEvent(vtkCommand::LeaveEvent, nullptr);
      break;
    default:
      break;
  }
  return QOpenGLWindow::event(event);
}

}  // namespace sw::ui
