# engine_io tests: atomic writes, streaming commits, folder fsync, reads.
rlpr_test(engine_io_tests SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/atomic_file_test.cpp DEPS engine_io)
# The order of the system calls (file fsync, rename, folder fsync), seen through strace.
add_test(NAME engine_io_durable_write_trace
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/durable_write_trace_test.sh $<TARGET_FILE:engine_io_tests>)
rlpr_test_timeout(trace_timeout "unit")
set_tests_properties(engine_io_durable_write_trace PROPERTIES LABELS unit TIMEOUT ${trace_timeout}
  SKIP_RETURN_CODE 77)
