#pragma once
// A Bullet multibody world with fixed-step, deterministic settings: the RAII owner of the
// broadphase, dispatcher, solver and world, plus contact statistics. The engine may own its
// worlds differently; the robot only needs a btMultiBodyDynamicsWorld*.

#include <Eigen/Core>

#include <memory>

class btMultiBodyDynamicsWorld;
class btCollisionObject;

namespace unipoint {

struct PhysicsSettings {
  double dt = 0.005;                               // s, one physics step
  int solver_iterations = 10;                      // sequential-impulse iterations
  Eigen::Vector3d gravity_W{0.0, 0.0, -9.81};      // m/s^2
  double contact_erp = 0.2;                        // Baumgarte factor of contact rows
};

// Contacts of the last step.
struct ContactStats {
  int manifold_points = 0;         // every contact point the solver sees (incl. speculative ones
                                   // up to 2 cm apart)
  int points = 0;                  // contact points with distance <= 0 (touching or penetrating)
  double deepest_penetration = 0;  // m, max(0, -distance) over those points
};

class PhysicsWorld {
 public:
  explicit PhysicsWorld(const PhysicsSettings& settings = {});
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  btMultiBodyDynamicsWorld* world();
  const PhysicsSettings& settings() const { return settings_; }

  // Adds the plane z = height as static ground with the given friction; returns its object.
  const btCollisionObject* add_ground_plane(double height = 0.0, double friction = 1.0);

  // One physics step of settings().dt (exactly one internal step: no interpolation).
  void step();
  ContactStats contact_stats() const;

 private:
  struct Impl;
  PhysicsSettings settings_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace unipoint
