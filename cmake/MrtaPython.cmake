# Finds what the Python module (python/) needs: pybind11 and a Python 3 with
# its headers and NumPy. Sets MRTA_PYTHON_AVAILABLE. The interpreter is
# Python3_EXECUTABLE if given, else the first of `python3` on PATH and
# /usr/bin/python3 that imports numpy: a pyenv or venv python3 ahead on PATH
# may lack Debian's python3-numpy, which the module and its tests import.
if(NOT Python3_EXECUTABLE)
  find_program(mrta_path_python3 python3 NO_CACHE)
  foreach(candidate IN ITEMS ${mrta_path_python3} /usr/bin/python3)
    execute_process(COMMAND ${candidate} -c "import numpy" RESULT_VARIABLE numpy_missing OUTPUT_QUIET ERROR_QUIET)
    if(numpy_missing EQUAL 0)
      set(Python3_EXECUTABLE ${candidate} CACHE FILEPATH "The Python the module is built for and tested with")
      break()
    endif()
  endforeach()
endif()
set(MRTA_PYTHON_AVAILABLE OFF)
if(Python3_EXECUTABLE)
  find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
  if(Python3_FOUND)
    find_package(pybind11 2.10 CONFIG QUIET)
    if(pybind11_FOUND)
      set(MRTA_PYTHON_AVAILABLE ON)
    endif()
  endif()
endif()
