cmake_minimum_required(VERSION 3.25)
project(unipoint VERSION 0.1.0 LANGUAGES C CXX)

# UniPoint Bench: Bullet humanoid locomotion over generated hard terrain, simulated LiDAR and depth
# cameras, point-level fusion policies, PPO training and the paper's evaluation protocols.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(UNIPOINT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(UNIPOINT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(UNIPOINT_BUILD_PERF "Build the Google Benchmark performance suite" ON)
# The point pipeline's portable scalar path instead of SSE2 (sensors/voxel_grid.h). The ASan
# preset turns it on, so that CI tests both paths against the same token hashes.
option(UNIPOINT_SCALAR_POINT_PIPELINE "Build the point pipeline without SSE2 intrinsics" OFF)
if(UNIPOINT_SCALAR_POINT_PIPELINE)
  add_compile_definitions(UNIPOINT_NO_SIMD=1)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(UnipointDependencies)
include(UnipointTargets)
if(UNIPOINT_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(core)
add_subdirectory(terrains)
add_subdirectory(robots)
add_subdirectory(sensors)
add_subdirectory(engine)
add_subdirectory(policies)
add_subdirectory(benchmarks)
if(UNIPOINT_BUILD_TESTS)
  add_subdirectory(tests)
endif()
