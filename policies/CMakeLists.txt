# unipoint_policies: the only folder that includes libtorch headers, and only in the few .cc files
# listed under TORCH_SOURCES (each costs ~20 s to compile); every public header is torch-free.
find_package(Torch REQUIRED)
set(TORCH_SOURCES torch_runtime.cc networks.cc torch_policies.cc ppo_trainer.cc ppo_loss.cc)
unipoint_library(unipoint_policies
  SOURCES ${TORCH_SOURCES} humanoid_rollout_env.cc network_kind.cc policy.cc train_config.cc training_log.cc running_stats.cc gae.cc learning_curve.cc training_sessions.cc plugin_policy.cc process_policy.cc compute_table.cc unipoint_fast.cc
  PUBLIC_DEPS unipoint_core unipoint_engine
  PRIVATE_DEPS ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json PNG::PNG ${CMAKE_DL_LIBS})
# torch's own headers warn under -Wextra; they are third-party, so mark them SYSTEM
target_include_directories(unipoint_policies SYSTEM PRIVATE ${TORCH_INCLUDE_DIRS})
# the C-ABI header is meant for plug-in authors: include it as "unipoint/policy_plugin.h"
target_include_directories(unipoint_policies PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)

add_subdirectory(examples)
# tests and `unipoint policy info` find the examples through these paths
add_dependencies(unipoint_policies example_linear_policy)
target_compile_definitions(unipoint_policies PUBLIC
  UNIPOINT_EXAMPLE_C_PLUGIN="$<TARGET_FILE:example_linear_policy>"
  UNIPOINT_EXAMPLE_PROCESS_PLUGIN="${CMAKE_CURRENT_SOURCE_DIR}/examples/process/example_linear_policy.py"
  UNIPOINT_EXAMPLE_TORCHSCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/examples/torchscript/example_linear_policy.pt")

# tests/policies/networks_test.cc checks the torch modules directly: give the policies test
# executable (made later, in tests/) torch's headers, and nobody else.
# (a deferred call sees the top-level scope: the values travel as global properties, and torch's
# imported targets are promoted to global so that scope can see them)
get_property(_torch_imported DIRECTORY PROPERTY IMPORTED_TARGETS)
foreach(t IN LISTS _torch_imported)
  get_target_property(_is_global ${t} IMPORTED_GLOBAL)
  if(NOT _is_global)
    set_target_properties(${t} PROPERTIES IMPORTED_GLOBAL TRUE)
  endif()
endforeach()
set_property(GLOBAL PROPERTY UNIPOINT_TORCH_LIBRARIES ${TORCH_LIBRARIES})
set_property(GLOBAL PROPERTY UNIPOINT_TORCH_INCLUDE_DIRS ${TORCH_INCLUDE_DIRS})
function(unipoint_policies_tests_use_torch)
  if(TARGET unipoint_policies_tests)
    get_property(libs GLOBAL PROPERTY UNIPOINT_TORCH_LIBRARIES)
    get_property(dirs GLOBAL PROPERTY UNIPOINT_TORCH_INCLUDE_DIRS)
    target_link_libraries(unipoint_policies_tests PRIVATE ${libs})
    target_include_directories(unipoint_policies_tests SYSTEM PRIVATE ${dirs})
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL unipoint_policies_tests_use_torch)

# The batch-1 Eigen forward (unipoint_fast.cc) is ~2x faster with AVX2 + FMA. Use them when the
# build host has them (the project is built where it runs); a runtime check in torch_policies.cc
# falls back to the torch forward on a CPU without them. Eigen instantiations are shared between
# translation units, so a binary built this way should not be copied to a pre-2013 x86 CPU.
include(CheckCXXSourceRuns)
set(CMAKE_REQUIRED_FLAGS "-mavx2 -mfma")
check_cxx_source_runs("
  #include <immintrin.h>
  int main() {
    if (!__builtin_cpu_supports(\"avx2\") || !__builtin_cpu_supports(\"fma\")) return 1;
    __m256 a = _mm256_set1_ps(1.0f);
    a = _mm256_fmadd_ps(a, a, a);
    return _mm256_cvtss_f32(a) == 2.0f ? 0 : 1;
  }" UNIPOINT_HOST_HAS_AVX2_FMA)
unset(CMAKE_REQUIRED_FLAGS)
if(UNIPOINT_HOST_HAS_AVX2_FMA)
  set_source_files_properties(unipoint_fast.cc PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
  set_source_files_properties(torch_policies.cc PROPERTIES COMPILE_DEFINITIONS UNIPOINT_FAST_AVX2=1)
endif()

set_source_files_properties(compute_table.cc PROPERTIES COMPILE_DEFINITIONS
  UNIPOINT_PAPER_COMPUTE_CSV="${PROJECT_SOURCE_DIR}/benchmarks/reference/paper_compute.csv")
