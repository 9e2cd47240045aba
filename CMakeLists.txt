cmake_minimum_required(VERSION 3.22)
project(vprbench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# ccache, when installed, shares object files between build folders (its base_dir makes paths relative).
find_program(VPRBENCH_CCACHE ccache)
if(VPRBENCH_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${VPRBENCH_CCACHE})
endif()

option(VPRBENCH_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(VPRBENCH_BUILD_TESTS "Build the test suite" ON)
option(VPRBENCH_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(VPRBENCH_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; instruments everything)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
if(VPRBENCH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(VPRBENCH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "VPRBENCH_FUZZ=ON needs clang: CXX=clang++-14 cmake ... (see fuzz/README.md)")
  endif()
  # Coverage feedback for libFuzzer reaches into the library; sanitizer reports abort so they count as crashes.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs objdetect dnn)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(BLAS REQUIRED)

# Every module under src/vprbench/ (except cli/) is compiled into one library. Tests live beside the
# code they test as *_test.cc; fuzz targets in fuzz/; benchmarks in bench/.
file(GLOB_RECURSE VPRBENCH_SOURCES CONFIGURE_DEPENDS src/vprbench/*.cc)
list(FILTER VPRBENCH_SOURCES EXCLUDE REGEX "_test\\.cc$")
list(FILTER VPRBENCH_SOURCES EXCLUDE REGEX "/cli/")
list(FILTER VPRBENCH_SOURCES EXCLUDE REGEX "/testing/")  # vprbench_testing, below

configure_file(src/vprbench/core/version.h.in ${CMAKE_BINARY_DIR}/generated/vprbench/core/version.h)

add_library(vprbench_lib STATIC ${VPRBENCH_SOURCES})
target_include_directories(vprbench_lib PUBLIC src ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(vprbench_lib PUBLIC ${OpenCV_LIBS} nlohmann_json::nlohmann_json Threads::Threads ${BLAS_LIBRARIES})
target_link_libraries(vprbench_lib PUBLIC vl)
# Plots for the report (issue 4). PLplot's CMake package config is broken on Debian (it names files the
# package does not ship), so go through pkg-config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
target_link_libraries(vprbench_lib PUBLIC PkgConfig::PLPLOT)

file(GLOB VPRBENCH_CLI_SOURCES CONFIGURE_DEPENDS src/vprbench/cli/*.cc)
list(FILTER VPRBENCH_CLI_SOURCES EXCLUDE REGEX "_test\\.cc$")
add_executable(vprbench ${VPRBENCH_CLI_SOURCES})
target_link_libraries(vprbench PRIVATE vprbench_lib CLI11::CLI11)
set_target_properties(vprbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# Helpers for the tests and the benchmarks only (src/vprbench/testing/: shared/ lookup, temporary folders,
# fidelity comparisons, model files with random weights), kept out of vprbench_lib. No GTest here: its one
# use is inside the VPRBENCH_REQUIRE_SHARED macro, which only tests expand.
if(VPRBENCH_BUILD_TESTS OR VPRBENCH_BUILD_BENCH)
  add_library(vprbench_testing STATIC src/vprbench/testing/model_writer.cc)
  target_link_libraries(vprbench_testing PUBLIC vprbench_lib)
endif()

if(VPRBENCH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB_RECURSE VPRBENCH_TEST_SOURCES CONFIGURE_DEPENDS src/vprbench/*_test.cc)
  add_executable(vprbench_tests ${VPRBENCH_TEST_SOURCES})
  target_link_libraries(vprbench_tests PRIVATE vprbench_testing vprbench_lib GTest::gtest GTest::gtest_main)
  target_compile_definitions(vprbench_tests PRIVATE
    VPRBENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    VPRBENCH_BINARY="$<TARGET_FILE:vprbench>")
  add_dependencies(vprbench_tests vprbench)
  include(GoogleTest)
  gtest_discover_tests(vprbench_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
endif()

if(VPRBENCH_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# libFuzzer targets need clang; see fuzz/README.md.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_subdirectory(fuzz)
endif()
