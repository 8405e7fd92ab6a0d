#include "engine/self_occlusion_scene.h"

#include <cmath>
#include <stdexcept>

namespace unipoint {
namespace {

// coarse tessellations: occlusion needs the silhouette to a few millimetres, not smoothness
constexpr int kSlices = 16;
constexpr int kStacks = 8;

struct MeshBuilder {
  TerrainMesh* mesh;
  Eigen::Isometry3d X_BS;  // shape frame in the body frame

  std::uint32_t vertex(const Eigen::Vector3d& p_S) {
    const Eigen::Vector3d p_B = X_BS * p_S;
    for (int a = 0; a < 3; ++a) mesh->vertices.push_back(static_cast<float>(p_B[a]));
    return static_cast<std::uint32_t>(mesh->num_vertices() - 1);
  }
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    // repeated or collinear vertices (sphere poles in mesh files) would fail validate_mesh
    const Eigen::Vector3f pa = mesh->vertex(a), pb = mesh->vertex(b), pc = mesh->vertex(c);
    if ((pb - pa).cross(pc - pa).norm() < 1e-10f) return;
    mesh->indices.insert(mesh->indices.end(), {a, b, c});
  }
};

void add_box(MeshBuilder& m, const Eigen::Vector3d& size) {
  std::uint32_t v[8];
  for (int i = 0; i < 8; ++i) {
    v[i] = m.vertex(0.5 * Eigen::Vector3d((i & 1) ? size.x() : -size.x(),
                                          (i & 2) ? size.y() : -size.y(),
                                          (i & 4) ? size.z() : -size.z()));
  }
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    m.triangle(v[f[0]], v[f[1]], v[f[2]]);
    m.triangle(v[f[0]], v[f[2]], v[f[3]]);
  }
}

void add_cylinder(MeshBuilder& m, double radius, double length) {
  // axis z, centred
  const std::uint32_t top = m.vertex({0, 0, 0.5 * length}), bottom = m.vertex({0, 0, -0.5 * length});
  std::uint32_t up[kSlices], down[kSlices];
  for (int i = 0; i < kSlices; ++i) {
    const double a = 2 * M_PI * i / kSlices;
    up[i] = m.vertex({radius * std::cos(a), radius * std::sin(a), 0.5 * length});
    down[i] = m.vertex({radius * std::cos(a), radius * std::sin(a), -0.5 * length});
  }
  for (int i = 0; i < kSlices; ++i) {
    const int j = (i + 1) % kSlices;
    m.triangle(top, up[i], up[j]);
    m.triangle(bottom, down[j], down[i]);
    m.triangle(down[i], down[j], up[j]);
    m.triangle(down[i], up[j], up[i]);
  }
}

void add_sphere(MeshBuilder& m, double radius) {
  std::vector<std::uint32_t> ring_prev;
  const std::uint32_t south = m.vertex({0, 0, -radius});
  for (int s = 1; s <= kStacks; ++s) {
    std::vector<std::uint32_t> ring;
    if (s < kStacks) {
      const double el = -M_PI / 2 + M_PI * s / kStacks;
      for (int i = 0; i < kSlices; ++i) {
        const double a = 2 * M_PI * i / kSlices;
        ring.push_back(m.vertex(radius * Eigen::Vector3d(std::cos(el) * std::cos(a),
                                                         std::cos(el) * std::sin(a), std::sin(el))));
      }
    } else {
      ring.assign(kSlices, m.vertex({0, 0, radius}));
    }
    for (int i = 0; i < kSlices; ++i) {
      const int j = (i + 1) % kSlices;
      if (s == 1) {
        m.triangle(south, ring[j], ring[i]);
      } else {
        m.triangle(ring_prev[i], ring_prev[j], ring[j]);
        m.triangle(ring_prev[i], ring[j], ring[i]);
      }
    }
    ring_prev = std::move(ring);
  }
}

void add_shape(const Shape& shape, const Eigen::Isometry3d& X_BL, TerrainMesh* mesh) {
  MeshBuilder m{mesh, X_BL * shape.X_LS};
  switch (shape.kind) {
    case Shape::Kind::kBox: add_box(m, shape.box_size); break;
    case Shape::Kind::kSphere: add_sphere(m, shape.radius); break;
    case Shape::Kind::kCylinder: add_cylinder(m, shape.radius, shape.length); break;
    case Shape::Kind::kMesh: {
      if (!shape.mesh) break;
      const auto first = static_cast<std::uint32_t>(mesh->num_vertices());
      for (const Eigen::Vector3d& v : shape.mesh->vertices) m.vertex(v.cwiseProduct(shape.mesh_scale));
      for (const Eigen::Vector3i& t : shape.mesh->triangles) {
        m.triangle(first + static_cast<std::uint32_t>(t.x()), first + static_cast<std::uint32_t>(t.y()),
                   first + static_cast<std::uint32_t>(t.z()));
      }
      break;
    }
  }
}

}  // namespace

TerrainMesh body_visual_mesh(const RobotModel& model, int body) {
  TerrainMesh mesh;
  for (const LinkInfo& link : model.links()) {
    if (link.body != body) continue;
    for (const Shape& s : link.visuals) add_shape(s, link.X_BL, &mesh);
  }
  mesh.surface.assign(mesh.num_triangles(), SurfaceKind::kObstacle);
  return mesh;
}

SelfOcclusionScene::SelfOcclusionScene(std::shared_ptr<const RobotModel> model,
                                       std::vector<int> view_excluded_body)
    : model_(std::move(model)) {
  if (!model_) throw std::invalid_argument("SelfOcclusionScene: no robot model");
  const int nb = static_cast<int>(model_->bodies().size());
  for (int b : view_excluded_body) {
    if (b < -1 || b >= nb) {
      throw std::invalid_argument("SelfOcclusionScene: no body " + std::to_string(b) + " to leave out");
    }
    views_.push_back(View{b, nullptr, {}, {}});
  }
  if (views_.empty()) throw std::invalid_argument("SelfOcclusionScene: no views");
}

void SelfOcclusionScene::build(const std::shared_ptr<EmbreeDevice>& device) {
  const std::size_t nb = model_->bodies().size();
  body_scenes_.assign(nb, nullptr);
  robot_triangles_ = 0;
  for (std::size_t b = 0; b < nb; ++b) {
    const TerrainMesh mesh = body_visual_mesh(*model_, static_cast<int>(b));
    if (mesh.num_triangles() == 0) continue;
    robot_triangles_ += mesh.num_triangles();
    body_scenes_[b] = std::make_shared<const EmbreeScene>(
        device, mesh, model_->source() + ": visual geometry of body '" + model_->bodies()[b].name + "'");
  }
  device_ = device;
  for (View& v : views_) v.scene.reset();
}

void SelfOcclusionScene::set_terrain(std::shared_ptr<const EmbreeScene> terrain) {
  if (!terrain) throw std::invalid_argument("SelfOcclusionScene::set_terrain: no terrain scene");
  // instances must live on the device of the scene they are part of
  if (terrain->device() != device_) build(terrain->device());
  for (View& v : views_) {
    v.stale = true;
    if (v.scene) {
      v.scene->set_scene(kTerrainInstance, terrain);
      continue;
    }
    v.scene = std::make_unique<EmbreeInstanceScene>(device_);
    v.instance_body.assign(1, -1);
    v.scene->add(terrain);
    v.body_instance.assign(body_scenes_.size(), std::nullopt);
    for (std::size_t b = 0; b < body_scenes_.size(); ++b) {
      if (!body_scenes_[b] || static_cast<int>(b) == v.excluded_body) continue;
      v.body_instance[b] = v.scene->add(body_scenes_[b]);
      v.instance_body.push_back(static_cast<int>(b));
    }
  }
  updated_ = false;
}

void SelfOcclusionScene::update(const std::vector<Eigen::Isometry3d>& X_W_bodies) {
  if (!views_.front().scene) throw std::logic_error("SelfOcclusionScene::update before set_terrain");
  if (X_W_bodies.size() != body_scenes_.size()) {
    throw std::invalid_argument("SelfOcclusionScene::update: " + std::to_string(X_W_bodies.size()) +
                                " body poses for " + std::to_string(body_scenes_.size()) + " bodies");
  }
  X_W_bodies_ = X_W_bodies;
  for (View& v : views_) v.stale = true;
  updated_ = true;
}

const RayScene& SelfOcclusionScene::scene(std::size_t view) {
  if (!updated_) throw std::logic_error("SelfOcclusionScene::scene before set_terrain and update");
  View& v = views_.at(view);
  if (v.stale) {
    for (std::size_t b = 0; b < X_W_bodies_.size(); ++b) {
      if (v.body_instance[b]) v.scene->set_pose(*v.body_instance[b], X_W_bodies_[b].cast<float>());
    }
    v.scene->commit();
    v.stale = false;
  }
  return *v.scene;
}

int SelfOcclusionScene::body_of(std::size_t view, const RayHit& hit) const {
  const View& v = views_.at(view);
  if (!on_robot(hit) || hit.instance >= v.instance_body.size()) return -1;
  return v.instance_body[hit.instance];
}

}  // namespace unipoint
