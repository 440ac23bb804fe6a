# base tests: the project's random draws.
rlpr_test(base_tests SOURCES random_test.cpp DEPS base LABELS determinism)
