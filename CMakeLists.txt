cmake_minimum_required(VERSION 3.25)
project(hmadem VERSION 0.1.0 DESCRIPTION "DEM compaction of hot-mix asphalt" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HMADEM_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(HMADEM_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(HMADEM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HMADEM_BUILD_BENCH "Build the Google Benchmark kernels" ON)
option(HMADEM_BUILD_PYTHON "Build the Python module (pybind11-dev) into build/<preset>/python" ON)
option(HMADEM_FUZZ "Build the reader fuzz harnesses with libFuzzer (clang; the debug preset)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(Ceres REQUIRED)
find_package(OpenMP REQUIRED)

# The libraries also link into the Python module (a shared object). GCC's semantic interposition
# is turned off so that position-independent code inlines as the executables' code does.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# Compile options every hmadem target shares.
add_library(hmadem_options INTERFACE)
target_compile_options(hmadem_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion)
# GCC 12 reports false -Wrestrict warnings inside libstdc++ string code at -O3 (GCC bug 105651).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(hmadem_options INTERFACE -Wno-restrict -fno-semantic-interposition)
endif()
if(HMADEM_WERROR)
  target_compile_options(hmadem_options INTERFACE -Werror)
endif()
if(HMADEM_SANITIZE)
  # Every undefined-behaviour finding stops the program, so that a test cannot pass over one.
  target_compile_options(hmadem_options INTERFACE -fsanitize=address,undefined
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(hmadem_options INTERFACE -fsanitize=address,undefined)
endif()
if(HMADEM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HMADEM_FUZZ needs clang (libFuzzer): use the debug preset")
  endif()
  # Coverage for libFuzzer in the readers only (tests/fuzz/coverage_allowlist.txt), so that the
  # engine's hot loops, which the test suite runs in this same build, stay uninstrumented.
  target_compile_options(hmadem_options INTERFACE -fsanitize=fuzzer-no-link
    -fsanitize-coverage-allowlist=${PROJECT_SOURCE_DIR}/tests/fuzz/coverage_allowlist.txt)
endif()
# The commit the program is built from (reports and summaries name it); refreshed when HEAD moves.
find_package(Git QUIET)
set(HMADEM_COMMIT "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty --abbrev=10
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE git_describe
                  RESULT_VARIABLE git_failed OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --absolute-git-dir
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE git_dir
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT git_failed AND git_describe)
    set(HMADEM_COMMIT ${git_describe})
  endif()
  if(git_dir AND EXISTS ${git_dir}/logs/HEAD)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${git_dir}/logs/HEAD)
  endif()
endif()
configure_file(${PROJECT_SOURCE_DIR}/src/hmadem/core/version.hpp.in
               ${PROJECT_BINARY_DIR}/generated/hmadem/core/version.hpp @ONLY)
target_include_directories(hmadem_options INTERFACE ${PROJECT_SOURCE_DIR}/src
                                                    ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(hmadem_options INTERFACE Eigen3::Eigen fmt::fmt OpenMP::OpenMP_CXX)

add_subdirectory(src)
add_subdirectory(app)
if(HMADEM_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(HMADEM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HMADEM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
