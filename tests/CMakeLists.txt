# One GoogleTest executable per source folder; tests/<folder>/<unit>_test.cc mirrors <folder>/<unit>.cc.
unipoint_test_dir(unipoint_core_tests core unipoint_core)
