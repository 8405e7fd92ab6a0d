#pragma once
// The one door to OpenGL: an off-screen OSMesa (Mesa llvmpipe, no X server, no GPU) context with
// its RGBA buffer, and a table of the legacy GL 1.x functions the renderer uses. OSMesa is loaded
// at run time (dlopen), so the `unipoint` executable starts and every other command works on a
// machine without it; only rendering then fails, with a message saying what to install.

#include <GL/gl.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace unipoint {

// X-macro of every GL function the renderer calls; the table's members drop the "gl" prefix.
#define UNIPOINT_GL_FUNCTIONS(X)                                                                 \
  X(BindTexture) X(Begin) X(BlendFunc) X(CallList) X(Clear) X(ClearColor) X(Color3f)           \
  X(Color4f) X(Color4ub) X(ColorMaterial) X(CullFace) X(DeleteLists) X(DeleteTextures)         \
  X(DepthFunc) X(DepthMask) X(Disable) X(Enable) X(End) X(EndList) X(Finish) X(GenLists)       \
  X(GenTextures) X(GetError) X(GetString) X(Hint) X(LightModelfv) X(Lightfv) X(LineWidth) X(LoadIdentity)    \
  X(LoadMatrixd) X(Materialfv) X(Materialf) X(MatrixMode) X(MultMatrixd) X(NewList)            \
  X(Normal3f) X(PixelStorei) X(PointSize) X(PolygonOffset) X(PopMatrix) X(PushMatrix) X(ShadeModel)           \
  X(TexCoord2f) X(TexEnvi) X(TexImage2D) X(TexParameteri) X(Vertex3f) X(Viewport)              \
  X(VertexPointer) X(NormalPointer) X(ColorPointer) X(TexCoordPointer) X(EnableClientState)    \
  X(DisableClientState) X(DrawArrays)

struct GlFunctions {
#define UNIPOINT_GL_MEMBER(name) decltype(&::gl##name) name = nullptr;
  UNIPOINT_GL_FUNCTIONS(UNIPOINT_GL_MEMBER)
#undef UNIPOINT_GL_MEMBER
};

// An OSMesa context rendering into its own width x height RGBA8 buffer, row 0 at the top.
// One per renderer; not thread-safe, and current only on the thread that called make_current().
class GlContext {
 public:
  // Throws std::runtime_error when libOSMesa cannot be loaded or a context cannot be made,
  // naming the library and the Debian package (libosmesa6) that provides it.
  GlContext(int width, int height);
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Binds the context and its buffer to the calling thread (call before any GL function).
  void make_current();
  const GlFunctions& gl() const { return *gl_; }
  int width() const { return width_; }
  int height() const { return height_; }
  // The colour buffer after glFinish: width x height x 4 bytes (RGBA), row 0 at the top.
  const std::vector<std::uint8_t>& rgba() const { return buffer_; }
  // "Mesa 22.3.6 / llvmpipe (LLVM 15.0.6, 256 bits)" or similar.
  std::string renderer_name();

 private:
  int width_, height_;
  std::vector<std::uint8_t> buffer_;
  void* context_ = nullptr;  // OSMesaContext
  const GlFunctions* gl_ = nullptr;
};

}  // namespace unipoint
