# unipoint_sensors: ray-cast sensors (issue 6) and the point pipeline (issue 7).
unipoint_library(unipoint_sensors
  SOURCES box_B.cc point_fusion.cc point_pipeline.cc token_stack.cc voxel_grid.cc voxel_sampler.cc
  PUBLIC_DEPS unipoint_core Eigen3::Eigen)
