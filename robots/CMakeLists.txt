# unipoint_robots: robot models (URDF + meshes, written here), the urdfdom/assimp loader, the
# btMultiBody builder, PD actuators with torque-speed limits and domain-randomization hooks.
unipoint_library(unipoint_robots
  SOURCES actuator.cc domain_randomization.cc mesh_loader.cc physics_world.cc robot.cc
          robot_config.cc robot_model.cc sagittal_mirror.cc sim_robot.cc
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

# `unipoint robot info` on the DR02 and on a bad URDF (the unipoint executable is defined in
# benchmarks/, generator expressions resolve after every folder is read)
if(UNIPOINT_BUILD_TESTS)
  add_test(NAME robots.cli_info
           COMMAND unipoint robot info --config ${CMAKE_CURRENT_SOURCE_DIR}/dr02/robot.yaml)
  set_tests_properties(robots.cli_info PROPERTIES PASS_REGULAR_EXPRESSION
    "75\\.100 kg, 31 DoF, 23 driven, 8 locked.*standing height 0\\.885")
  add_test(NAME robots.cli_info_bad_urdf
           COMMAND unipoint robot info --urdf
                   ${PROJECT_SOURCE_DIR}/tests/robots/testdata/bad/negative_mass.urdf)
  set_tests_properties(robots.cli_info_bad_urdf PROPERTIES PASS_REGULAR_EXPRESSION
    "unipoint: error: .*negative_mass\\.urdf: link 'arm': <inertial><mass value=\"-1\\.5\">")
endif()
