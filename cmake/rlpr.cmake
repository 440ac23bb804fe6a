# Shared compile settings and helpers for every rlpr-lab target.
add_library(rlpr_warnings INTERFACE)
target_compile_options(rlpr_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion $<$<BOOL:${RLPR_WERROR}>:-Werror>
  # GCC 12 reports false -Wrestrict positives inside std::string at -O3 (GCC bug 105329).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(RLPR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
# Programs the sanitizer build runs under Xvfb (GLX) start with LD_PRELOAD=${RLPR_X_TEST_PRELOAD}
# (RLPR_X_TEST_ENV: the `env` command that does so). GLX loads
# Mesa's driver with dlopen and unloads it when the window closes, before LeakSanitizer looks;
# what the driver still holds then has no module name scripts/lsan.supp could match, only
# "<unknown module>". Preloaded (after the ASan runtime, which must come first), the driver stays
# mapped to the end and its memory stays reachable. Empty in other builds.
set(RLPR_X_TEST_PRELOAD "")
set(RLPR_X_TEST_ENV "")
if(RLPR_SANITIZE)
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
    OUTPUT_VARIABLE rlpr_asan_runtime OUTPUT_STRIP_TRAILING_WHITESPACE)
  find_file(RLPR_GL_DRIVER swrast_dri.so PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/dri
    /usr/lib64/dri /usr/lib/dri NO_DEFAULT_PATH)
  if(RLPR_GL_DRIVER AND EXISTS "${rlpr_asan_runtime}")
    set(RLPR_X_TEST_PRELOAD "${rlpr_asan_runtime} ${RLPR_GL_DRIVER}")
    set(RLPR_X_TEST_ENV env "LD_PRELOAD=${RLPR_X_TEST_PRELOAD}")
  endif()
endif()
if(RLPR_SANITIZE_THREAD)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(RLPR_FUZZ)
  # Coverage instrumentation for libFuzzer in every library; the fuzz targets link the runtime.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# rlpr_library(NAME SOURCES ... DEPS ...): a static library with the repo root on the include path.
function(rlpr_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PUBLIC ${ARG_DEPS} PRIVATE rlpr_warnings)
endfunction()

# Per-test CTest TIMEOUT (seconds) by label, scaled for the sanitizer builds (slower by 2-15x):
# a hang fails its test instead of stalling CI. Not a speed check: the limits are far above the
# times the tests take.
set(RLPR_TEST_TIMEOUT_SCALE 1 CACHE STRING "Factor on every test's CTest TIMEOUT")
function(rlpr_test_timeout out labels)
  set(t 300)
  if("cli" IN_LIST labels OR "xvfb" IN_LIST labels)
    set(t 600)
  endif()
  if("slow" IN_LIST labels)
    set(t 3600)
  endif()
  math(EXPR t "${t} * ${RLPR_TEST_TIMEOUT_SCALE}")
  set(${out} ${t} PARENT_SCOPE)
endfunction()

# How a test program's own sources compile. They mostly call the libraries under test, which keep
# their build type's optimisation: in Release the test sources take -O1 instead of -O3, and
# GoogleTest with the standard headers most tests include is precompiled once for all test
# programs (RLPR_TEST_PCH; the header is built by rlpr_test_pch, whose flags the tests share).
# Together they cut the CPU of compiling the tests by about a third (docs/reliability.md, "Build
# time of the tests").
option(RLPR_TEST_PCH "Precompile GoogleTest and common standard headers for the test programs" ON)
function(rlpr_test_compile_settings name)
  # GCC 12 at -O1 reports false -Warray-bounds, -Wstringop-overflow and -Wstringop-overread
  # inside std::string's inlined copies (the family of the -Wrestrict false positives above);
  # the sanitizer pass checks bounds at run time.
  set(release_flags -O1)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    list(APPEND release_flags -Wno-array-bounds -Wno-stringop-overflow -Wno-stringop-overread)
  endif()
  target_compile_options(${name} PRIVATE "$<$<CONFIG:Release>:${release_flags}>")
endfunction()

# The target that builds the tests' precompiled header (an object library of one empty source).
function(rlpr_test_pch_target)
  if(NOT RLPR_TEST_PCH OR TARGET rlpr_test_pch)
    return()
  endif()
  set(src ${CMAKE_BINARY_DIR}/generated/rlpr_test_pch.cpp)
  file(CONFIGURE OUTPUT ${src} CONTENT "// Source of the tests' precompiled header.\n")
  add_library(rlpr_test_pch OBJECT ${src})
  target_link_libraries(rlpr_test_pch PRIVATE GTest::gtest rlpr_warnings)
  rlpr_test_compile_settings(rlpr_test_pch)
  target_precompile_headers(rlpr_test_pch PRIVATE <gtest/gtest.h> <algorithm> <array> <cmath>
    <cstdlib> <filesystem> <fstream> <map> <random> <sstream> <string> <vector>)
endfunction()

# rlpr_test(NAME SOURCES ... DEPS ... [LABELS ...]): a GoogleTest binary, discovered by CTest.
function(rlpr_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  rlpr_test_pch_target()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest_main rlpr_warnings)
  rlpr_test_compile_settings(${name})
  if(RLPR_TEST_PCH)
    target_precompile_headers(${name} REUSE_FROM rlpr_test_pch)
  endif()
  set(labels ${ARG_LABELS})
  if(NOT labels)
    set(labels unit)
  endif()
  rlpr_test_timeout(timeout "${labels}")
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PROPERTIES LABELS "${labels}" TIMEOUT ${timeout} DISCOVERY_TIMEOUT 60)
endfunction()
