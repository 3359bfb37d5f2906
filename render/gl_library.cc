#include "gl_library.h"

#include <dlfcn.h>

#include <cstdlib>
#include <mutex>
#include <string>

#include "dynav/render.h"

namespace dynav {
namespace {

constexpr const char* kDefaultLibrary = "libOSMesa.so.8";

template <typename Function>
void Resolve(void* handle, const std::string& library, const char* name, Function* out) {
  void* symbol = dlsym(handle, name);
  if (symbol == nullptr)
    throw RenderError("the OSMesa library " + library + " has no entry point " + name);
  *out = reinterpret_cast<Function>(symbol);
}

GlLibrary Load() {
  const char* chosen = std::getenv("DYNAV_OSMESA_LIBRARY");
  const std::string library = chosen != nullptr && *chosen != '\0' ? chosen : kDefaultLibrary;
  void* handle = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    throw RenderError("cannot load the OSMesa library " + library + " (" + (why ? why : "unknown reason") +
                      "); install libosmesa6 for off-screen rendering");
  }
  GlLibrary gl;
  Resolve(handle, library, "OSMesaCreateContextAttribs", &gl.OSMesaCreateContextAttribs);
  Resolve(handle, library, "OSMesaMakeCurrent", &gl.OSMesaMakeCurrent);
  Resolve(handle, library, "OSMesaGetCurrentContext", &gl.OSMesaGetCurrentContext);
  Resolve(handle, library, "OSMesaDestroyContext", &gl.OSMesaDestroyContext);
  Resolve(handle, library, "glBegin", &gl.Begin);
  Resolve(handle, library, "glEnd", &gl.End);
  Resolve(handle, library, "glVertex2d", &gl.Vertex2d);
  Resolve(handle, library, "glColor4ub", &gl.Color4ub);
  Resolve(handle, library, "glLineWidth", &gl.LineWidth);
  Resolve(handle, library, "glLineStipple", &gl.LineStipple);
  Resolve(handle, library, "glEnable", &gl.Enable);
  Resolve(handle, library, "glDisable", &gl.Disable);
  Resolve(handle, library, "glBlendFuncSeparate", &gl.BlendFuncSeparate);
  Resolve(handle, library, "glMatrixMode", &gl.MatrixMode);
  Resolve(handle, library, "glLoadIdentity", &gl.LoadIdentity);
  Resolve(handle, library, "glOrtho", &gl.Ortho);
  Resolve(handle, library, "glViewport", &gl.Viewport);
  Resolve(handle, library, "glScissor", &gl.Scissor);
  Resolve(handle, library, "glShadeModel", &gl.ShadeModel);
  Resolve(handle, library, "glClearColor", &gl.ClearColor);
  Resolve(handle, library, "glClear", &gl.Clear);
  Resolve(handle, library, "glFinish", &gl.Finish);
  return gl;  // the handle stays open for the life of the process
}

}  // namespace

const GlLibrary& Gl() {
  // A failed load is retried by the next caller (call_once rethrows).
  static std::once_flag once;
  static GlLibrary library;
  std::call_once(once, [] { library = Load(); });
  return library;
}

}  // namespace dynav
