# unipoint_terrains: the eight terrain generators at ten difficulty levels, the one TerrainMesh per
# tile that feeds both Bullet and Embree, the 8 x 10 grid with its curriculum, custom terrain from
# YAML primitives or mesh files, and export through assimp. See terrains/README.md.
unipoint_library(unipoint_terrains
  SOURCES
    terrain_mesh.cc primitives.cc terrain_types.cc difficulty_table.cc track_layout.cc
    stairs.cc platform.cc gap.cc slope.cc discrete.cc beam.cc stones.cc barrier.cc
    terrain_generator.cc
    bullet_terrain.cc embree_scene.cc embree_instances.cc
    curriculum.cc terrain_grid.cc
    terrain_metadata_json.cc custom_terrain.cc terrain_export.cc
  # Bullet is public: users of BulletTerrain::shape() put it into their own btCollisionWorld
  PUBLIC_DEPS unipoint_core unipoint::bullet Eigen3::Eigen
  PRIVATE_DEPS unipoint::embree assimp::assimp nlohmann_json::nlohmann_json)
