# One GoogleTest executable per source folder: tests/<folder>/*_test.cc -> unipoint_<folder>_tests,
# linked against unipoint_<folder>; tests/<folder>/<unit>_test.cc mirrors <folder>/<unit>.cc.
# Folders join automatically once their library target and test folder exist.
foreach(folder core terrains robots sensors engine render policies benchmarks)
  if(TARGET unipoint_${folder} AND IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${folder})
    unipoint_test_dir(unipoint_${folder}_tests ${folder} unipoint_${folder})
  endif()
endforeach()
# tests/policies/learning_curve_test.cc decodes learning_curve.png with libpng itself
if(TARGET unipoint_policies_tests)
  target_link_libraries(unipoint_policies_tests PRIVATE PNG::PNG)
endif()

# core/mpi_comm under a real launcher: 2 ranks (more than this machine's cores is fine with
# --oversubscribe). CI runs as root, which OpenMPI refuses unless told it is intended.
if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE)
  add_executable(mpi_comm_ranks core/mpi_comm_ranks_main.cc)
  target_compile_options(mpi_comm_ranks PRIVATE ${UNIPOINT_WARNING_FLAGS})
  target_link_libraries(mpi_comm_ranks PRIVATE unipoint_core)
  add_test(NAME core.mpi_comm_ranks_2
           COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe
                   $<TARGET_FILE:mpi_comm_ranks> 2)
  # OpenMPI's dlopen'ed components leak at MPI_Finalize from frames LSan cannot name (the
  # modules are closed by then), so no suppression by library can match: under the sanitizers
  # these ranks check addresses and UB but not leaks
  set(UNIPOINT_MPI_TEST_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  if(UNIPOINT_SANITIZE)
    list(APPEND UNIPOINT_MPI_TEST_ENV
         "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:detect_stack_use_after_return=1")
  endif()
  set_tests_properties(core.mpi_comm_ranks_2 PROPERTIES TIMEOUT 120
    ENVIRONMENT "${UNIPOINT_MPI_TEST_ENV}"
    FAIL_REGULAR_EXPRESSION "FAILED")
endif()

# `mpirun -np 2 unipoint bench` writes the same bytes as one process (tables, report, figures)
if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE AND TARGET unipoint)
  add_test(NAME benchmarks.mpi_bench_2_ranks_equals_1_process
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/mpi_bench_equal.sh
                   $<TARGET_FILE:unipoint> ${MPIEXEC_EXECUTABLE}
                   ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/testdata/mpi_tiny.yaml
                   ${CMAKE_CURRENT_BINARY_DIR}/mpi_bench)
  set_tests_properties(benchmarks.mpi_bench_2_ranks_equals_1_process PROPERTIES TIMEOUT 600
    ENVIRONMENT "${UNIPOINT_MPI_TEST_ENV}"
    FAIL_REGULAR_EXPRESSION "FAILED")
endif()

# `mpirun -np 2 unipoint train`: two ranks train one policy (gradients averaged, weights checked)
if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE AND TARGET unipoint)
  add_test(NAME policies.mpi_train_2_ranks
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/policies/mpi_train.sh
                   $<TARGET_FILE:unipoint> ${MPIEXEC_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/mpi_train)
  set_tests_properties(policies.mpi_train_2_ranks PROPERTIES TIMEOUT 600
    ENVIRONMENT "${UNIPOINT_MPI_TEST_ENV}"
    FAIL_REGULAR_EXPRESSION "FAILED")
endif()

# `mpirun -np 2 unipoint train` with n environments per rank == one process with 2n, to a
# tolerance (checkpoint outputs via policy_ckpt_diff, first log row)
if(MPI_CXX_FOUND AND MPIEXEC_EXECUTABLE AND TARGET unipoint AND TARGET unipoint_policies)
  add_executable(policy_ckpt_diff policies/policy_ckpt_diff_main.cc)
  target_compile_options(policy_ckpt_diff PRIVATE ${UNIPOINT_WARNING_FLAGS})
  target_link_libraries(policy_ckpt_diff PRIVATE unipoint_policies)
  add_test(NAME policies.mpi_train_2_ranks_equals_1_process
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/policies/mpi_train_equal.sh
                   $<TARGET_FILE:unipoint> ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:policy_ckpt_diff>
                   ${CMAKE_CURRENT_BINARY_DIR}/mpi_train_equal)
  set_tests_properties(policies.mpi_train_2_ranks_equals_1_process PROPERTIES TIMEOUT 600
    ENVIRONMENT "${UNIPOINT_MPI_TEST_ENV}"
    FAIL_REGULAR_EXPRESSION "FAILED")
endif()
