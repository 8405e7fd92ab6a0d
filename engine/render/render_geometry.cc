#include "engine/render/render_geometry.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

#include "robots/robot_model.h"
#include "terrains/terrain_mesh.h"

namespace unipoint {
namespace {

void push_triangle(FlatGeometry* g, const Eigen::Vector3f v[3], const std::uint8_t rgba[3][4]) {
  Eigen::Vector3f n = (v[1] - v[0]).cross(v[2] - v[0]);
  const float len = n.norm();
  if (!(len > 0.0f)) return;  // degenerate: nothing to draw
  n /= len;
  // grid coordinates from the two axes across the face's dominant one
  const Eigen::Vector3f a = n.cwiseAbs();
  int u_axis = 0, v_axis = 1;
  if (a.x() >= a.y() && a.x() >= a.z()) u_axis = 1, v_axis = 2;
  else if (a.y() >= a.z()) u_axis = 0, v_axis = 2;
  for (int k = 0; k < 3; ++k) {
    for (int d = 0; d < 3; ++d) {
      g->position.push_back(v[k][d]);
      g->normal.push_back(n[d]);
    }
    g->uv.push_back(v[k][u_axis]);
    g->uv.push_back(v[k][v_axis]);
    g->rgba.insert(g->rgba.end(), rgba[k], rgba[k] + 4);
  }
}

void height_color(float t, std::uint8_t* out) {
  // slate blue (low) -> pale green -> sand (high)
  const float lo[3] = {118, 138, 166}, mid[3] = {156, 184, 142}, hi[3] = {236, 204, 132};
  t = std::clamp(t, 0.0f, 1.0f);
  for (int k = 0; k < 3; ++k) {
    const float c = t < 0.5f ? lo[k] + (mid[k] - lo[k]) * (t / 0.5f)
                             : mid[k] + (hi[k] - mid[k]) * ((t - 0.5f) / 0.5f);
    out[k] = static_cast<std::uint8_t>(std::lround(c));
  }
  out[3] = 255;
}

}  // namespace

FlatGeometry terrain_geometry(const TerrainMesh& mesh) {
  FlatGeometry g;
  const std::size_t nt = mesh.num_triangles();
  g.position.reserve(nt * 9);
  g.normal.reserve(nt * 9);
  g.uv.reserve(nt * 6);
  g.rgba.reserve(nt * 12);
  // the colour ramp spans the heights of everything but pit floors (they would stretch it)
  float z_lo = 0.0f, z_hi = 0.0f;
  bool any = false;
  for (std::size_t t = 0; t < nt; ++t) {
    if (mesh.surface.size() == nt && mesh.surface[t] == SurfaceKind::kPitFloor) continue;
    for (int k = 0; k < 3; ++k) {
      const float z = mesh.vertices[3 * mesh.indices[3 * t + k] + 2];
      z_lo = any ? std::min(z_lo, z) : z;
      z_hi = any ? std::max(z_hi, z) : z;
      any = true;
    }
  }
  const float span = std::max(z_hi - z_lo, 0.2f);
  for (std::size_t t = 0; t < nt; ++t) {
    Eigen::Vector3f v[3];
    std::uint8_t rgba[3][4];
    const bool pit = mesh.surface.size() == nt && mesh.surface[t] == SurfaceKind::kPitFloor;
    for (int k = 0; k < 3; ++k) {
      v[k] = mesh.vertex(mesh.indices[3 * t + k]);
      if (pit) {
        rgba[k][0] = 120, rgba[k][1] = 58, rgba[k][2] = 48, rgba[k][3] = 255;
      } else {
        height_color((v[k].z() - z_lo) / span, rgba[k]);
      }
    }
    push_triangle(&g, v, rgba);
  }
  return g;
}

FlatGeometry shape_geometry(const Shape& shape, const std::uint8_t rgba_in[4]) {
  FlatGeometry g;
  std::uint8_t rgba[3][4];
  for (auto& c : rgba) std::copy(rgba_in, rgba_in + 4, c);
  const Eigen::Isometry3f X = shape.X_LS.cast<float>();
  auto tri = [&](const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c) {
    const Eigen::Vector3f v[3] = {X * a, X * b, X * c};
    push_triangle(&g, v, rgba);
  };
  switch (shape.kind) {
    case Shape::Kind::kMesh: {
      if (!shape.mesh) break;
      const Eigen::Vector3f s = shape.mesh_scale.cast<float>();
      for (const Eigen::Vector3i& t : shape.mesh->triangles) {
        tri(shape.mesh->vertices[t[0]].cast<float>().cwiseProduct(s),
            shape.mesh->vertices[t[1]].cast<float>().cwiseProduct(s),
            shape.mesh->vertices[t[2]].cast<float>().cwiseProduct(s));
      }
      break;
    }
    case Shape::Kind::kBox: {
      const Eigen::Vector3f h = 0.5f * shape.box_size.cast<float>();
      // each face as two counter-clockwise triangles seen from outside
      for (int axis = 0; axis < 3; ++axis) {
        for (int sign = -1; sign <= 1; sign += 2) {
          const int u = (axis + 1) % 3, w = (axis + 2) % 3;
          Eigen::Vector3f c[4];
          const float su[4] = {-1, 1, 1, -1}, sw[4] = {-1, -1, 1, 1};
          for (int k = 0; k < 4; ++k) {
            c[k][axis] = sign * h[axis];
            c[k][u] = su[k] * h[u];
            c[k][w] = sw[k] * h[w] * sign;
          }
          tri(c[0], c[1], c[2]);
          tri(c[0], c[2], c[3]);
        }
      }
      break;
    }
    case Shape::Kind::kCylinder:
    case Shape::Kind::kSphere: {
      // a coarse tessellation: 16 segments around, 8 bands for spheres
      const int seg = 16, bands = shape.kind == Shape::Kind::kSphere ? 8 : 1;
      const float r = static_cast<float>(shape.radius), hl = 0.5f * static_cast<float>(shape.length);
      auto point = [&](int i, int j) -> Eigen::Vector3f {
        const float phi = 2.0f * static_cast<float>(M_PI) * static_cast<float>(i) / seg;
        if (shape.kind == Shape::Kind::kCylinder) {
          return {r * std::cos(phi), r * std::sin(phi), j == 0 ? -hl : hl};
        }
        const float th = static_cast<float>(M_PI) * (static_cast<float>(j) / bands - 0.5f);
        return {r * std::cos(th) * std::cos(phi), r * std::cos(th) * std::sin(phi), r * std::sin(th)};
      };
      for (int j = 0; j < bands; ++j) {
        for (int i = 0; i < seg; ++i) {
          const Eigen::Vector3f a = point(i, j), b = point(i + 1, j), c = point(i + 1, j + 1),
                                d = point(i, j + 1);
          if ((a - b).norm() > 1e-7f) tri(a, b, c);
          if ((c - d).norm() > 1e-7f) tri(a, c, d);
        }
      }
      if (shape.kind == Shape::Kind::kCylinder) {
        for (int i = 0; i < seg; ++i) {
          tri({0, 0, hl}, point(i, 1), point(i + 1, 1));
          tri({0, 0, -hl}, point(i + 1, 0), point(i, 0));
        }
      }
      break;
    }
  }
  return g;
}

RgbImage grid_texture(int size) {
  RgbImage img(size, size);
  const int major = std::max(1, size / 64), minor = std::max(1, size / 128);
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      std::uint8_t v = 235;
      auto near_line = [&](int c, int period, int half_width) {
        const int m = c % period;
        return m < half_width || m >= period - half_width;
      };
      if (near_line(x, size / 4, minor) || near_line(y, size / 4, minor)) v = 200;
      if (near_line(x, size, major) || near_line(y, size, major)) v = 95;
      std::uint8_t* p = img.pixel(x, y);
      p[0] = p[1] = p[2] = v;
    }
  }
  return img;
}

}  // namespace unipoint
