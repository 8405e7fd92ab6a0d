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
