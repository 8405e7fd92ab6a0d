# One GoogleTest executable per source folder: tests/<folder>/*_test.cc -> unipoint_<folder>_tests,
# linked against unipoint_<folder>; tests/<folder>/<unit>_test.cc mirrors <folder>/<unit>.cc.
# Folders join automatically once their library target and test folder exist.
foreach(folder core terrains robots sensors engine policies benchmarks)
  if(TARGET unipoint_${folder} AND IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${folder})
    unipoint_test_dir(unipoint_${folder}_tests ${folder} unipoint_${folder})
  endif()
endforeach()
