# ENGINEERS WORKING IN PARALLEL: read /work/main/.notes/PARALLEL_WORK.md FIRST (own build folder,
# commit only your own paths with `git commit -- <paths>`, never `git add -A`, report by 06:30 UTC).
# unipoint_policies: the only folder that includes libtorch headers.
find_package(Torch REQUIRED)
unipoint_library(unipoint_policies
  SOURCES torch_runtime.cc
  PUBLIC_DEPS unipoint_core
  PRIVATE_DEPS ${TORCH_LIBRARIES})
# torch's own headers warn under -Wextra; they are third-party, so mark them SYSTEM
target_include_directories(unipoint_policies SYSTEM PRIVATE ${TORCH_INCLUDE_DIRS})
