# The determinism check: a program without GoogleTest (so that the libc++ build, preset libcxx,
# can link it) that holds every compiler and standard library to the pins of
# tests/determinism/pins.h (docs/reliability.md, "Determinism across standard libraries").
add_executable(determinism_check determinism_check.cpp)
target_link_libraries(determinism_check PRIVATE lab_train rlpr_warnings)
rlpr_test_timeout(rlpr_determinism_timeout "determinism")
add_test(NAME DeterminismCheck COMMAND determinism_check WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(DeterminismCheck PROPERTIES LABELS determinism
  TIMEOUT ${rlpr_determinism_timeout})
