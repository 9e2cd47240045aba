# The Python module: build/python/vprbench/ holds _vprbench*.so (the C++ engine through pybind11) beside the
# pure-Python package (vprbench/__init__.py, the .pyi stubs), so that `PYTHONPATH=build/python python3` imports
# it from the repository root; setup.py packages the same folder for pip (docs/python.md).
file(GLOB VPRBENCH_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
# NO_EXTRAS: no LTO over the static libraries (slow, and nothing to gain across a Python call).
pybind11_add_module(_vprbench MODULE NO_EXTRAS ${VPRBENCH_PYTHON_SOURCES})
target_link_libraries(_vprbench PRIVATE vprbench_lib)
if(TARGET vprbench_torch)
  add_dependencies(_vprbench vprbench_torch)  # torchscript: dlopens it from the build folder
endif()
target_include_directories(_vprbench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
set(VPRBENCH_PYTHON_PACKAGE ${CMAKE_BINARY_DIR}/python/vprbench)
set_target_properties(_vprbench PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${VPRBENCH_PYTHON_PACKAGE}
                                           CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# The pure-Python files are copied at configure time; editing one re-runs the configure step.
file(GLOB VPRBENCH_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/vprbench/*)
foreach(file ${VPRBENCH_PYTHON_FILES})
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${VPRBENCH_PYTHON_PACKAGE}/${name} COPYONLY)
endforeach()

if(VPRBENCH_BUILD_TESTS)
  # pytest (Debian's python3-pytest) runs python/tests against this build; where it is missing the test is
  # reported as skipped, with the reason in its output.
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest, numpy" RESULT_VARIABLE VPRBENCH_PYTEST_MISSING
                  OUTPUT_QUIET ERROR_QUIET)
  if(VPRBENCH_PYTEST_MISSING)
    add_test(NAME Python.pytest COMMAND ${CMAKE_COMMAND} -E echo
             "skipping the Python tests: ${Python_EXECUTABLE} has no pytest or numpy (apt-get install python3-pytest)")
    set_tests_properties(Python.pytest PROPERTIES SKIP_REGULAR_EXPRESSION "skipping the Python tests")
  else()
    add_test(NAME Python.pytest COMMAND ${Python_EXECUTABLE} -m pytest -q -rs -p no:cacheprovider
                                        ${CMAKE_CURRENT_SOURCE_DIR}/tests WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
    set_tests_properties(Python.pytest PROPERTIES TIMEOUT 900 ENVIRONMENT
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python;VPRBENCH_BINARY=$<TARGET_FILE:vprbench>;VPRBENCH_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
  endif()
endif()
