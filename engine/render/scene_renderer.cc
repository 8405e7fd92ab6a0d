#include "engine/render/scene_renderer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/render/gl_context.h"
#include "engine/render/render_geometry.h"
#include "engine/render/text_overlay.h"
#include "robots/robot_model.h"
#include "terrains/terrain_mesh.h"

namespace unipoint {

Rgb8 attention_color(float w01) {
  // blue -> cyan -> yellow -> red, the cold-to-warm ramp of attention figures
  static constexpr float stops[4][3] = {{40, 60, 220}, {40, 200, 235}, {250, 225, 40}, {230, 35, 25}};
  const float t = std::clamp(std::isfinite(w01) ? w01 : 0.0f, 0.0f, 1.0f) * 3.0f;
  const int i = std::min(static_cast<int>(t), 2);
  const float f = t - static_cast<float>(i);
  Rgb8 c;
  for (int k = 0; k < 3; ++k) {
    c[static_cast<std::size_t>(k)] =
        static_cast<std::uint8_t>(std::lround(stops[i][k] + (stops[i + 1][k] - stops[i][k]) * f));
  }
  return c;
}

namespace {

// the sun: a directional light from above, behind-left of the track
const Eigen::Vector3d kLightDir_W = Eigen::Vector3d(-0.35, -0.45, 1.0).normalized();

struct LinkVisual {
  int body = -1;
  Eigen::Isometry3d X_BL = Eigen::Isometry3d::Identity();  // link frame in its body frame
  GLuint list = 0;
  Rgb8 rgba{};  // one colour per link, set before its list (the lists carry none)
};

}  // namespace

struct SceneRenderer::Impl {
  GlContext ctx;
  GLuint terrain_list = 0;
  GLuint grid_texture = 0;
  std::vector<LinkVisual> links;

  Impl(int w, int h) : ctx(w, h) {}
  const GlFunctions& gl() const { return ctx.gl(); }

  // Compiles flat geometry into a display list (with texture coordinates when textured).
  GLuint compile(const FlatGeometry& g, bool textured, bool colored) {
    const GlFunctions& f = gl();
    const GLuint list = f.GenLists(1);
    f.NewList(list, GL_COMPILE);
    f.EnableClientState(GL_VERTEX_ARRAY);
    f.EnableClientState(GL_NORMAL_ARRAY);
    if (colored) f.EnableClientState(GL_COLOR_ARRAY);
    f.VertexPointer(3, GL_FLOAT, 0, g.position.data());
    f.NormalPointer(GL_FLOAT, 0, g.normal.data());
    f.ColorPointer(4, GL_UNSIGNED_BYTE, 0, g.rgba.data());
    if (textured) {
      f.EnableClientState(GL_TEXTURE_COORD_ARRAY);
      f.TexCoordPointer(2, GL_FLOAT, 0, g.uv.data());
    }
    f.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(g.num_vertices()));
    f.DisableClientState(GL_TEXTURE_COORD_ARRAY);
    f.DisableClientState(GL_COLOR_ARRAY);
    f.DisableClientState(GL_NORMAL_ARRAY);
    f.DisableClientState(GL_VERTEX_ARRAY);
    f.EndList();
    return list;
  }

  void make_grid_texture() {
    const GlFunctions& f = gl();
    f.GenTextures(1, &grid_texture);
    f.BindTexture(GL_TEXTURE_2D, grid_texture);
    // mipmaps by 2x2 box filtering, so distant grid lines fade to grey instead of shimmering
    RgbImage level = unipoint::grid_texture(128);
    // tightly packed RGB rows: with GL's default 4-byte row alignment the 2 x 2 level (6-byte
    // rows) was read with 8-byte strides, 2 bytes past its buffer, and distant terrain showed
    // whatever the heap held there (a same-seed video differed under load)
    f.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (int l = 0;; ++l) {
      f.TexImage2D(GL_TEXTURE_2D, l, GL_RGB, level.width, level.height, 0, GL_RGB,
                   GL_UNSIGNED_BYTE, level.rgb.data());
      if (level.width == 1) break;
      RgbImage next(level.width / 2, level.height / 2);
      for (int y = 0; y < next.height; ++y) {
        for (int x = 0; x < next.width; ++x) {
          for (int k = 0; k < 3; ++k) {
            const int s = level.pixel(2 * x, 2 * y)[k] + level.pixel(2 * x + 1, 2 * y)[k] +
                          level.pixel(2 * x, 2 * y + 1)[k] + level.pixel(2 * x + 1, 2 * y + 1)[k];
            next.pixel(x, y)[k] = static_cast<std::uint8_t>((s + 2) / 4);
          }
        }
      }
      level = std::move(next);
    }
    f.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    f.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    f.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    f.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
    f.TexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  }

  void draw_sky() {
    const GlFunctions& f = gl();
    f.MatrixMode(GL_PROJECTION);
    f.LoadIdentity();
    f.MatrixMode(GL_MODELVIEW);
    f.LoadIdentity();
    f.Disable(GL_DEPTH_TEST);
    f.Begin(GL_TRIANGLES);
    // zenith blue at the top of the image, hazy near the horizon
    const float top[3] = {0.36f, 0.56f, 0.82f}, bottom[3] = {0.80f, 0.87f, 0.93f};
    f.Color3f(bottom[0], bottom[1], bottom[2]);
    f.Vertex3f(-1, -1, 0);
    f.Vertex3f(1, -1, 0);
    f.Color3f(top[0], top[1], top[2]);
    f.Vertex3f(1, 1, 0);
    f.Color3f(bottom[0], bottom[1], bottom[2]);
    f.Vertex3f(-1, -1, 0);
    f.Color3f(top[0], top[1], top[2]);
    f.Vertex3f(1, 1, 0);
    f.Vertex3f(-1, 1, 0);
    f.End();
    f.Enable(GL_DEPTH_TEST);
  }

  // Draws every link at its pose; with `shadow_rgba` set, all in that colour (the shadow pass).
  void draw_links(const SceneFrame& frame, const float* shadow_rgba) {
    const GlFunctions& f = gl();
    for (const LinkVisual& v : links) {
      if (v.body < 0 || static_cast<std::size_t>(v.body) >= frame.X_W_bodies.size()) continue;
      const Eigen::Isometry3d X_WL = frame.X_W_bodies[static_cast<std::size_t>(v.body)] * v.X_BL;
      f.PushMatrix();
      f.MultMatrixd(X_WL.matrix().data());
      if (shadow_rgba) f.Color4f(shadow_rgba[0], shadow_rgba[1], shadow_rgba[2], shadow_rgba[3]);
      else f.Color4ub(v.rgba[0], v.rgba[1], v.rgba[2], 255);
      f.CallList(v.list);
      f.PopMatrix();
    }
  }

  void draw_points(const PointSet& s) {
    if (s.p_W.empty()) return;
    const GlFunctions& f = gl();
    if (s.on_top) f.Disable(GL_DEPTH_TEST);
    f.PointSize(s.size_px);
    f.Begin(GL_POINTS);
    for (std::size_t i = 0; i < s.p_W.size(); ++i) {
      const Rgb8 c = i < s.rgb.size() ? s.rgb[i] : Rgb8{255, 255, 255};
      f.Color4ub(c[0], c[1], c[2], 255);
      f.Vertex3f(s.p_W[i].x(), s.p_W[i].y(), s.p_W[i].z());
    }
    f.End();
    if (s.on_top) f.Enable(GL_DEPTH_TEST);
  }

  void draw_arrow(const Arrow& a) {
    const GlFunctions& f = gl();
    Eigen::Vector3d d = a.to_W - a.from_W;
    d.z() = 0.0;
    const double len = d.norm();
    if (len < 1e-3) return;
    d /= len;
    const Eigen::Vector3d side(-d.y(), d.x(), 0.0);
    const double head = std::min(0.15, 0.5 * len), w = 0.025;
    const Eigen::Vector3d tip = a.from_W + d * len, neck = a.from_W + d * (len - head);
    f.Color4ub(a.rgb[0], a.rgb[1], a.rgb[2], 255);
    f.Begin(GL_TRIANGLES);
    auto v = [&](const Eigen::Vector3d& p) { f.Vertex3f(float(p.x()), float(p.y()), float(p.z())); };
    // shaft as a flat quad, head as a triangle
    v(a.from_W - side * w); v(neck - side * w); v(neck + side * w);
    v(a.from_W - side * w); v(neck + side * w); v(a.from_W + side * w);
    v(neck - side * 2.6 * w); v(tip); v(neck + side * 2.6 * w);
    f.End();
  }
};

SceneRenderer::SceneRenderer(int width, int height) : impl_(std::make_unique<Impl>(width, height)) {
  impl_->ctx.make_current();
  impl_->make_grid_texture();
}

SceneRenderer::~SceneRenderer() {
  if (!impl_) return;
  impl_->ctx.make_current();
  const GlFunctions& f = impl_->gl();
  if (impl_->terrain_list) f.DeleteLists(impl_->terrain_list, 1);
  for (const LinkVisual& v : impl_->links) f.DeleteLists(v.list, 1);
  if (impl_->grid_texture) f.DeleteTextures(1, &impl_->grid_texture);
}

int SceneRenderer::width() const { return impl_->ctx.width(); }
int SceneRenderer::height() const { return impl_->ctx.height(); }
std::string SceneRenderer::backend() const { return impl_->ctx.renderer_name(); }

void SceneRenderer::set_terrain(const TerrainMesh& mesh) {
  impl_->ctx.make_current();
  if (impl_->terrain_list) impl_->gl().DeleteLists(impl_->terrain_list, 1);
  impl_->terrain_list = impl_->compile(terrain_geometry(mesh), true, true);
}

void SceneRenderer::set_robot(const RobotModel& model) {
  impl_->ctx.make_current();
  for (const LinkVisual& v : impl_->links) impl_->gl().DeleteLists(v.list, 1);
  impl_->links.clear();
  for (const LinkInfo& link : model.links()) {
    // feet and hands dark, the rest light grey, so the limbs read against the terrain
    const bool dark = link.name.find("foot") != std::string::npos ||
                      link.name.find("hand") != std::string::npos ||
                      link.name.find("head") != std::string::npos;
    const std::uint8_t rgba[4] = {static_cast<std::uint8_t>(dark ? 60 : 215),
                                  static_cast<std::uint8_t>(dark ? 62 : 218),
                                  static_cast<std::uint8_t>(dark ? 70 : 224), 255};
    for (const Shape& s : link.visuals) {
      const FlatGeometry g = shape_geometry(s, rgba);
      if (g.num_vertices() == 0) continue;
      impl_->links.push_back({link.body, link.X_BL, impl_->compile(g, false, false),
                              Rgb8{rgba[0], rgba[1], rgba[2]}});
    }
  }
}

void SceneRenderer::render(const CameraPose& camera, const SceneFrame& frame, RgbImage* out) {
  Impl& m = *impl_;
  m.ctx.make_current();
  const GlFunctions& f = m.gl();
  const int w = m.ctx.width(), h = m.ctx.height();
  f.Viewport(0, 0, w, h);
  f.ClearColor(0.8f, 0.87f, 0.93f, 1.0f);
  f.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  f.Disable(GL_LIGHTING);
  f.Disable(GL_TEXTURE_2D);
  f.Disable(GL_CULL_FACE);
  f.ShadeModel(GL_SMOOTH);
  m.draw_sky();

  f.MatrixMode(GL_PROJECTION);
  f.LoadMatrixd(projection_matrix(camera, w, h).data());
  f.MatrixMode(GL_MODELVIEW);
  f.LoadMatrixd(view_matrix(camera).data());
  f.Enable(GL_DEPTH_TEST);
  f.DepthFunc(GL_LEQUAL);
  f.DepthMask(GL_TRUE);

  // the light is set with the view loaded, so its direction is in world coordinates
  const float light_pos[4] = {float(kLightDir_W.x()), float(kLightDir_W.y()), float(kLightDir_W.z()), 0.0f};
  const float diffuse[4] = {0.78f, 0.78f, 0.76f, 1.0f}, ambient[4] = {0.36f, 0.37f, 0.40f, 1.0f};
  const float black[4] = {0, 0, 0, 1};
  f.Lightfv(GL_LIGHT0, GL_POSITION, light_pos);
  f.Lightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
  f.Lightfv(GL_LIGHT0, GL_AMBIENT, black);
  f.Lightfv(GL_LIGHT0, GL_SPECULAR, black);
  f.LightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
  f.Materialfv(GL_FRONT_AND_BACK, GL_SPECULAR, black);
  f.Enable(GL_LIGHT0);
  f.Enable(GL_NORMALIZE);
  f.ColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);

  // terrain: lit, height-coloured, grid-textured; pushed back a little in depth so points and
  // shadows lying on it win the depth test
  if (m.terrain_list) {
    f.Enable(GL_LIGHTING);
    f.Enable(GL_COLOR_MATERIAL);
    f.Enable(GL_TEXTURE_2D);
    f.BindTexture(GL_TEXTURE_2D, m.grid_texture);
    f.Enable(GL_POLYGON_OFFSET_FILL);
    f.PolygonOffset(1.0f, 2.0f);
    f.CallList(m.terrain_list);
    f.Disable(GL_POLYGON_OFFSET_FILL);
    f.Disable(GL_TEXTURE_2D);
  }

  if (!frame.X_W_bodies.empty()) {
    if (frame.shadow_plane_z) {
      // the robot flattened along the light onto the plane, translucent black; depth writes on
      // and GL_LESS stop overlapping links from darkening the same pixel twice
      f.Disable(GL_LIGHTING);
      f.Disable(GL_COLOR_MATERIAL);
      f.Enable(GL_BLEND);
      f.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
      f.DepthFunc(GL_LESS);
      const double hz = *frame.shadow_plane_z + 0.004;
      const Eigen::Vector3d& L = kLightDir_W;
      Eigen::Matrix4d S = Eigen::Matrix4d::Identity();
      S(0, 2) = -L.x() / L.z();
      S(0, 3) = L.x() / L.z() * hz;
      S(1, 2) = -L.y() / L.z();
      S(1, 3) = L.y() / L.z() * hz;
      S(2, 2) = 0.0;
      S(2, 3) = hz;
      f.PushMatrix();
      f.MultMatrixd(S.data());
      const float shadow_rgba[4] = {0.0f, 0.0f, 0.0f, 0.35f};
      m.draw_links(frame, shadow_rgba);
      f.PopMatrix();
      f.Disable(GL_BLEND);
      f.DepthFunc(GL_LEQUAL);
    }
    f.Enable(GL_LIGHTING);
    f.Enable(GL_COLOR_MATERIAL);
    m.draw_links(frame, nullptr);
  }

  f.Disable(GL_LIGHTING);
  f.Disable(GL_COLOR_MATERIAL);
  for (const PointSet& s : frame.point_sets) m.draw_points(s);
  f.Disable(GL_DEPTH_TEST);
  for (const Arrow& a : frame.arrows) m.draw_arrow(a);
  f.Enable(GL_DEPTH_TEST);
  f.Finish();

  // RGBA buffer -> RGB image, then the text strip on the CPU
  out->width = w;
  out->height = h;
  out->rgb.resize(static_cast<std::size_t>(w) * h * 3);
  const std::uint8_t* src = m.ctx.rgba().data();
  std::uint8_t* dst = out->rgb.data();
  for (std::size_t i = 0, n = static_cast<std::size_t>(w) * h; i < n; ++i) {
    dst[3 * i] = src[4 * i];
    dst[3 * i + 1] = src[4 * i + 1];
    dst[3 * i + 2] = src[4 * i + 2];
  }
  if (!frame.text.empty()) draw_text_strip(out, frame.text, h >= 400 ? 2 : 1);
}

}  // namespace unipoint
