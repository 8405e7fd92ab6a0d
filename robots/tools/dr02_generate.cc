// Writes the DR02-class humanoid of this project: robots/dr02/dr02.urdf and its OBJ meshes.
//
//   dr02_generate OUT_DIR      (writes OUT_DIR/dr02.urdf and OUT_DIR/meshes/*.obj)
//
// The model is written here from the paper's description (1.75 m, ~75 kg, 31 revolute joints);
// nothing is copied from a vendor model. Every inertia is that of a solid box, cylinder or sphere
// of the link's mass, so it is positive definite and meets the triangle inequality by construction.
// The committed files are this program's output; a CTest (robots.dr02_generated) checks they match.

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

constexpr double kPi = 3.14159265358979323846;

struct V3 {
  double x = 0, y = 0, z = 0;
};

// A solid primitive used for an inertia, a collider or a visual mesh. Cylinders run along
// `axis` ('x', 'y' or 'z') in the link frame.
struct Solid {
  enum Kind { kBox, kCylinder, kSphere } kind = kBox;
  V3 size;          // box full extents
  double radius = 0;
  double length = 0;
  char axis = 'z';
  V3 center;        // in the link frame
};

Solid box(V3 size, V3 c) { return {Solid::kBox, size, 0, 0, 'z', c}; }
Solid cyl(double r, double l, char axis, V3 c) { return {Solid::kCylinder, {}, r, l, axis, c}; }
Solid sphere(double r, V3 c) { return {Solid::kSphere, {}, r, 0, 'z', c}; }

struct Link {
  std::string name;
  double mass = 0;  // 0: a massless sensor frame (no <inertial>)
  Solid inertia_body;
  std::vector<Solid> collisions;  // primitives
  bool collision_mesh = false;    // the visual mesh (a convex solid) is also the collider
  std::vector<Solid> visuals;     // merged into one OBJ
};

struct Joint {
  std::string name, type, parent, child;
  V3 xyz, rpy;
  V3 axis;
  double lower = 0, upper = 0, effort = 0, velocity = 0;
};

std::vector<Link> g_links;
std::vector<Joint> g_joints;

std::string num(double v) {
  if (std::abs(v) < 5e-13) v = 0;
  std::ostringstream s;
  s << std::setprecision(9) << v;
  return s.str();
}
std::string vec(V3 v) { return num(v.x) + " " + num(v.y) + " " + num(v.z); }

// Principal inertia of a solid of mass m about its centre, in the link axes.
V3 inertia_of(const Solid& s, double m) {
  switch (s.kind) {
    case Solid::kBox:
      return {m / 12 * (s.size.y * s.size.y + s.size.z * s.size.z),
              m / 12 * (s.size.x * s.size.x + s.size.z * s.size.z),
              m / 12 * (s.size.x * s.size.x + s.size.y * s.size.y)};
    case Solid::kCylinder: {
      const double axial = m * s.radius * s.radius / 2;
      const double radial = m * (3 * s.radius * s.radius + s.length * s.length) / 12;
      if (s.axis == 'x') return {axial, radial, radial};
      if (s.axis == 'y') return {radial, axial, radial};
      return {radial, radial, axial};
    }
    case Solid::kSphere: {
      const double i = 0.4 * m * s.radius * s.radius;
      return {i, i, i};
    }
  }
  return {};
}

// ---------------------------------------------------------------------------------------------
// meshes: triangulated solids in OBJ, counter-clockwise faces seen from outside
struct Mesh {
  std::vector<V3> v;
  std::vector<std::array<int, 3>> f;
  void add(const Mesh& o) {
    const int base = static_cast<int>(v.size());
    v.insert(v.end(), o.v.begin(), o.v.end());
    for (auto t : o.f) f.push_back({t[0] + base, t[1] + base, t[2] + base});
  }
};

// Maps a point of a z-axis solid onto the solid's axis and centre.
V3 orient(V3 p, char axis, V3 c) {
  V3 q = p;
  if (axis == 'x') q = {p.z, p.x, p.y};
  if (axis == 'y') q = {p.y, p.z, p.x};
  return {q.x + c.x, q.y + c.y, q.z + c.z};
}

Mesh mesh_of(const Solid& s) {
  Mesh m;
  if (s.kind == Solid::kBox) {
    const V3 h{s.size.x / 2, s.size.y / 2, s.size.z / 2};
    for (int i = 0; i < 8; ++i)
      m.v.push_back({s.center.x + ((i & 1) ? h.x : -h.x), s.center.y + ((i & 2) ? h.y : -h.y),
                     s.center.z + ((i & 4) ? h.z : -h.z)});
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (auto& q : quads) {
      m.f.push_back({q[0], q[1], q[2]});
      m.f.push_back({q[0], q[2], q[3]});
    }
  } else if (s.kind == Solid::kCylinder) {
    constexpr int n = 16;
    for (int k = 0; k < 2; ++k)
      for (int i = 0; i < n; ++i) {
        const double a = 2 * kPi * i / n;
        m.v.push_back(orient({s.radius * std::cos(a), s.radius * std::sin(a),
                              (k ? 0.5 : -0.5) * s.length}, s.axis, s.center));
      }
    for (int i = 0; i < n; ++i) {
      const int j = (i + 1) % n;
      m.f.push_back({i, j, n + j});
      m.f.push_back({i, n + j, n + i});
    }
    for (int i = 1; i + 1 < n; ++i) {
      m.f.push_back({0, i + 1, i});
      m.f.push_back({n, n + i, n + i + 1});
    }
  } else {
    constexpr int rings = 8, segs = 16;
    for (int r = 0; r <= rings; ++r)
      for (int i = 0; i < segs; ++i) {
        const double th = kPi * r / rings, ph = 2 * kPi * i / segs;
        m.v.push_back({s.center.x + s.radius * std::sin(th) * std::cos(ph),
                       s.center.y + s.radius * std::sin(th) * std::sin(ph),
                       s.center.z + s.radius * std::cos(th)});
      }
    for (int r = 0; r < rings; ++r)
      for (int i = 0; i < segs; ++i) {
        const int j = (i + 1) % segs;
        const int a = r * segs + i, b = r * segs + j, c = (r + 1) * segs + i,
                  d = (r + 1) * segs + j;
        if (r > 0) m.f.push_back({a, c, b});
        if (r + 1 < rings) m.f.push_back({b, c, d});
      }
  }
  return m;
}

void write_obj(const std::filesystem::path& path, const Mesh& m, const std::string& name) {
  std::ofstream out(path);
  out << "# " << name << ": written by robots/tools/dr02_generate.cc\n";
  for (const V3& p : m.v) out << "v " << vec(p) << "\n";
  for (auto t : m.f) out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

// ---------------------------------------------------------------------------------------------
// the robot
void link(std::string name, double mass, Solid inertia_body, std::vector<Solid> collisions,
          std::vector<Solid> visuals = {}) {
  Link l;
  l.name = std::move(name);
  l.mass = mass;
  l.inertia_body = inertia_body;
  l.collisions = std::move(collisions);
  l.visuals = visuals.empty() ? std::vector<Solid>{inertia_body} : std::move(visuals);
  g_links.push_back(std::move(l));
}

void revolute(std::string name, std::string parent, std::string child, V3 xyz, V3 axis,
              double lower, double upper, double effort, double velocity) {
  g_joints.push_back({std::move(name), "revolute", std::move(parent), std::move(child), xyz, {},
                      axis, lower, upper, effort, velocity});
}

void fixed_frame(std::string name, std::string parent, V3 xyz, V3 rpy) {
  Link l;
  l.name = name;
  g_links.push_back(l);
  g_joints.push_back({name + "_mount", "fixed", std::move(parent), name, xyz, rpy, {}, 0, 0, 0, 0});
}

constexpr V3 kX{1, 0, 0}, kY{0, 1, 0}, kZ{0, 0, 1};

void build_robot() {
  // pelvis (the base): its origin stands 0.885 m above the ground in the default stance
  link("pelvis", 9.5, box({0.18, 0.28, 0.14}, {0, 0, 0}), {box({0.18, 0.28, 0.14}, {0, 0, -0.01})});

  // legs: hip pitch, roll, yaw (axes meet at the hip centre 0.06 m below the pelvis origin),
  // knee 0.39 m below the hip centre, ankle pitch and roll 0.39 m below the knee, sole 0.07 m
  // below the ankle. Sole 0.27 x 0.11 m: room for a 7 x 3 scan at 0.04 m (0.24 x 0.08 m).
  for (int side = 0; side < 2; ++side) {
    const std::string p = side == 0 ? "left_" : "right_";
    const double s = side == 0 ? 1.0 : -1.0;
    link(p + "hip_pitch_link", 1.6, cyl(0.06, 0.08, 'y', {0, s * 0.02, 0}), {});
    link(p + "hip_roll_link", 1.8, box({0.10, 0.08, 0.10}, {0, 0, -0.04}),
         {box({0.10, 0.08, 0.10}, {0, 0, -0.04})});
    link(p + "thigh_link", 5.2, cyl(0.065, 0.30, 'z', {0, 0, -0.13}),
         {cyl(0.06, 0.20, 'z', {0, 0, -0.15}), sphere(0.06, {0, 0, -0.305})});  // + knee cap
    link(p + "shank_link", 3.4, cyl(0.05, 0.33, 'z', {0, 0, -0.16}),
         {cyl(0.05, 0.26, 'z', {0, 0, -0.19})});
    link(p + "ankle_pitch_link", 0.35, box({0.05, 0.05, 0.05}, {0, 0, 0}), {});
    link(p + "foot_link", 1.2, box({0.26, 0.10, 0.05}, {0.02, 0, -0.045}),
         {box({0.27, 0.11, 0.04}, {0.03, 0, -0.05})}, {box({0.27, 0.11, 0.04}, {0.03, 0, -0.05}),
                                                       box({0.08, 0.07, 0.03}, {0.0, 0, -0.015})});
    // hip roll: positive moves the left foot outwards (+y), so the ranges mirror
    const double roll_out = 2.0, roll_in = 0.4;
    revolute(p + "hip_pitch_joint", "pelvis", p + "hip_pitch_link", {0, s * 0.09, -0.06}, kY,
             -2.4, 1.2, 250, 12);
    revolute(p + "hip_roll_joint", p + "hip_pitch_link", p + "hip_roll_link", {0, s * 0.02, 0},
             kX, side == 0 ? -roll_in : -roll_out, side == 0 ? roll_out : roll_in, 200, 12);
    revolute(p + "hip_yaw_joint", p + "hip_roll_link", p + "thigh_link", {0, 0, -0.085}, kZ,
             -1.2, 1.2, 120, 14);
    revolute(p + "knee_joint", p + "thigh_link", p + "shank_link", {0, 0, -0.305}, kY, -0.05,
             2.6, 300, 12);
    revolute(p + "ankle_pitch_joint", p + "shank_link", p + "ankle_pitch_link", {0, 0, -0.39}, kY,
             -0.9, 0.6, 150, 12);
    revolute(p + "ankle_roll_joint", p + "ankle_pitch_link", p + "foot_link", {0, 0, 0}, kX, -0.4,
             0.4, 80, 12);
  }

  // waist yaw, roll, pitch; the torso frame sits 0.12 m above the pelvis origin
  link("waist_yaw_link", 1.2, cyl(0.06, 0.06, 'z', {0, 0, 0.02}), {});
  link("waist_roll_link", 1.4, box({0.08, 0.10, 0.06}, {0, 0, 0}), {});
  link("torso_link", 20.0, box({0.24, 0.34, 0.46}, {0, 0, 0.20}),
       {box({0.22, 0.32, 0.40}, {0, 0, 0.24})});
  revolute("waist_yaw_joint", "pelvis", "waist_yaw_link", {0, 0, 0.08}, kZ, -2.6, 2.6, 150, 12);
  revolute("waist_roll_joint", "waist_yaw_link", "waist_roll_link", {0, 0, 0.04}, kX, -0.5, 0.5,
           150, 12);
  revolute("waist_pitch_joint", "waist_roll_link", "torso_link", {0, 0, 0}, kY, -0.45, 0.9, 200,
           12);

  // arms: shoulder pitch, roll, yaw, elbow, wrist yaw, pitch, roll
  for (int side = 0; side < 2; ++side) {
    const std::string p = side == 0 ? "left_" : "right_";
    const double s = side == 0 ? 1.0 : -1.0;
    link(p + "shoulder_pitch_link", 1.0, cyl(0.045, 0.06, 'y', {0, s * 0.015, 0}), {});
    link(p + "shoulder_roll_link", 1.1, box({0.07, 0.07, 0.08}, {0, 0, -0.03}),
         {box({0.07, 0.07, 0.08}, {0, 0, -0.03})});
    link(p + "upper_arm_link", 1.6, cyl(0.045, 0.20, 'z', {0, 0, -0.10}),
         {cyl(0.045, 0.14, 'z', {0, 0, -0.12})});
    link(p + "forearm_link", 1.2, cyl(0.04, 0.18, 'z', {0, 0, -0.10}),
         {cyl(0.04, 0.14, 'z', {0, 0, -0.11})});
    link(p + "wrist_yaw_link", 0.35, cyl(0.03, 0.04, 'z', {0, 0, -0.015}), {});
    link(p + "wrist_pitch_link", 0.3, box({0.04, 0.04, 0.04}, {0, 0, -0.015}), {});
    link(p + "hand_link", 0.55, box({0.05, 0.08, 0.12}, {0, 0, -0.06}), {},
         {box({0.05, 0.08, 0.12}, {0, 0, -0.06})});
    g_links.back().collision_mesh = true;  // the hand collides through its mesh (convex hull)
    const double roll_out = 2.8, roll_in = 0.3;
    revolute(p + "shoulder_pitch_joint", "torso_link", p + "shoulder_pitch_link",
             {0, s * 0.20, 0.38}, kY, -3.0, 1.5, 80, 14);
    revolute(p + "shoulder_roll_joint", p + "shoulder_pitch_link", p + "shoulder_roll_link",
             {0, s * 0.03, 0}, kX, side == 0 ? -roll_in : -roll_out,
             side == 0 ? roll_out : roll_in, 80, 14);
    revolute(p + "shoulder_yaw_joint", p + "shoulder_roll_link", p + "upper_arm_link",
             {0, 0, -0.06}, kZ, -2.6, 2.6, 40, 16);
    revolute(p + "elbow_joint", p + "upper_arm_link", p + "forearm_link", {0, 0, -0.24}, kY, -2.5,
             0.25, 60, 16);
    revolute(p + "wrist_yaw_joint", p + "forearm_link", p + "wrist_yaw_link", {0, 0, -0.22}, kZ,
             -2.6, 2.6, 20, 20);
    revolute(p + "wrist_pitch_joint", p + "wrist_yaw_link", p + "wrist_pitch_link",
             {0, 0, -0.03}, kY, -1.0, 1.0, 20, 20);
    revolute(p + "wrist_roll_joint", p + "wrist_pitch_link", p + "hand_link", {0, 0, -0.03}, kX,
             -1.5, 1.5, 20, 20);
  }

  // head yaw, pitch; the head carries the LiDAR on top
  link("neck_link", 0.5, cyl(0.04, 0.06, 'z', {0, 0, 0.03}), {});
  link("head_link", 3.2, sphere(0.11, {0.01, 0, 0.13}), {sphere(0.11, {0.01, 0, 0.13})},
       {sphere(0.11, {0.01, 0, 0.13}), cyl(0.05, 0.035, 'z', {0.01, 0, 0.255})});
  revolute("head_yaw_joint", "torso_link", "neck_link", {0, 0, 0.46}, kZ, -1.5, 1.5, 10, 6);
  revolute("head_pitch_joint", "neck_link", "head_link", {0, 0, 0.06}, kY, -0.6, 0.6, 10, 6);

  // sensor frames (x forward, z up in each sensor's own body convention):
  // JT128 on the head top, its dome axis pitched 85 deg forward so that the hemisphere
  // (-4.4 to 88.8 deg elevation) reaches the ground from just ahead of the toes (the robot's
  // own torso hides the first ~0.5 m of it from the head);
  // D435i front and rear on the torso, optical axis (x) pitched 60 deg down: the 58 deg vertical
  // field then spans 31-89 deg below the horizon, the ground from the toes (0.1 m ahead of the
  // base) to ~2 m, which is the near field the torso hides from the LiDAR. At 50 deg the
  // cameras saw the ground only from 0.3 m and nothing saw the next footholds.
  const double deg = kPi / 180;
  fixed_frame("jt128", "head_link", {0.01, 0, 0.255}, {0, 85 * deg, 0});
  fixed_frame("d435i_front", "torso_link", {0.125, 0, 0.30}, {0, 60 * deg, 0});
  fixed_frame("d435i_rear", "torso_link", {-0.125, 0, 0.30}, {0, 60 * deg, kPi});
}

void write_all(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir / "meshes");
  std::ostringstream u;
  u << "<?xml version=\"1.0\"?>\n"
    << "<!-- DR02-class 31-DoF humanoid written for UniPoint Bench by robots/tools/dr02_generate.cc;"
       " do not edit by hand. -->\n"
    << "<robot name=\"dr02\">\n";
  double total = 0;
  for (const Link& l : g_links) {
    u << "  <link name=\"" << l.name << "\">\n";
    if (l.mass > 0) {
      total += l.mass;
      const V3 i = inertia_of(l.inertia_body, l.mass);
      u << "    <inertial>\n      <origin xyz=\"" << vec(l.inertia_body.center)
        << "\" rpy=\"0 0 0\"/>\n      <mass value=\"" << num(l.mass) << "\"/>\n"
        << "      <inertia ixx=\"" << num(i.x) << "\" ixy=\"0\" ixz=\"0\" iyy=\"" << num(i.y)
        << "\" iyz=\"0\" izz=\"" << num(i.z) << "\"/>\n    </inertial>\n";
      Mesh m;
      for (const Solid& s : l.visuals) m.add(mesh_of(s));
      write_obj(dir / "meshes" / (l.name + ".obj"), m, l.name);
      u << "    <visual>\n      <geometry><mesh filename=\"package://dr02/meshes/" << l.name
        << ".obj\"/></geometry>\n    </visual>\n";
    }
    for (const Solid& s : l.collisions) {
      // cylinders of the URDF run along z: rotate the ones along x or y
      V3 rpy{};
      if (s.kind == Solid::kCylinder && s.axis == 'x') rpy = {0, kPi / 2, 0};
      if (s.kind == Solid::kCylinder && s.axis == 'y') rpy = {kPi / 2, 0, 0};
      u << "    <collision>\n      <origin xyz=\"" << vec(s.center) << "\" rpy=\"" << vec(rpy)
        << "\"/>\n      <geometry>";
      if (s.kind == Solid::kBox) u << "<box size=\"" << vec(s.size) << "\"/>";
      if (s.kind == Solid::kCylinder)
        u << "<cylinder radius=\"" << num(s.radius) << "\" length=\"" << num(s.length) << "\"/>";
      if (s.kind == Solid::kSphere) u << "<sphere radius=\"" << num(s.radius) << "\"/>";
      u << "</geometry>\n    </collision>\n";
    }
    if (l.collision_mesh)
      u << "    <collision>\n      <geometry><mesh filename=\"meshes/" << l.name
        << ".obj\"/></geometry>\n    </collision>\n";
    u << "  </link>\n";
  }
  for (const Joint& j : g_joints) {
    u << "  <joint name=\"" << j.name << "\" type=\"" << j.type << "\">\n"
      << "    <parent link=\"" << j.parent << "\"/>\n    <child link=\"" << j.child << "\"/>\n"
      << "    <origin xyz=\"" << vec(j.xyz) << "\" rpy=\"" << vec(j.rpy) << "\"/>\n";
    if (j.type == "revolute")
      u << "    <axis xyz=\"" << vec(j.axis) << "\"/>\n    <limit lower=\"" << num(j.lower)
        << "\" upper=\"" << num(j.upper) << "\" effort=\"" << num(j.effort) << "\" velocity=\""
        << num(j.velocity) << "\"/>\n";
    u << "  </joint>\n";
  }
  u << "</robot>\n";
  std::ofstream out(dir / "dr02.urdf");
  out << u.str();
  if (!out) throw std::runtime_error("cannot write " + (dir / "dr02.urdf").string());
  std::printf("dr02: %zu links, %zu joints, total mass %.3f kg\n", g_links.size(), g_joints.size(),
              total);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: dr02_generate OUT_DIR\n");
    return 2;
  }
  try {
    build_robot();
    write_all(argv[1]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dr02_generate: %s\n", e.what());
    return 1;
  }
  return 0;
}
