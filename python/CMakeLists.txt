# The Python module `mxkit` (docs/python.md): a package folder build/python/mxkit/ holding __init__.py and
# the compiled _mxkit extension, importable with PYTHONPATH=build/python. On by default when pybind11
# (Debian pybind11-dev, with python3-dev) is found.
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
# Sanitized builds leave it off: an interpreter that is not sanitized cannot load a sanitized extension.
if(pybind11_FOUND AND Python3_FOUND AND NOT MXKIT_SANITIZE AND NOT MXKIT_FUZZ)
  set(MXKIT_PYTHON_DEFAULT ON)
else()
  set(MXKIT_PYTHON_DEFAULT OFF)
endif()
option(MXKIT_PYTHON "Build the Python module mxkit (needs pybind11-dev and python3-dev)" ${MXKIT_PYTHON_DEFAULT})
if(NOT MXKIT_PYTHON)
  return()
endif()
if(NOT pybind11_FOUND OR NOT Python3_FOUND)
  message(FATAL_ERROR "MXKIT_PYTHON is ON but pybind11 or the Python 3 headers were not found (pybind11-dev, python3-dev)")
endif()

set(MXKIT_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)
pybind11_add_module(mxkit_python MODULE _mxkit.cpp)
target_link_libraries(mxkit_python PRIVATE mxkit::mxkit)
set_target_properties(mxkit_python PROPERTIES
  OUTPUT_NAME _mxkit
  LIBRARY_OUTPUT_DIRECTORY ${MXKIT_PYTHON_DIR}/mxkit
  # Installed in <libdir>/python3.X/site-packages/mxkit: libmxkit is three folders up.
  INSTALL_RPATH "$ORIGIN/../../..")
# The pure-Python half sits beside the extension, so that the build tree's folder is the package.
add_custom_command(TARGET mxkit_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/mxkit/__init__.py ${MXKIT_PYTHON_DIR}/mxkit/__init__.py)

set(MXKIT_PYTHON_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages/mxkit"
    CACHE STRING "Where the Python package mxkit is installed, relative to the prefix")
install(TARGETS mxkit_python LIBRARY DESTINATION ${MXKIT_PYTHON_INSTALL_DIR})
install(FILES mxkit/__init__.py DESTINATION ${MXKIT_PYTHON_INSTALL_DIR})

if(MXKIT_BUILD_TESTS)
  add_test(NAME "python: unittest"
           COMMAND ${Python3_EXECUTABLE} -m unittest discover -s ${PROJECT_SOURCE_DIR}/tests/python -t ${PROJECT_SOURCE_DIR}/tests/python -v)
  set_tests_properties("python: unittest" PROPERTIES
    ENVIRONMENT "PYTHONPATH=${MXKIT_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1;MXKIT_TEST_DATA=${PROJECT_SOURCE_DIR}/tests/data")
endif()
