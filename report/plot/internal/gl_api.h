// The OSMesa and OpenGL entry points the geometry pass uses, reached through dlopen at the
// first picture instead of being linked. Linking libOSMesa maps it and its chain (libLLVM-15,
// libz3, libicu, libxml2 and more: 14 libraries) into every depbench process and relocates them
// at start: 47 MB of resident pages and 25 M instructions before a run that draws nothing
// (docs/performance.md, peak RSS). The headers still come from libosmesa6-dev, so every
// pointer has the exact type of the declaration it stands for.
#pragma once

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <string>

namespace depbench::report::plot_internal {

struct GlApi {
  decltype(&::OSMesaCreateContextExt) CreateContextExt = nullptr;
  decltype(&::OSMesaMakeCurrent) MakeCurrent = nullptr;
  decltype(&::OSMesaPixelStore) PixelStore = nullptr;
  decltype(&::glBlendFunc) BlendFunc = nullptr;
  decltype(&::glClear) Clear = nullptr;
  decltype(&::glClearColor) ClearColor = nullptr;
  decltype(&::glColorPointer) ColorPointer = nullptr;
  decltype(&::glDisable) Disable = nullptr;
  decltype(&::glDisableClientState) DisableClientState = nullptr;
  decltype(&::glDrawArrays) DrawArrays = nullptr;
  decltype(&::glEnable) Enable = nullptr;
  decltype(&::glEnableClientState) EnableClientState = nullptr;
  decltype(&::glFinish) Finish = nullptr;
  decltype(&::glGetError) GetError = nullptr;
  decltype(&::glLoadIdentity) LoadIdentity = nullptr;
  decltype(&::glMatrixMode) MatrixMode = nullptr;
  decltype(&::glOrtho) Ortho = nullptr;
  decltype(&::glScissor) Scissor = nullptr;
  decltype(&::glVertexPointer) VertexPointer = nullptr;
  decltype(&::glViewport) Viewport = nullptr;
};

/// The library's name or path: the environment variable DEPBENCH_OSMESA_LIBRARY when set and
/// not empty, else the compiled-in DEPBENCH_OSMESA_LIBRARY (CMake cache, "libOSMesa.so.8" on
/// Debian 12).
std::string OsMesaLibraryName();

/// Loads the library once per process (thread-safe; later calls return the first result) and
/// resolves every entry point. Null with one line in `error` naming the library and what to do
/// when it cannot be loaded or lacks a symbol. The library is never unloaded: a picture may be
/// drawn during exit, and LeakSanitizer needs its frames to apply scripts/lsan.supp.
const GlApi* LoadGlApi(std::string* error);

}  // namespace depbench::report::plot_internal
