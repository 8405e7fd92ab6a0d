# unipoint_engine: see DESIGN.md. Started with the observation spec (engine/observation.h), which
# policies/ reads; the environment, stepping and rendering sources join it with their issue.
unipoint_library(unipoint_engine
  SOURCES action_delay.cc env.cc env_config.cc internal_edge_contacts.cc observation.cc observation_mirror.cc rewards.cc
          terrain_plane.cc
          self_occlusion_scene.cc sensor_rig.cc termination.cc vec_env.cc
  PUBLIC_DEPS unipoint_core unipoint_robots unipoint_sensors unipoint_terrains Eigen3::Eigen
  PRIVATE_DEPS unipoint::bullet)
target_compile_definitions(unipoint_engine PRIVATE UNIPOINT_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots")

# off-screen rendering and video: a library of its own (unipoint_render), see engine/render/
add_subdirectory(render)
