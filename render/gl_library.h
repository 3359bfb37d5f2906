// The OSMesa and OpenGL entry points, loaded from libOSMesa when the first
// renderer is made. Linking libOSMesa directly would load LLVM (tens of MB)
// into every dynav process, including batch runs that never draw.
#pragma once

// glBlendFuncSeparate (GL 1.4) is declared only with the extension prototypes.
#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/osmesa.h>

namespace dynav {

struct GlLibrary {
  decltype(&::OSMesaCreateContextAttribs) OSMesaCreateContextAttribs;
  decltype(&::OSMesaMakeCurrent) OSMesaMakeCurrent;
  decltype(&::OSMesaGetCurrentContext) OSMesaGetCurrentContext;
  decltype(&::OSMesaDestroyContext) OSMesaDestroyContext;
  decltype(&::glBegin) Begin;
  decltype(&::glEnd) End;
  decltype(&::glVertex2d) Vertex2d;
  decltype(&::glColor4ub) Color4ub;
  decltype(&::glLineWidth) LineWidth;
  decltype(&::glLineStipple) LineStipple;
  decltype(&::glEnable) Enable;
  decltype(&::glDisable) Disable;
  decltype(&::glBlendFuncSeparate) BlendFuncSeparate;
  decltype(&::glMatrixMode) MatrixMode;
  decltype(&::glLoadIdentity) LoadIdentity;
  decltype(&::glOrtho) Ortho;
  decltype(&::glViewport) Viewport;
  decltype(&::glScissor) Scissor;
  decltype(&::glShadeModel) ShadeModel;
  decltype(&::glClearColor) ClearColor;
  decltype(&::glClear) Clear;
  decltype(&::glFinish) Finish;
};

// The loaded library (libOSMesa.so.8, or the file named by the environment
// variable DYNAV_OSMESA_LIBRARY). Loaded once per process; throws RenderError
// naming the library when it or an entry point is missing.
const GlLibrary& Gl();

}  // namespace dynav
