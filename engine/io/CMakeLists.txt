# engine_io: whole-file reads and durable atomic writes (temporary file, fsync, rename, folder
# fsync) for every writer of the tree. Standard library and POSIX only.
rlpr_library(engine_io SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/atomic_file.cpp DEPS)
