cmake_minimum_required(VERSION 3.24)
project(rlpr-lab VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(RLPR_WERROR "Treat warnings as errors" OFF)
option(RLPR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(RLPR_BUILD_TESTS "Build the tests" ON)
option(RLPR_BUILD_BENCH "Build the benchmarks" ON)
option(RLPR_SANITIZE_THREAD "Build with ThreadSanitizer" OFF)
option(RLPR_FUZZ "Build the libFuzzer targets (clang only; instruments everything)" OFF)
# Only base, rl, engine_map, engine_sim, lab_train and the determinism check: the libraries it
# needs and none that pass std types through a libstdc++-built API (libc++ build, preset libcxx).
option(RLPR_DETERMINISM_ONLY "Build only the determinism check and what it links" OFF)

include(cmake/rlpr.cmake)
include(GNUInstallDirs)

# The data folder (maps/, experiments/): installed as share/rlpr-lab, found by the program
# relative to its own folder; in the build tree the file rlpr-lab-data next to the binary names
# the source tree instead (app/lab/data_dir.h, README.md "Install").
set(RLPR_INSTALL_DATA_DIR ${CMAKE_INSTALL_DATADIR}/rlpr-lab)
file(RELATIVE_PATH RLPR_INSTALL_DATA_REL /prefix/${CMAKE_INSTALL_BINDIR}
  /prefix/${RLPR_INSTALL_DATA_DIR})
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/rlpr-lab-data CONTENT "${PROJECT_SOURCE_DIR}\n")

# rlpr_paths.h: the source and binary trees, for the few files that need them.
configure_file(cmake/rlpr_paths.h.in ${PROJECT_BINARY_DIR}/generated/rlpr_paths.h @ONLY)
include_directories(${PROJECT_BINARY_DIR}/generated)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(box2d REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PNG REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
if(NOT RLPR_DETERMINISM_ONLY)
  find_package(CLI11 REQUIRED)
  find_package(glfw3 REQUIRED)
  find_package(assimp REQUIRED)
  set(OpenGL_GL_PREFERENCE GLVND)
  find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
  pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
endif()

# Version string recorded in every run folder.
set(RLPR_VERSION "${PROJECT_VERSION}")

add_subdirectory(base)
add_subdirectory(rl)
add_subdirectory(engine)
add_subdirectory(app)
if(RLPR_DETERMINISM_ONLY)
  enable_testing()
  add_subdirectory(tests/determinism)
  return()
endif()
include(cmake/install.cmake)

if(RLPR_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
if(RLPR_FUZZ)
  add_subdirectory(fuzz)
endif()
if(RLPR_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
