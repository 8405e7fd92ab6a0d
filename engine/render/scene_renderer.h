#pragma once
// The off-screen renderer: a terrain tile (flat-shaded, coloured by height, with a 1 m grid
// texture), the robot's visual meshes at its body poses with a planar shadow, a sky gradient and
// the overlays of a SceneFrame, through legacy OpenGL on OSMesa (engine/render/gl_context.h).
// Static geometry goes into display lists once; a frame costs one pass over them.

#include <memory>

#include "engine/render/camera.h"
#include "engine/render/image.h"
#include "engine/render/scene.h"

namespace unipoint {

struct TerrainMesh;
class RobotModel;
class GlContext;

class SceneRenderer {
 public:
  // Throws std::runtime_error when OSMesa is missing (see GlContext).
  SceneRenderer(int width, int height);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // The tile to draw (replaces the previous one).
  void set_terrain(const TerrainMesh& mesh);
  // The robot whose visual meshes SceneFrame::X_W_bodies poses (boxes, spheres and cylinders
  // are drawn too; a link without visuals is invisible).
  void set_robot(const RobotModel& model);

  // Draws one frame into `out` (resized to width x height).
  void render(const CameraPose& camera, const SceneFrame& frame, RgbImage* out);
  RgbImage render(const CameraPose& camera, const SceneFrame& frame) {
    RgbImage img;
    render(camera, frame, &img);
    return img;
  }

  int width() const;
  int height() const;
  // OpenGL version and renderer string of the context (for manifests and perf notes).
  std::string backend() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace unipoint
