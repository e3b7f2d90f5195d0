// GLEW first: nothing before this file's VTK OpenGL headers may include a GL header.
#include "vtk_glew.h"
// clang-format off
#include "ui/view3d/VtkGlState.h"
// clang-format on

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>

namespace sw::ui::vtkgl {

void resetFramebufferBindings(vtkGenericOpenGLRenderWindow* window) {
  window->GetState()->ResetFramebufferBindings();
}

void makeAlphaOpaque(vtkGenericOpenGLRenderWindow* window, int width, int height) {
  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglColorMask mask_saver(state);
  vtkOpenGLState::ScopedglClearColor clear_saver(state);
  vtkOpenGLState::ScopedglViewport viewport_saver(state);
  vtkOpenGLState::ScopedglEnableDisable scissor_saver(state, GL_SCISSOR_TEST);
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->vtkglViewport(0, 0, width, height);
  state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  state->vtkglClearColor(0, 0, 0, 1);
  state->vtkglClear(GL_COLOR_BUFFER_BIT);
}

void finish(vtkGenericOpenGLRenderWindow*) {
  glFinish();
}

std::vector<std::uint8_t> readDefaultFramebuffer(vtkGenericOpenGLRenderWindow* window, int width,
                                                 int height) {
  if (width <= 0 || height <= 0) return {};
  vtkOpenGLState* state = window->GetState();
  state->PushReadFramebufferBinding();
  state->vtkglBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  state->vtkglReadBuffer(GL_BACK);
  state->vtkglPixelStorei(GL_PACK_ALIGNMENT, 1);
  while (glGetError() != GL_NO_ERROR) {
    // Stale errors of earlier calls (TOOLCHAIN.md item 5: VTK leaves some behind).
  }
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(width) * height * 4);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  const bool ok = glGetError() == GL_NO_ERROR;
  state->PopReadFramebufferBinding();
  if (!ok) return {};
  return rgba;
}

}  // namespace sw::ui::vtkgl
