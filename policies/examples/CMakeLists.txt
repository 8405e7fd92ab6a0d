# Example plug-ins, built with the project so CI compiles and tests them (tests/policies).
# The C plug-in is plain C99 against policies/include/unipoint/policy_plugin.h only: no libtorch,
# no project library. Strict IEEE float evaluation (no FMA contraction) keeps its results equal,
# bit for bit, to the other two examples' on the test inputs.
add_library(example_linear_policy MODULE c_plugin/example_linear_policy.c)
target_include_directories(example_linear_policy PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../include)
set_target_properties(example_linear_policy PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON
                      PREFIX "lib")
target_compile_options(example_linear_policy PRIVATE -Wall -Wextra -Werror -ffp-contract=off)
