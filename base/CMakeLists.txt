# base: header-only utilities of the standard library alone that every layer may use (the
# project's random draws). Includes no other folder of the repository.
add_library(base INTERFACE)
target_include_directories(base INTERFACE ${PROJECT_SOURCE_DIR})
