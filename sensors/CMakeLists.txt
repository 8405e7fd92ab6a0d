# unipoint_sensors: ray-cast sensor models (issue 6) and the point pipeline (issue 7).
unipoint_library(unipoint_sensors
  SOURCES box_B.cc camera_d435i.cc degradation.cc depth_image_degradation.cc height_map_degradation.cc height_scan.cc lidar_jt128.cc point_fusion.cc point_pipeline.cc
          synthetic_cloud.cc token_stack.cc voxel_grid.cc voxel_sampler.cc
  PUBLIC_DEPS unipoint_core unipoint_terrains Eigen3::Eigen)
# the sensor data tables ship in the source tree (sensors/data/)
target_compile_definitions(unipoint_sensors PRIVATE
  UNIPOINT_SENSOR_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
