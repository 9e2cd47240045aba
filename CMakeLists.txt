cmake_minimum_required(VERSION 3.22)
project(vprbench VERSION 0.2.0 LANGUAGES CXX)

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
option(VPRBENCH_WERROR "Treat warnings as errors (CI sets it)" OFF)
# A fresh build is mostly header parsing (OpenCV, nlohmann/json, GoogleTest) on few cores: unity batches for the
# libraries and a precompiled header for the tests cut it by about a third. Turn off to find a missing include
# or for the fastest one-file rebuilds.
option(VPRBENCH_FAST_BUILD "Unity-build the libraries and precompile the tests' common headers" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(VPRBENCH_WERROR)
  add_compile_options(-Werror)
endif()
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

configure_file(src/vprbench/core/version.h.in ${CMAKE_BINARY_DIR}/generated/vprbench/core/version.h)

# The Python module (python/, docs/python.md) links the static module libraries into one shared object, so with
# it on every library is built position-independent. Debian's pybind11, numpy and pytest are packages of
# /usr/bin/python3, which a pyenv or venv python3 earlier in PATH would hide: prefer it unless told otherwise.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
# Off by default in fuzz builds, whose instrumentation is for the fuzz targets alone.
set(VPRBENCH_PYTHON_DEFAULT ${pybind11_FOUND})
if(VPRBENCH_FUZZ)
  set(VPRBENCH_PYTHON_DEFAULT OFF)
endif()
option(VPRBENCH_PYTHON "Build the Python module build/python/vprbench (needs pybind11-dev)" ${VPRBENCH_PYTHON_DEFAULT})
if(VPRBENCH_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "VPRBENCH_PYTHON=ON needs pybind11 (apt-get install pybind11-dev python3-dev)")
  endif()
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

# One static library per module of src/vprbench/, each linking only the modules cmake/modules.cmake allows it
# to use; the layering check fails the configure step on an include that breaks them. Tests live beside
# the code they test as *_test.cc; fuzz targets in fuzz/; benchmarks in bench/.
include(cmake/modules.cmake)
execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -P ${CMAKE_SOURCE_DIR}/cmake/check_layering.cmake
                RESULT_VARIABLE VPRBENCH_LAYERING_RESULT)
if(NOT VPRBENCH_LAYERING_RESULT EQUAL 0)
  message(FATAL_ERROR "fix the includes above (or, if the new dependency is right, cmake/modules.cmake)")
endif()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS cmake/modules.cmake)

# PLplot's CMake package config is broken on Debian (it names files the package does not ship), so go through
# pkg-config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
# libarchive reads .npz files (zip archives of .npy, stored or deflated) for io/npz.cc.
pkg_check_modules(LIBARCHIVE REQUIRED IMPORTED_TARGET libarchive)
# The field's dataset formats: libmatio reads Pittsburgh/Tokyo dbStruct .mat files (v5 and v7.3),
# GeographicLib projects GPS to UTM, Faiss finds the positives within a radius; libcurl downloads the catalogue.
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
pkg_check_modules(GEOGRAPHICLIB REQUIRED IMPORTED_TARGET geographiclib)
pkg_check_modules(LIBCURL REQUIRED IMPORTED_TARGET libcurl)
# SHA-256 of downloads: OpenSSL's libcrypto, which libcurl4-openssl-dev brings (libssl-dev).
pkg_check_modules(LIBCRYPTO REQUIRED IMPORTED_TARGET libcrypto)
find_package(OpenMP REQUIRED)  # Debian's static libfaiss needs it, and its config does not find it
find_package(faiss CONFIG REQUIRED)

# vprbench_module(NAME [LIBS external...]): the module's sources (tests excluded) as vprbench_NAME, linked to
# the modules it may use. A module without sources yet is an interface target.
function(vprbench_module name)
  cmake_parse_arguments(MODULE "" "" "LIBS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS src/vprbench/${name}/*.cc)
  list(FILTER sources EXCLUDE REGEX "_test\\.cc$")
  list(FILTER sources EXCLUDE REGEX "_plugin\\.cc$")  # a plugin is its own shared library (see libtorch below)
  if(sources)
    add_library(vprbench_${name} STATIC ${sources})
    set(scope PUBLIC)
  else()
    add_library(vprbench_${name} INTERFACE)
    set(scope INTERFACE)
  endif()
  target_include_directories(vprbench_${name} ${scope} src ${CMAKE_BINARY_DIR}/generated)
  foreach(dep ${VPRBENCH_ALLOWED_${name}})
    target_link_libraries(vprbench_${name} ${scope} vprbench_${dep})
  endforeach()
  target_link_libraries(vprbench_${name} ${scope} ${MODULE_LIBS})
  if(sources AND VPRBENCH_FAST_BUILD)
    set_target_properties(vprbench_${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  endif()
endfunction()

# vprbench_plugin(NAME SOURCE FOR MODULE LIBS external...): the dlopened plugin libvprbench_NAME.so in the build
# folder, from one source file, linking only LIBS, built as a dependency of MODULE (which loads it). core/plugin_paths
# looks for every plugin in that build folder last (VPRBENCH_PLUGIN_BUILD_DIR).
function(vprbench_plugin name source)
  cmake_parse_arguments(PLUGIN "" "FOR" "LIBS" ${ARGN})
  add_library(vprbench_${name} MODULE ${CMAKE_SOURCE_DIR}/${source})
  set_target_properties(vprbench_${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR} UNITY_BUILD OFF)
  target_include_directories(vprbench_${name} PRIVATE ${CMAKE_SOURCE_DIR}/src)
  target_link_libraries(vprbench_${name} PRIVATE ${PLUGIN_LIBS})
  add_dependencies(vprbench_${PLUGIN_FOR} vprbench_${name})
endfunction()

# OpenCV's imgcodecs is linked only by the plugin libvprbench_imgcodecs.so (io/image_codecs_plugin.cc) and by the
# tests and benchmarks: its ~140 dependent libraries (GDAL, gdcm, OpenEXR, ...) cost every command about 0.15 s of
# start-up, while io/image_codecs.cc decodes the common JPEGs and PNGs itself with libjpeg-turbo and libpng.
set(VPRBENCH_OPENCV_LIBS ${OpenCV_LIBS})
list(REMOVE_ITEM VPRBENCH_OPENCV_LIBS opencv_imgcodecs)
find_package(JPEG REQUIRED)
find_package(PNG REQUIRED)
vprbench_module(core LIBS ${VPRBENCH_OPENCV_LIBS} Threads::Threads ${BLAS_LIBRARIES} ${CMAKE_DL_LIBS})
# Every dlopened plugin is built into this folder: the last place core/plugin_paths looks for one.
target_compile_definitions(vprbench_core PRIVATE VPRBENCH_PLUGIN_BUILD_DIR="${CMAKE_BINARY_DIR}")
vprbench_module(io LIBS ${VPRBENCH_OPENCV_LIBS} PkgConfig::LIBARCHIVE JPEG::JPEG PNG::PNG ${CMAKE_DL_LIBS})
# dlopened at run time (beside the executable, else this build folder), so built with whatever links io.
vprbench_plugin(imgcodecs src/vprbench/io/image_codecs_plugin.cc FOR io LIBS opencv_core opencv_imgcodecs)
# The dataset catalogue is data/datasets.json, embedded at configure time as a raw string literal so that the
# binary needs no data files at run time (re-run when the JSON changes, through CMAKE_CONFIGURE_DEPENDS).
file(READ ${CMAKE_SOURCE_DIR}/data/datasets.json VPRBENCH_DATASETS_JSON)
file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/generated/vprbench/catalogue/datasets_json.h
     CONTENT "#pragma once\n// Generated by CMakeLists.txt from data/datasets.json: do not edit.\nnamespace vprbench::catalogue {\ninline constexpr char kDatasetsJson[] = R\"vprcat(@VPRBENCH_DATASETS_JSON@)vprcat\";\n}\n"
     @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS data/datasets.json)
vprbench_module(catalogue LIBS nlohmann_json::nlohmann_json PkgConfig::LIBARCHIVE PkgConfig::LIBCRYPTO)
# libcurl is linked only by the plugin libvprbench_http.so (catalogue/http_transfer_plugin.cc): its libraries
# (GnuTLS, Kerberos, LDAP, SSH, ...) cost every command about 10 ms of start-up, and only `vprbench download`
# needs them. catalogue/http_fetch.cc dlopens it on the first download.
vprbench_plugin(http src/vprbench/catalogue/http_transfer_plugin.cc FOR catalogue LIBS PkgConfig::LIBCURL)
vprbench_module(dataset LIBS nlohmann_json::nlohmann_json PkgConfig::GEOGRAPHICLIB faiss)
# libmatio and HDF5 (NetVLAD dbStruct .mat files) are linked only by the plugin libvprbench_mat.so
# (dataset/dbstruct_mat_plugin.cc): through HDF5 they bring libcurl, GnuTLS, Kerberos and more, about 10 ms of
# every command's start-up. dataset/dbstruct_mat.cc dlopens it on the first .mat file.
vprbench_plugin(mat src/vprbench/dataset/dbstruct_mat_plugin.cc FOR dataset LIBS PkgConfig::MATIO)
vprbench_module(search LIBS ${BLAS_LIBRARIES} Threads::Threads faiss)
vprbench_module(metrics)
vprbench_module(technique LIBS ${VPRBENCH_OPENCV_LIBS} vl ${BLAS_LIBRARIES})
# ONNX graphs as PyTorch writes them are normalised before OpenCV reads them (technique/cnn/onnx_normalise.cc,
# with libonnx's protobuf classes and shape inference; onnx_fold.cc and onnx_constants.cc fold constants). Its
# headers and definitions go to these files alone.
find_package(Protobuf REQUIRED)
find_package(ONNX CONFIG REQUIRED)
set(VPRBENCH_ONNX_SOURCES ${CMAKE_SOURCE_DIR}/src/vprbench/technique/cnn/onnx_normalise.cc
                          ${CMAKE_SOURCE_DIR}/src/vprbench/technique/cnn/onnx_fold.cc
                          ${CMAKE_SOURCE_DIR}/src/vprbench/technique/cnn/onnx_constants.cc)
set_source_files_properties(${VPRBENCH_ONNX_SOURCES} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON
                            COMPILE_DEFINITIONS "ONNX_NAMESPACE=onnx;ONNX_ML=1")
# CoHOG's gradient rows reproduce OpenCV's rounding step by step: the compiler must not fuse a multiply and an add
# that OpenCV rounds apart (the fused ones are written as fused multiply-add intrinsics).
set_source_files_properties(${CMAKE_SOURCE_DIR}/src/vprbench/technique/cohog/gradient_rows.cc PROPERTIES
                            SKIP_UNITY_BUILD_INCLUSION ON COMPILE_OPTIONS -ffp-contract=off)
# DenseVLAD's dense SIFT kernels: their square roots vectorise only without errno (nothing there reads it).
set_source_files_properties(${CMAKE_SOURCE_DIR}/src/vprbench/technique/densevlad/flat_dense_sift.cc PROPERTIES
                            SKIP_UNITY_BUILD_INCLUSION ON COMPILE_OPTIONS -fno-math-errno)
target_link_libraries(vprbench_technique PRIVATE $<LINK_ONLY:onnx> $<LINK_ONLY:onnx_proto> $<LINK_ONLY:protobuf::libprotobuf>)
# libtorch is optional: found, the torchscript technique runs TorchScript models; absent, it says in one line
# that this build has none. libtorch is never linked into vprbench: it takes about a second to load, which every
# command would pay. It lives in a plugin, libvprbench_torch.so beside the executables (torch_plugin.cc, the only
# file including its slow headers), that torch_model.cc dlopens the first time a torchscript model is loaded.
find_package(Torch QUIET CONFIG)
target_link_libraries(vprbench_technique PUBLIC ${CMAKE_DL_LIBS})
if(Torch_FOUND)
  add_library(vprbench_torch MODULE ${CMAKE_SOURCE_DIR}/src/vprbench/technique/torchscript/torch_plugin.cc)
  set_target_properties(vprbench_torch PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR} UNITY_BUILD OFF)
  target_include_directories(vprbench_torch PRIVATE ${CMAKE_SOURCE_DIR}/src)
  set(VPRBENCH_TORCH_OPTIONS ${TORCH_CXX_FLAGS})
  foreach(dir ${TORCH_INCLUDE_DIRS})
    if(NOT dir STREQUAL "/usr/include")
      list(APPEND VPRBENCH_TORCH_OPTIONS -isystem ${dir})
    endif()
  endforeach()
  target_compile_options(vprbench_torch PRIVATE ${VPRBENCH_TORCH_OPTIONS})
  target_link_libraries(vprbench_torch PRIVATE torch ${OpenCV_LIBS})
  set_source_files_properties(${CMAKE_SOURCE_DIR}/src/vprbench/technique/torchscript/torch_model.cc PROPERTIES
                              COMPILE_DEFINITIONS VPRBENCH_WITH_TORCH=1)
  message(STATUS "libtorch ${Torch_VERSION}: the torchscript technique is built (plugin libvprbench_torch.so)")
else()
  message(STATUS "libtorch not found: the torchscript technique will say so (install libtorch-dev)")
endif()
vprbench_module(results LIBS nlohmann_json::nlohmann_json)
vprbench_module(report LIBS PkgConfig::PLPLOT ${VPRBENCH_OPENCV_LIBS})
vprbench_module(analysis)
vprbench_module(pipeline)

# Everything but the CLI, for benchmarks, fuzz targets and tests.
add_library(vprbench_lib INTERFACE)
target_link_libraries(vprbench_lib INTERFACE vprbench_pipeline vprbench_catalogue)

file(GLOB VPRBENCH_CLI_SOURCES CONFIGURE_DEPENDS src/vprbench/cli/*.cc)
list(FILTER VPRBENCH_CLI_SOURCES EXCLUDE REGEX "_test\\.cc$")
add_executable(vprbench ${VPRBENCH_CLI_SOURCES})
target_link_libraries(vprbench PRIVATE vprbench_pipeline vprbench_catalogue CLI11::CLI11)
set_target_properties(vprbench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# mimalloc, when installed, replaces malloc in the CLI only (not in the libraries or the Python module): it can
# hand out 2 MiB pages, which saves hundreds of thousands of page faults in an evaluation (cli/allocator.h).
find_package(mimalloc 2 CONFIG QUIET)
if(mimalloc_FOUND AND NOT VPRBENCH_SANITIZE AND NOT VPRBENCH_FUZZ)
  target_link_libraries(vprbench PRIVATE mimalloc)
  target_compile_definitions(vprbench PRIVATE VPRBENCH_WITH_MIMALLOC=1)
else()
  message(STATUS "vprbench: mimalloc not found (libmimalloc-dev); the CLI uses glibc malloc")
endif()
if(TARGET vprbench_torch)
  add_dependencies(vprbench vprbench_torch)  # dlopened at run time, so built with the binary
endif()
if(VPRBENCH_FAST_BUILD)
  set_target_properties(vprbench PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
endif()

# Test-only helpers (synthetic results, model writer, fidelity helpers): linked by tests and benchmarks only.
file(GLOB VPRBENCH_TESTING_SOURCES CONFIGURE_DEPENDS src/vprbench/testing/*.cc)
list(FILTER VPRBENCH_TESTING_SOURCES EXCLUDE REGEX "_test\\.cc$")
add_library(vprbench_testing STATIC ${VPRBENCH_TESTING_SOURCES})
target_link_libraries(vprbench_testing PUBLIC vprbench_lib opencv_imgcodecs)  # tests may use cv::imread/imwrite
# The shared/ folder beside the checkout, and the CLI binary that the end-to-end helpers run.
target_compile_definitions(vprbench_testing PRIVATE VPRBENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                                   VPRBENCH_BINARY="$<TARGET_FILE:vprbench>")

if(VPRBENCH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  file(GLOB_RECURSE VPRBENCH_TEST_SOURCES CONFIGURE_DEPENDS src/vprbench/*_test.cc)
  add_executable(vprbench_tests ${VPRBENCH_TEST_SOURCES})
  target_link_libraries(vprbench_tests PRIVATE vprbench_testing GTest::gtest GTest::gtest_main)
  if(TARGET vprbench_torch)
    add_dependencies(vprbench_tests vprbench_torch)
  endif()
  target_compile_definitions(vprbench_tests PRIVATE
    VPRBENCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    VPRBENCH_BINARY="$<TARGET_FILE:vprbench>")
  add_dependencies(vprbench_tests vprbench)
  if(VPRBENCH_FAST_BUILD)
    # Test files are not unity-built: their file-local helpers share names (error_of, make, ...).
    target_precompile_headers(vprbench_tests PRIVATE <gtest/gtest.h> <nlohmann/json.hpp> <opencv2/core.hpp>
                              <filesystem> <string> <vector>)
  endif()
  include(GoogleTest)
  gtest_discover_tests(vprbench_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
  # The layering check passes on this tree, and fails, naming the file and the rule, on a backward include.
  add_test(NAME ModuleLayering.TreeFollowsTheRules
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -P ${CMAKE_SOURCE_DIR}/cmake/check_layering.cmake)
  add_test(NAME ModuleLayering.BackwardIncludeFails
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -P ${CMAKE_SOURCE_DIR}/cmake/test_layering_check.cmake)
endif()

# import vprbench: build/python/vprbench (python/CMakeLists.txt); its pytest suite runs under ctest.
if(VPRBENCH_PYTHON)
  add_subdirectory(python)
endif()

if(VPRBENCH_BUILD_BENCH)
  add_subdirectory(bench)
endif()

# libFuzzer targets need clang; see fuzz/README.md.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_subdirectory(fuzz)
endif()
