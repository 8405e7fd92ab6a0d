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
  SOURCES atomic_file.cc config_yaml.cc machine_info.cc mpi_comm.cc progress.cc random_stream.cc thread_pool.cc utc_time.cc
          version.cc
  PUBLIC_DEPS yaml-cpp Eigen3::Eigen Threads::Threads
  PRIVATE_DEPS unipoint::bullet unipoint::embree)
target_include_directories(unipoint_core PRIVATE ${PROJECT_BINARY_DIR}/generated)
add_dependencies(unipoint_core unipoint_git_commit)

# MPI stays behind core/mpi_comm.h: only mpi_comm.cc sees <mpi.h>
if(MPI_CXX_FOUND)
  target_link_libraries(unipoint_core PRIVATE MPI::MPI_CXX)
  set_source_files_properties(mpi_comm.cc PROPERTIES COMPILE_DEFINITIONS UNIPOINT_WITH_MPI=1)
  message(STATUS "MPI ${MPI_CXX_VERSION}: mpirun/srun runs are sharded over ranks")
else()
  set_source_files_properties(mpi_comm.cc PROPERTIES COMPILE_DEFINITIONS UNIPOINT_WITH_MPI=0)
  message(STATUS "MPI not found: one rank only (install libopenmpi-dev for mpirun/srun)")
endif()
