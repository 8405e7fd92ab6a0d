# unipoint_core: the basics every other folder uses (configuration, random streams, atomic files,
# progress, version info). Not in DESIGN.md's first layout: terrains and robots sit at the bottom
# of the dependency chain and need these too, so they live below all of them.

configure_file(version_generated.h.in ${PROJECT_BINARY_DIR}/generated/core/version_generated.h @ONLY)
set(UNIPOINT_GIT_COMMIT_HEADER ${PROJECT_BINARY_DIR}/generated/core/git_commit_generated.h)
add_custom_target(unipoint_git_commit
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${UNIPOINT_GIT_COMMIT_HEADER}
          -P ${PROJECT_SOURCE_DIR}/cmake/WriteGitCommit.cmake
  BYPRODUCTS ${UNIPOINT_GIT_COMMIT_HEADER}
  COMMENT "Recording the git commit")

unipoint_library(unipoint_core
  SOURCES atomic_file.cc config_yaml.cc progress.cc random_stream.cc thread_pool.cc version.cc
  PUBLIC_DEPS yaml-cpp Eigen3::Eigen Threads::Threads
  PRIVATE_DEPS unipoint::bullet unipoint::embree)
target_include_directories(unipoint_core PRIVATE ${PROJECT_BINARY_DIR}/generated)
add_dependencies(unipoint_core unipoint_git_commit)
