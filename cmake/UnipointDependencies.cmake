# Every third-party library, found through the Debian packages' own CMake configs (OSMesa through
# pkg-config), and wrapped as an INTERFACE target unipoint::<name> with SYSTEM includes so that
# -Werror applies to our code only.

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(assimp REQUIRED)
find_package(embree 3 REQUIRED)
find_package(urdfdom REQUIRED)
find_package(Threads REQUIRED)
find_package(PNG REQUIRED)  # policies/learning_curve.cc writes learning_curve.png
# MPI (OpenMPI) for distributed training and sharded evaluation; optional: without it
# core/mpi_comm.cc is a one-rank fallback. Only the C API is used (no deprecated C++ bindings).
option(UNIPOINT_WITH_MPI "Use MPI when found" ON)
if(UNIPOINT_WITH_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI COMPONENTS CXX)
endif()
# the peer simulator of the environment benchmark (Debian libmujoco-dev). Its CMake config names
# qhull's header folder, which only libqhull-dev provides; the library itself needs nothing more
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
add_library(unipoint_mujoco INTERFACE)
add_library(unipoint::mujoco ALIAS unipoint_mujoco)
target_include_directories(unipoint_mujoco SYSTEM INTERFACE ${MUJOCO_INCLUDE_DIR})
target_link_libraries(unipoint_mujoco INTERFACE ${MUJOCO_LIBRARY})
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
if(UNIPOINT_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(UNIPOINT_BUILD_PERF)
  find_package(benchmark REQUIRED)
endif()

# Bullet: Debian's config gives paths relative to BULLET_ROOT_DIR and no imported targets.
find_package(Bullet REQUIRED CONFIG)
add_library(unipoint_bullet INTERFACE)
add_library(unipoint::bullet ALIAS unipoint_bullet)
target_include_directories(unipoint_bullet SYSTEM INTERFACE ${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR})
set(_bullet_libs "")
foreach(lib LinearMath BulletCollision BulletDynamics)
  find_library(_bullet_${lib} ${lib} PATHS ${BULLET_ROOT_DIR}/${BULLET_LIBRARY_DIRS} REQUIRED
               NO_DEFAULT_PATH)
  list(APPEND _bullet_libs ${_bullet_${lib}})
endforeach()
# the link order matters for static resolution: dynamics needs collision needs linear math
list(REVERSE _bullet_libs)
target_link_libraries(unipoint_bullet INTERFACE ${_bullet_libs})
# Bullet's headers change layout with BT_USE_DOUBLE_PRECISION: compile with what the library was
# built with, or every btVector3 crossing the border is garbage.
if(BULLET_DEFINITIONS MATCHES "BT_USE_DOUBLE_PRECISION")
  target_compile_definitions(unipoint_bullet INTERFACE BT_USE_DOUBLE_PRECISION)
  set(UNIPOINT_BULLET_PRECISION "double")
else()
  set(UNIPOINT_BULLET_PRECISION "single")
endif()
message(STATUS "Bullet ${BULLET_VERSION_STRING} (${UNIPOINT_BULLET_PRECISION} precision)")

add_library(unipoint_urdfdom INTERFACE)
add_library(unipoint::urdfdom ALIAS unipoint_urdfdom)
target_include_directories(unipoint_urdfdom SYSTEM INTERFACE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(unipoint_urdfdom INTERFACE ${urdfdom_LIBRARIES})

add_library(unipoint_embree INTERFACE)
add_library(unipoint::embree ALIAS unipoint_embree)
target_link_libraries(unipoint_embree INTERFACE embree)

# libtorch is found (and its ~20 s-per-file headers used) only inside policies/.
