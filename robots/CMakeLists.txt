# unipoint_robots: robot models (URDF + meshes, written here), the urdfdom/assimp loader, the
# btMultiBody builder, PD actuators with torque-speed limits and domain-randomization hooks.
unipoint_library(unipoint_robots
  SOURCES actuator.cc domain_randomization.cc mesh_loader.cc physics_world.cc robot.cc
          robot_config.cc robot_model.cc sim_robot.cc
  PUBLIC_DEPS unipoint_core unipoint::bullet Eigen3::Eigen
  PRIVATE_DEPS unipoint::urdfdom assimp::assimp)

# The DR02 generator: robots/dr02/ is its committed output, and a test checks they still match.
add_executable(dr02_generate tools/dr02_generate.cc)
target_compile_options(dr02_generate PRIVATE ${UNIPOINT_WARNING_FLAGS})
if(UNIPOINT_BUILD_TESTS)
  add_test(NAME robots.dr02_generated
           COMMAND ${CMAKE_COMMAND} -DGENERATOR=$<TARGET_FILE:dr02_generate>
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/dr02_check
                   -DREF=${CMAKE_CURRENT_SOURCE_DIR}/dr02
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/compare_generated.cmake)
endif()
