#include "engine/render/gl_context.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <mutex>
#include <stdexcept>
#include <string>

namespace unipoint {
namespace {

// libOSMesa and the GL entry points, loaded once per process and never unloaded: llvmpipe keeps
// worker threads alive, and unloading under them would crash at exit.
struct OsMesaLibrary {
  decltype(&::OSMesaCreateContextExt) create = nullptr;
  decltype(&::OSMesaDestroyContext) destroy = nullptr;
  decltype(&::OSMesaMakeCurrent) make_current = nullptr;
  decltype(&::OSMesaPixelStore) pixel_store = nullptr;
  decltype(&::OSMesaGetProcAddress) get_proc = nullptr;
  GlFunctions gl;
  std::string error;  // non-empty when loading failed
};

const OsMesaLibrary& library() {
  static const OsMesaLibrary lib = [] {
    OsMesaLibrary l;
    void* handle = nullptr;
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"}) {
      handle = dlopen(name, RTLD_NOW | RTLD_LOCAL);
      if (handle) break;
    }
    if (!handle) {
      l.error = "cannot load libOSMesa.so.8 (Mesa's off-screen OpenGL): " +
                std::string(dlerror()) +
                "; install the Debian package libosmesa6 (scripts/install-deps.sh)";
      return l;
    }
    auto sym = [&](const char* name) {
      void* p = dlsym(handle, name);
      if (!p && l.error.empty()) l.error = std::string("libOSMesa has no symbol ") + name;
      return p;
    };
    l.create = reinterpret_cast<decltype(l.create)>(sym("OSMesaCreateContextExt"));
    l.destroy = reinterpret_cast<decltype(l.destroy)>(sym("OSMesaDestroyContext"));
    l.make_current = reinterpret_cast<decltype(l.make_current)>(sym("OSMesaMakeCurrent"));
    l.pixel_store = reinterpret_cast<decltype(l.pixel_store)>(sym("OSMesaPixelStore"));
    l.get_proc = reinterpret_cast<decltype(l.get_proc)>(sym("OSMesaGetProcAddress"));
    if (!l.error.empty()) return l;
    // every GL function through OSMesa's own lookup (it resolves the whole GL API)
#define UNIPOINT_GL_LOAD(name)                                                        \
  l.gl.name = reinterpret_cast<decltype(l.gl.name)>(l.get_proc("gl" #name));           \
  if (!l.gl.name && l.error.empty()) l.error = "libOSMesa does not provide gl" #name;
    UNIPOINT_GL_FUNCTIONS(UNIPOINT_GL_LOAD)
#undef UNIPOINT_GL_LOAD
    return l;
  }();
  return lib;
}

}  // namespace

GlContext::GlContext(int width, int height) : width_(width), height_(height) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192) {
    throw std::runtime_error("render: image size " + std::to_string(width) + "x" +
                             std::to_string(height) + " out of range (16..8192 per side)");
  }
  const OsMesaLibrary& lib = library();
  if (!lib.error.empty()) throw std::runtime_error("render: " + lib.error);
  buffer_.assign(static_cast<std::size_t>(width) * height * 4, 0);
  // RGBA, 24-bit depth, no stencil or accumulation buffer
  context_ = lib.create(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!context_) {
    throw std::runtime_error("render: OSMesaCreateContextExt failed (Mesa without its software "
                             "rasterizer? check libosmesa6 and libgl1-mesa-dri)");
  }
  gl_ = &lib.gl;
  make_current();
}

GlContext::~GlContext() {
  if (context_) library().destroy(static_cast<OSMesaContext>(context_));
}

void GlContext::make_current() {
  const OsMesaLibrary& lib = library();
  if (!lib.make_current(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE,
                        width_, height_)) {
    throw std::runtime_error("render: OSMesaMakeCurrent failed for " + std::to_string(width_) +
                             "x" + std::to_string(height_));
  }
  // row 0 of the buffer is the top of the image, as image files and video frames expect
  lib.pixel_store(OSMESA_Y_UP, 0);
}

std::string GlContext::renderer_name() {
  make_current();
  const auto* version = reinterpret_cast<const char*>(gl_->GetString(GL_VERSION));
  const auto* renderer = reinterpret_cast<const char*>(gl_->GetString(GL_RENDERER));
  return std::string(version ? version : "?") + " / " + (renderer ? renderer : "?");
}

}  // namespace unipoint
