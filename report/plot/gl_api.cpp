// dlopen of libOSMesa at the first picture (report/plot/internal/gl_api.h says why).
#include "report/plot/internal/gl_api.h"

#include <dlfcn.h>

#include <cstdlib>

namespace depbench::report::plot_internal {
namespace {

struct Loaded {
  GlApi api;
  bool ok = false;
  std::string error;
};

// dlsym of `name` into `*fn`; false (and `*missing` = name) when the library lacks it.
template <typename Fn>
bool Resolve(void* handle, const char* name, Fn* fn, const char** missing) {
  *fn = reinterpret_cast<Fn>(dlsym(handle, name));
  if (*fn == nullptr) *missing = name;
  return *fn != nullptr;
}

Loaded Load() {
  Loaded out;
  const std::string name = OsMesaLibraryName();
  // RTLD_NOW: a missing symbol in the chain fails here with a message, not at the first draw.
  // RTLD_LOCAL: LLVM's and Mesa's symbols stay out of the global scope, so they cannot
  // interpose on anything loaded later.
  void* handle = dlopen(name.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* why = dlerror();
    out.error = "plot: cannot load " + name + " (" + (why ? why : "unknown dlopen error") +
                "); pictures need Mesa's off-screen OpenGL: install Debian's libosmesa6, set "
                "DEPBENCH_OSMESA_LIBRARY to its file, or pass --no-png to run/suite";
    return out;
  }
  GlApi& a = out.api;
  const char* missing = nullptr;
  const bool all = Resolve(handle, "OSMesaCreateContextExt", &a.CreateContextExt, &missing) &&
                   Resolve(handle, "OSMesaMakeCurrent", &a.MakeCurrent, &missing) &&
                   Resolve(handle, "OSMesaPixelStore", &a.PixelStore, &missing) &&
                   Resolve(handle, "glBlendFunc", &a.BlendFunc, &missing) &&
                   Resolve(handle, "glClear", &a.Clear, &missing) &&
                   Resolve(handle, "glClearColor", &a.ClearColor, &missing) &&
                   Resolve(handle, "glColorPointer", &a.ColorPointer, &missing) &&
                   Resolve(handle, "glDisable", &a.Disable, &missing) &&
                   Resolve(handle, "glDisableClientState", &a.DisableClientState, &missing) &&
                   Resolve(handle, "glDrawArrays", &a.DrawArrays, &missing) &&
                   Resolve(handle, "glEnable", &a.Enable, &missing) &&
                   Resolve(handle, "glEnableClientState", &a.EnableClientState, &missing) &&
                   Resolve(handle, "glFinish", &a.Finish, &missing) &&
                   Resolve(handle, "glGetError", &a.GetError, &missing) &&
                   Resolve(handle, "glLoadIdentity", &a.LoadIdentity, &missing) &&
                   Resolve(handle, "glMatrixMode", &a.MatrixMode, &missing) &&
                   Resolve(handle, "glOrtho", &a.Ortho, &missing) &&
                   Resolve(handle, "glScissor", &a.Scissor, &missing) &&
                   Resolve(handle, "glVertexPointer", &a.VertexPointer, &missing) &&
                   Resolve(handle, "glViewport", &a.Viewport, &missing);
  if (!all) {
    // Kept open: closing a half-initialised Mesa is not worth a code path; the process is
    // about to report the error anyway.
    out.error = "plot: " + name + " has no symbol " + missing +
                " (not Mesa's OSMesa); install Debian's libosmesa6, set DEPBENCH_OSMESA_LIBRARY "
                "to its file, or pass --no-png to run/suite";
    return out;
  }
  out.ok = true;
  return out;
}

}  // namespace

std::string OsMesaLibraryName() {
  const char* env = std::getenv("DEPBENCH_OSMESA_LIBRARY");
  if (env != nullptr && *env != '\0') return env;
  return DEPBENCH_OSMESA_LIBRARY;
}

const GlApi* LoadGlApi(std::string* error) {
  // Initialised once and thread-safe (a function-local static); never deleted, like the GL
  // context in canvas.cpp, because a picture may be drawn while the process exits.
  static const Loaded* loaded = new Loaded(Load());
  if (!loaded->ok) {
    *error = loaded->error;
    return nullptr;
  }
  return &loaded->api;
}

}  // namespace depbench::report::plot_internal
