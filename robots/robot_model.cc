#include "robots/robot_model.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace unipoint {
namespace fs = std::filesystem;

namespace {

// urdfdom reports through console_bridge's global handler: capture its messages for the error
// we throw (and keep them off the terminal). The handler is global, hence the mutex.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) messages.push_back(text);
  }
  std::vector<std::string> messages;
};
std::mutex g_urdfdom_mutex;

Eigen::Isometry3d to_eigen(const urdf::Pose& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return X;
}

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

// The inertia of a point mass m at offset d from the reference point: m (|d|^2 1 - d d^T).
Eigen::Matrix3d parallel_axis(double m, const Eigen::Vector3d& d) {
  return m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

}  // namespace

std::string inertia_problem(const Eigen::Matrix3d& I) {
  if (!I.allFinite()) return "has non-finite entries";
  const double scale = std::max(I.cwiseAbs().maxCoeff(), 1e-300);
  if ((I - I.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) return "is not symmetric";
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(I);
  const Eigen::Vector3d e = es.eigenvalues();  // ascending
  std::ostringstream msg;
  msg << "(principal moments " << e[0] << ", " << e[1] << ", " << e[2] << ")";
  if (e[0] <= 0) return "is not positive definite " + msg.str();
  // a rigid body's principal moments obey I1 + I2 >= I3 (with rounding slack)
  if (e[0] + e[1] < e[2] * (1 - 1e-6)) return "violates the triangle inequality " + msg.str();
  return "";
}

int RobotModel::find_link(std::string_view name) const {
  for (size_t i = 0; i < links_.size(); ++i)
    if (links_[i].name == name) return static_cast<int>(i);
  return -1;
}

int RobotModel::find_joint(std::string_view name) const {
  for (size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i].name == name) return static_cast<int>(i);
  return -1;
}

int RobotModel::dof_of(std::string_view joint_name, std::string_view what) const {
  const int j = find_joint(joint_name);
  if (j < 0)
    throw std::runtime_error(std::string(what) + ": joint '" + std::string(joint_name) +
                             "' is not in " + source_);
  if (joints_[j].dof < 0)
    throw std::runtime_error(std::string(what) + ": joint '" + std::string(joint_name) +
                             "' of " + source_ + " is fixed, expected a moving joint");
  return joints_[j].dof;
}

RobotModel RobotModel::load_urdf_file(const fs::path& path, const std::vector<fs::path>& search_path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("URDF file " + path.string() + ": cannot be opened");
  std::ostringstream text;
  text << in.rdbuf();
  std::vector<fs::path> search = search_path;
  const fs::path dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  search.push_back(dir);
  search.push_back(dir.parent_path().empty() ? fs::path("..") : dir.parent_path());
  return parse_urdf(text.str(), path.string(), dir, search);
}

RobotModel RobotModel::parse_urdf(std::string_view xml, const std::string& source_name,
                                  const fs::path& urdf_dir, const std::vector<fs::path>& search_path) {
  const std::string where = source_name + ": ";
  // urdfdom only says "Error document empty." or tinyxml's text for a non-XML file: say it plainly
  const auto first = xml.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos || xml[first] != '<')
    throw std::runtime_error(where + "not an XML document (expected a <robot> element)");

  urdf::ModelInterfaceSharedPtr urdf;
  std::vector<std::string> messages;
  {
    std::lock_guard<std::mutex> lock(g_urdfdom_mutex);
    CapturingHandler handler;
    console_bridge::useOutputHandler(&handler);
    try {
      urdf = urdf::parseURDF(std::string(xml));
    } catch (const std::exception& e) {
      handler.messages.push_back(e.what());
    }
    console_bridge::restorePreviousOutputHandler();
    messages = handler.messages;
  }
  if (!urdf) {
    std::string why;
    for (const std::string& m : messages) why += (why.empty() ? "" : "; ") + m;
    throw std::runtime_error(where + "invalid URDF: " + (why.empty() ? "urdfdom rejected it" : why));
  }

  RobotModel model;
  model.name_ = urdf->getName();
  model.source_ = source_name;
  const urdf::LinkConstSharedPtr root = urdf->getRoot();
  if (!root) throw std::runtime_error(where + "invalid URDF: no root link");

  // shapes of one link; meshes are loaded once per file
  std::map<fs::path, std::shared_ptr<const TriangleMesh>> mesh_cache;
  auto shape_of = [&](const urdf::GeometrySharedPtr& g, const urdf::Pose& origin,
                      const std::string& element) -> Shape {
    Shape s;
    s.X_LS = to_eigen(origin);
    if (!g) throw std::runtime_error(where + element + ": no <geometry>");
    switch (g->type) {
      case urdf::Geometry::BOX: {
        const auto& b = static_cast<const urdf::Box&>(*g);
        s.kind = Shape::Kind::kBox;
        s.box_size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
        if (!(s.box_size.minCoeff() > 0))
          throw std::runtime_error(where + element + ": <box size> must be positive");
        break;
      }
      case urdf::Geometry::SPHERE:
        s.kind = Shape::Kind::kSphere;
        s.radius = static_cast<const urdf::Sphere&>(*g).radius;
        if (!(s.radius > 0))
          throw std::runtime_error(where + element + ": <sphere radius> must be positive");
        break;
      case urdf::Geometry::CYLINDER: {
        const auto& c = static_cast<const urdf::Cylinder&>(*g);
        s.kind = Shape::Kind::kCylinder;
        s.radius = c.radius;
        s.length = c.length;
        if (!(s.radius > 0 && s.length > 0))
          throw std::runtime_error(where + element +
                                   ": <cylinder radius/length> must be positive");
        break;
      }
      case urdf::Geometry::MESH: {
        const auto& m = static_cast<const urdf::Mesh&>(*g);
        s.kind = Shape::Kind::kMesh;
        s.mesh_scale = Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z);
        try {
          s.mesh_file = resolve_mesh_uri(m.filename, urdf_dir, search_path);
          auto& cached = mesh_cache[s.mesh_file];
          if (!cached) cached = std::make_shared<const TriangleMesh>(load_triangle_mesh(s.mesh_file));
          s.mesh = cached;
        } catch (const std::exception& e) {
          throw std::runtime_error(where + element + ": " + e.what());
        }
        break;
      }
    }
    return s;
  };

  // links and joints in depth-first order from the root
  std::function<void(const urdf::LinkConstSharedPtr&, int)> visit =
      [&](const urdf::LinkConstSharedPtr& ulink, int parent_joint) {
        LinkInfo link;
        link.name = ulink->name;
        link.parent_joint = parent_joint;
        const std::string element = "link '" + link.name + "'";
        if (ulink->inertial) {
          const urdf::Inertial& in = *ulink->inertial;
          link.has_inertial = true;
          link.mass = in.mass;
          if (!(in.mass > 0) || !std::isfinite(in.mass))
            throw std::runtime_error(where + element + ": <inertial><mass value=\"" +
                                     fmt(in.mass) + "\"> must be positive");
          const Eigen::Isometry3d X_LI = to_eigen(in.origin);
          Eigen::Matrix3d I_I;
          I_I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
          const std::string problem = inertia_problem(I_I);
          if (!problem.empty())
            throw std::runtime_error(where + element + ": <inertial><inertia> " + problem);
          link.com_L = X_LI.translation();
          link.I_com_L = X_LI.linear() * I_I * X_LI.linear().transpose();
        }
        for (size_t i = 0; i < ulink->collision_array.size(); ++i) {
          const auto& c = ulink->collision_array[i];
          link.collisions.push_back(
              shape_of(c->geometry, c->origin, element + " <collision> " + std::to_string(i + 1)));
        }
        for (size_t i = 0; i < ulink->visual_array.size(); ++i) {
          const auto& v = ulink->visual_array[i];
          link.visuals.push_back(
              shape_of(v->geometry, v->origin, element + " <visual> " + std::to_string(i + 1)));
        }
        const int link_index = static_cast<int>(model.links_.size());
        model.links_.push_back(std::move(link));

        for (const urdf::JointSharedPtr& uj : ulink->child_joints) {
          JointInfo j;
          j.name = uj->name;
          const std::string jel = "joint '" + j.name + "'";
          switch (uj->type) {
            case urdf::Joint::REVOLUTE: j.kind = JointInfo::Kind::kRevolute; break;
            case urdf::Joint::CONTINUOUS: j.kind = JointInfo::Kind::kContinuous; break;
            case urdf::Joint::FIXED: j.kind = JointInfo::Kind::kFixed; break;
            default:
              throw std::runtime_error(where + jel +
                                       ": type not supported (expected revolute, continuous "
                                       "or fixed)");
          }
          j.parent_link = link_index;
          j.X_PJ = to_eigen(uj->parent_to_joint_origin_transform);
          if (j.kind != JointInfo::Kind::kFixed) {
            const Eigen::Vector3d axis(uj->axis.x, uj->axis.y, uj->axis.z);
            if (!(axis.norm() > 1e-9))
              throw std::runtime_error(where + jel + ": <axis xyz> must not be zero");
            j.axis_J = axis.normalized();
            if (j.kind == JointInfo::Kind::kContinuous) {
              j.lower = -std::numeric_limits<double>::infinity();
              j.upper = std::numeric_limits<double>::infinity();
            }
            if (uj->limits) {
              if (j.kind == JointInfo::Kind::kRevolute) {
                j.lower = uj->limits->lower;
                j.upper = uj->limits->upper;
              }
              j.effort_limit = uj->limits->effort;
              j.velocity_limit = uj->limits->velocity;
            }
            if (j.kind == JointInfo::Kind::kRevolute && !(j.lower <= j.upper))
              throw std::runtime_error(where + jel + ": <limit lower=\"" + fmt(j.lower) +
                                       "\" upper=\"" + fmt(j.upper) +
                                       "\"> expected lower <= upper");
            if (j.effort_limit < 0 || j.velocity_limit < 0)
              throw std::runtime_error(where + jel +
                                       ": <limit effort/velocity> must not be negative");
            if (uj->dynamics) {
              j.damping = uj->dynamics->damping;
              j.friction = uj->dynamics->friction;
            }
          }
          const int joint_index = static_cast<int>(model.joints_.size());
          model.joints_.push_back(j);
          const urdf::LinkConstSharedPtr child = urdf->getLink(uj->child_link_name);
          if (!child)
            throw std::runtime_error(where + jel + ": child link '" + uj->child_link_name +
                                     "' not found");
          model.joints_[joint_index].child_link = static_cast<int>(model.links_.size());
          visit(child, joint_index);
        }
      };
  visit(root, -1);

  // bodies: the root and every child of a moving joint; fixed children merge into their parent
  for (size_t li = 0; li < model.links_.size(); ++li) {
    LinkInfo& link = model.links_[li];
    const int pj = link.parent_joint;
    if (pj < 0 || model.joints_[pj].kind != JointInfo::Kind::kFixed) {
      BodyInfo body;
      body.name = link.name;
      body.link = static_cast<int>(li);
      if (pj >= 0) {
        const JointInfo& j = model.joints_[pj];
        const LinkInfo& parent = model.links_[j.parent_link];
        body.parent_body = parent.body;
        body.joint = pj;
        body.X_PJ = parent.X_BL * j.X_PJ;
        body.axis_J = j.axis_J;
        model.joints_[pj].dof = static_cast<int>(model.bodies_.size()) - 1;
      }
      link.body = static_cast<int>(model.bodies_.size());
      link.X_BL = Eigen::Isometry3d::Identity();
      model.bodies_.push_back(body);
    } else {
      const JointInfo& j = model.joints_[pj];
      const LinkInfo& parent = model.links_[j.parent_link];
      link.body = parent.body;
      link.X_BL = parent.X_BL * j.X_PJ;
    }
  }
  // merge masses (parallel-axis theorem) and colliders into the bodies
  for (BodyInfo& body : model.bodies_) {
    const int b = static_cast<int>(&body - model.bodies_.data());
    double m = 0;
    Eigen::Vector3d mc = Eigen::Vector3d::Zero();
    for (const LinkInfo& link : model.links_) {
      if (link.body != b) continue;
      if (link.has_inertial) {
        m += link.mass;
        mc += link.mass * (link.X_BL * link.com_L);
      }
      for (Shape s : link.collisions) {
        s.X_LS = link.X_BL * s.X_LS;
        body.collisions.push_back(s);
      }
    }
    if (!(m > 0)) {
      const std::string why = body.joint >= 0 ? "moves (joint '" +
                                                    model.joints_[body.joint].name + "')"
                                              : "is the root";
      throw std::runtime_error(where + "link '" + body.name + "': no <inertial> (with its fixed "
                               "links) but it " + why + "; a moving body needs a mass");
    }
    body.mass = m;
    body.com_B = mc / m;
    Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
    for (const LinkInfo& link : model.links_) {
      if (link.body != b || !link.has_inertial) continue;
      const Eigen::Matrix3d R = link.X_BL.linear();
      I += R * link.I_com_L * R.transpose() +
           parallel_axis(link.mass, link.X_BL * link.com_L - body.com_B);
    }
    body.I_com_B = 0.5 * (I + I.transpose());
    model.total_mass_ += m;
  }
  return model;
}

std::vector<Eigen::Isometry3d> RobotModel::forward_kinematics(const Eigen::VectorXd& q,
                                                              const Eigen::Isometry3d& X_WB0) const {
  if (q.size() != num_dofs())
    throw std::runtime_error("forward_kinematics: expected " + std::to_string(num_dofs()) +
                             " joint positions, got " + std::to_string(q.size()));
  std::vector<Eigen::Isometry3d> X(bodies_.size());
  X[0] = X_WB0;
  for (size_t b = 1; b < bodies_.size(); ++b) {
    const BodyInfo& body = bodies_[b];
    X[b] = X[body.parent_body] * body.X_PJ *
           Eigen::Isometry3d(Eigen::AngleAxisd(q[static_cast<int>(b) - 1], body.axis_J));
  }
  return X;
}

Eigen::Isometry3d RobotModel::link_pose(const std::vector<Eigen::Isometry3d>& X_WB, int link) const {
  return X_WB[links_[link].body] * links_[link].X_BL;
}

double RobotModel::lowest_collision_z(const std::vector<Eigen::Isometry3d>& X_WB) const {
  double lowest = std::numeric_limits<double>::infinity();
  for (size_t b = 0; b < bodies_.size(); ++b)
    for (const Shape& s : bodies_[b].collisions) {
      const Eigen::Isometry3d X = X_WB[b] * s.X_LS;
      const Eigen::Vector3d c = X.translation();
      switch (s.kind) {
        case Shape::Kind::kSphere: lowest = std::min(lowest, c.z() - s.radius); break;
        case Shape::Kind::kBox:
          for (int i = 0; i < 8; ++i) {
            const Eigen::Vector3d corner(((i & 1) ? 0.5 : -0.5) * s.box_size.x(),
                                         ((i & 2) ? 0.5 : -0.5) * s.box_size.y(),
                                         ((i & 4) ? 0.5 : -0.5) * s.box_size.z());
            lowest = std::min(lowest, (X * corner).z());
          }
          break;
        case Shape::Kind::kCylinder: {
          // lowest point of each end disc: centre minus radius times the disc's downward extent
          const Eigen::Vector3d axis = X.linear().col(2);
          const double disc = s.radius * std::sqrt(std::max(0.0, 1 - axis.z() * axis.z()));
          for (double end : {-0.5, 0.5})
            lowest = std::min(lowest, c.z() + end * s.length * axis.z() - disc);
          break;
        }
        case Shape::Kind::kMesh:
          for (const Eigen::Vector3d& v : s.mesh->vertices)
            lowest = std::min(lowest, (X * v.cwiseProduct(s.mesh_scale)).z());
          break;
      }
    }
  return lowest;
}

Eigen::Vector3d RobotModel::center_of_mass_W(const std::vector<Eigen::Isometry3d>& X_WB) const {
  Eigen::Vector3d mc = Eigen::Vector3d::Zero();
  for (size_t b = 0; b < bodies_.size(); ++b) mc += bodies_[b].mass * (X_WB[b] * bodies_[b].com_B);
  return mc / total_mass_;
}

}  // namespace unipoint
