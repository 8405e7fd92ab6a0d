# Google Benchmark performance suite: every benchmarks/perf/<area>_perf.cc is one executable
# perf_<area>, linked against every unipoint library that exists. Figures go to notes and
# results/perf/, never into tests as wall-clock limits.
set(_unipoint_libs "")
foreach(folder core terrains robots sensors engine policies)
  if(TARGET unipoint_${folder})
    list(APPEND _unipoint_libs unipoint_${folder})
  endif()
endforeach()

# areas that need fewer libraries than all of them (keeps libtorch out of sensor benchmarks)
set(perf_libs_point_pipeline unipoint_sensors)
set(perf_libs_env unipoint_benchmarks)
# the sensor benchmark sets our ray casting beside bare Embree calls
set(perf_libs_sensor unipoint_engine unipoint::embree)
set(perf_libs_render unipoint_render)

# the peer point library (Debian libpcl-dev, scripts/install-deps.sh --with-peers; CI does not
# install it): when found, perf_point_pipeline sets pcl::CropBox + pcl::VoxelGrid beside our
# pipeline on the same cloud and checks that their voxel centroids agree. Without PCL the suite
# builds exactly as before. PCL's headers are SYSTEM includes (its imported targets) and are
# included by benchmarks/perf/point_pipeline_perf.cc alone.
option(UNIPOINT_WITH_PCL "Compare the point pipeline against PCL when PCL is found" ON)
if(UNIPOINT_WITH_PCL)
  find_package(PCL 1.10 QUIET COMPONENTS common filters)
endif()
if(PCL_FOUND)
  add_library(unipoint_pcl INTERFACE)
  target_include_directories(unipoint_pcl SYSTEM INTERFACE ${PCL_INCLUDE_DIRS})
  target_link_libraries(unipoint_pcl INTERFACE ${PCL_LIBRARIES})
  target_compile_definitions(unipoint_pcl INTERFACE ${PCL_DEFINITIONS} UNIPOINT_HAVE_PCL=1)
  list(APPEND perf_libs_point_pipeline unipoint_pcl)
  message(STATUS "PCL ${PCL_VERSION}: perf_point_pipeline compares against pcl::VoxelGrid")
else()
  message(STATUS "PCL not found: perf_point_pipeline without the PCL comparison "
                 "(scripts/install-deps.sh --with-peers)")
endif()

file(GLOB perf_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_perf.cc)
foreach(source ${perf_sources})
  get_filename_component(stem ${source} NAME_WE)
  string(REGEX REPLACE "_perf$" "" area ${stem})
  add_executable(perf_${area} ${source})
  target_compile_options(perf_${area} PRIVATE ${UNIPOINT_WARNING_FLAGS})
  target_include_directories(perf_${area} PRIVATE ${PROJECT_SOURCE_DIR})
  if(DEFINED perf_libs_${area})
    target_link_libraries(perf_${area} PRIVATE ${perf_libs_${area}} benchmark::benchmark)
  else()
    target_link_libraries(perf_${area} PRIVATE ${_unipoint_libs} benchmark::benchmark)
  endif()
  # a benchmark that never calls libtorch must not load it (seconds of start-up, noise in profiles)
  target_link_options(perf_${area} PRIVATE -Wl,--as-needed)
  target_compile_definitions(perf_${area} PRIVATE UNIPOINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  set_target_properties(perf_${area} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/perf)
endforeach()

# the PCL cross-check as a test where PCL is installed (never in CI, which does not install it)
if(PCL_FOUND AND UNIPOINT_BUILD_TESTS)
  add_test(NAME perf.point_pipeline_pcl_cross_check COMMAND perf_point_pipeline --pcl_check_only)
  set_tests_properties(perf.point_pipeline_pcl_cross_check PROPERTIES TIMEOUT 120)
endif()

# not a Google benchmark: the PPO update repeated without the simulation, to look for memory
# corruption in the multithreaded update (train_update_stress.cc says how to run it)
if(TARGET unipoint_policies)
  add_executable(train_update_stress train_update_stress.cc)
  target_compile_options(train_update_stress PRIVATE ${UNIPOINT_WARNING_FLAGS})
  target_include_directories(train_update_stress PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(train_update_stress PRIVATE unipoint_policies unipoint_core CLI11::CLI11)
  set_target_properties(train_update_stress PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/perf)
endif()
