# unipoint_benchmarks: protocols, the evaluation harness, episodes.csv, tables and reports.
unipoint_library(unipoint_benchmarks
  SOURCES env_perf.cc env_runner.cc episode.cc episode_trajectory.cc episode_video.cc episodes_csv.cc
          harness.cc paired_comparison.cc
          paper_reference.cc
          peers/mujoco_robot.cc protocol.cc report.cc result_tables.cc success_stats.cc
  PUBLIC_DEPS unipoint_core unipoint_engine unipoint_policies unipoint_render unipoint_sensors
              unipoint_terrains
  PRIVATE_DEPS nlohmann_json::nlohmann_json unipoint::mujoco)
target_compile_definitions(unipoint_benchmarks PRIVATE
  UNIPOINT_PROTOCOLS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/protocols"
  UNIPOINT_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/reference")
# ranks as shards under mpirun/srun; exact-value settings; the report's figures and real-world table
target_sources(unipoint_benchmarks PRIVATE exact_setting.cc harness_mpi.cc realworld_table.cc
               report_plots.cc svg_plot.cc)

# The `unipoint` executable. Its subcommands are the cmd_*.cc files in cli/, compiled straight into
# the executable so that their static registrars are never dropped by the linker.
file(GLOB UNIPOINT_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cc)
add_executable(unipoint ${UNIPOINT_CLI_SOURCES})
target_compile_options(unipoint PRIVATE ${UNIPOINT_WARNING_FLAGS})
target_include_directories(unipoint PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(unipoint PRIVATE unipoint_core unipoint_terrains unipoint_robots unipoint_benchmarks unipoint_policies CLI11::CLI11
                      nlohmann_json::nlohmann_json)
# put the executable at the top of the build folder: build/<preset>/unipoint
set_target_properties(unipoint PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

if(UNIPOINT_BUILD_TESTS)
  # the CLI starts, reports its libraries, and libtorch really runs on OpenBLAS (the reference
  # BLAS is ~40x slower and would silently make training and the compute table meaningless)
  add_test(NAME cli.version COMMAND unipoint --version)
  set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION
    "Bullet +3\\.[0-9]+.*Embree +3\\.[0-9.]+.*libtorch [0-9.]+ \\(BLAS [^\n]*openblas")
  # `compare` takes runs in pairs: an odd count is refused before any file is read, with a
  # message that says so and how many were given (the library's own errors are unit tests)
  add_test(NAME cli.compare_refuses_an_odd_number_of_runs
           COMMAND sh -c "out=$($0 compare a b c 2>&1) && exit 1; case \"$out\" in *'runs come in pairs'*'got 3'*) exit 0;; esac; echo \"$out\"; exit 1"
                   $<TARGET_FILE:unipoint>)
endif()

if(UNIPOINT_BUILD_PERF)
  add_subdirectory(perf)
endif()
