# engine_io tests: atomic writes, streaming commits, folder fsync, reads.
rlpr_test(engine_io_tests SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/atomic_file_test.cpp DEPS engine_io)
