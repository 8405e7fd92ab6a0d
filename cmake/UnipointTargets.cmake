# Helpers that give every target of ours the same flags.

# Warnings are errors on our own code; third-party headers come in as SYSTEM includes.
set(UNIPOINT_WARNING_FLAGS -Wall -Wextra -Werror)

if(UNIPOINT_SANITIZE)
  set(UNIPOINT_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined
      -fno-omit-frame-pointer)
  add_compile_options(${UNIPOINT_SANITIZE_FLAGS})
  # GCC documents that -fsanitize=address makes -Wmaybe-uninitialized report false positives;
  # they fire inside libtorch's headers here, so that one warning stays a warning under ASan
  list(APPEND UNIPOINT_WARNING_FLAGS -Wno-error=maybe-uninitialized)
  add_link_options(${UNIPOINT_SANITIZE_FLAGS})
endif()

# unipoint_library(NAME SOURCES... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
function(unipoint_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${UNIPOINT_WARNING_FLAGS})
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
endfunction()

# unipoint_test_dir(NAME DIR LIBS...): one GoogleTest executable from every *_test.cc in DIR.
function(unipoint_test_dir name dir)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cc)
  add_executable(${name} ${sources})
  target_compile_options(${name} PRIVATE ${UNIPOINT_WARNING_FLAGS})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    UNIPOINT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    UNIPOINT_TESTDATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/${dir}/testdata")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                       DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 900)
endfunction()
