#pragma once
// The few calls into VTK's OpenGL internals that the Qt window needs. They live in their own .cpp
// because VTK 9.1 loads OpenGL through GLEW, whose header must come before any other GL header,
// and Qt's OpenGL headers are included by the window (TOOLCHAIN.md item 4).

#include <cstdint>
#include <vector>

class vtkGenericOpenGLRenderWindow;

namespace sw::ui::vtkgl {

// Makes VTK's cached framebuffer bindings match the ones Qt left bound (the window's default
// framebuffer), before every render.
void resetFramebufferBindings(vtkGenericOpenGLRenderWindow* window);

// VTK leaves alpha 0 where nothing was drawn; a compositor would then show the desktop through
// the view, and a read-back gives a transparent picture. Sets alpha to 1 in the bound draw
// framebuffer, through VTK's state cache so that its view of the GL state stays right.
void makeAlphaOpaque(vtkGenericOpenGLRenderWindow* window, int width, int height);

// glFinish: waits until the frame is drawn.
void finish(vtkGenericOpenGLRenderWindow* window);

// Reads the window's default framebuffer (back buffer, right after a render) as RGBA, bottom row
// first. Returns an empty vector when OpenGL reports an error.
std::vector<std::uint8_t> readDefaultFramebuffer(vtkGenericOpenGLRenderWindow* window, int width,
                                                 int height);

}  // namespace sw::ui::vtkgl
