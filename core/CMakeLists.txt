# unipoint_core: the basics every other folder uses (configuration, random streams, atomic files,
# progress, version info). Not in DESIGN.md's first layout: terrains and robots sit at the bottom
# of the dependency chain and need these too, so they live below all of them.

execute_process(COMMAND git rev-parse --short=12 HEAD
                WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE UNIPOINT_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE _git_rc)
if(NOT _git_rc EQUAL 0 OR UNIPOINT_GIT_COMMIT STREQUAL "")
  set(UNIPOINT_GIT_COMMIT "unknown")
endif()
configure_file(version_generated.h.in ${PROJECT_BINARY_DIR}/generated/core/version_generated.h @ONLY)

unipoint_library(unipoint_core
  SOURCES atomic_file.cc config_yaml.cc progress.cc random_stream.cc version.cc
  PUBLIC_DEPS yaml-cpp Eigen3::Eigen Threads::Threads
  PRIVATE_DEPS unipoint::bullet unipoint::embree)
target_include_directories(unipoint_core PRIVATE ${PROJECT_BINARY_DIR}/generated)
