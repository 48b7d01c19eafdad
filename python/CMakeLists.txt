# The Python module (docs/python.md): the pybind11 extension _mrta and the
# pure-Python package python/mrta/, both in ${CMAKE_BINARY_DIR}/python/mrta,
# so that PYTHONPATH=build/python makes `import mrta` work.
set(MRTA_PYTHON_PACKAGE ${CMAKE_BINARY_DIR}/python/mrta)
file(GLOB MRTA_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(_mrta NO_EXTRAS ${MRTA_BINDING_SOURCES})
target_link_libraries(_mrta PRIVATE mrta_cli)
set_target_properties(_mrta PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${MRTA_PYTHON_PACKAGE})

# The package's .py files are copied at configure time (an edited one is copied again by the next build).
file(GLOB MRTA_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mrta/*.py)
foreach(file IN LISTS MRTA_PYTHON_FILES)
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${MRTA_PYTHON_PACKAGE}/${name} COPYONLY)
endforeach()

# pytest (tests/python/) as one CTest case; exit code 5 (no test collected) is reported as skipped.
if(MRTA_BUILD_TESTS)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE pytest_missing OUTPUT_QUIET ERROR_QUIET)
  if(NOT pytest_missing EQUAL 0)
    message(WARNING "pytest is not importable by ${Python3_EXECUTABLE}: the Python tests are not registered (apt-get install python3-pytest)")
  else()
    add_test(NAME python.pytest
             COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_BINARY_DIR}/python PYTHONDONTWRITEBYTECODE=1
                     MRTA_CLI_PATH=$<TARGET_FILE:mrta>
                     MRTA_SOURCE_DIR=${PROJECT_SOURCE_DIR}
                     ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
    set_tests_properties(python.pytest PROPERTIES SKIP_RETURN_CODE 5 TIMEOUT 300)
  endif()
endif()
