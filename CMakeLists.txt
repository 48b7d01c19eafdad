cmake_minimum_required(VERSION 3.25)
project(mrta VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Learning multi-robot task allocation with deep reinforcement learning")
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MRTA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MRTA_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MRTA_BUILD_BENCHMARKS "Build the Google Benchmark microbenchmarks" ON)
option(MRTA_WERROR "Treat warnings as errors" OFF)
option(MRTA_FUZZ "Build tests/fuzz as libFuzzer targets (clang only; add MRTA_SANITIZE for ASan and UBSan)" OFF)
set(MRTA_FUZZ_SECONDS 0 CACHE STRING "With MRTA_FUZZ: CTest fuzzes each target for this many seconds (0: only replay its corpus)")
include(cmake/MrtaPython.cmake)
# Off by default under the sanitizers: an instrumented extension only loads into
# Python with the sanitizer runtime preloaded (LD_PRELOAD), and CI's time is short.
set(mrta_python_default ${MRTA_PYTHON_AVAILABLE})
if(MRTA_SANITIZE)
  set(mrta_python_default OFF)
endif()
option(MRTA_PYTHON "Build the Python module (python/; needs pybind11, Python 3 headers and NumPy)" ${mrta_python_default})
if(MRTA_PYTHON AND NOT MRTA_PYTHON_AVAILABLE)
  message(FATAL_ERROR "MRTA_PYTHON is ON but pybind11, the Python 3 headers or NumPy were not found")
endif()

# Data-parallel training and bench suites over MPI (docs/scale-out.md). Off by
# default under the sanitizers: OpenMPI's own allocations read as leaks there.
find_package(MPI COMPONENTS CXX QUIET)
set(mrta_mpi_default ${MPI_CXX_FOUND})
if(MRTA_SANITIZE)
  set(mrta_mpi_default OFF)
endif()
option(MRTA_MPI "Spread mrta train and mrta bench over MPI ranks (needs an MPI, e.g. libopenmpi-dev)" ${mrta_mpi_default})
if(MRTA_MPI AND NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "MRTA_MPI is ON but no MPI was found (install libopenmpi-dev)")
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(NLopt REQUIRED)
find_package(box2d REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)

add_compile_options(-Wall -Wextra -pedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports -Wrestrict inside libstdc++ for ordinary std::string
  # concatenation at -O2 (GCC bug 105329, fixed in 13): a false positive.
  add_compile_options(-Wno-restrict)
endif()
include(cmake/TargetArch.cmake)
if(MRTA_WERROR)
  add_compile_options(-Werror)
endif()
if(MRTA_SANITIZE)
  # Both sanitizers abort on the first report so CI cannot pass over one.
  # -g1 (after the build type's -g) keeps the line tables a report needs and
  # drops the full debug info, which costs a third of the build's time.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

if(MRTA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MRTA_FUZZ needs clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  # Coverage for libFuzzer in every object; only the fuzz targets link its runtime.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# One library with every module; each folder owns its sources (see docs/architecture.md).
# Globs keep "add a file" a one-step change; CONFIGURE_DEPENDS re-globs on every build.
set(MRTA_MODULES env env/rollout distributed plots solvers agents learners)
if(MRTA_MPI)
  list(APPEND MRTA_MODULES distributed/mpi)
endif()
set(MRTA_SOURCES)
foreach(module IN LISTS MRTA_MODULES)
  file(GLOB module_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${module}/*.cpp)
  list(APPEND MRTA_SOURCES ${module_sources})
endforeach()
add_library(mrta_core STATIC ${MRTA_SOURCES})
add_library(mrta::mrta ALIAS mrta_core)
# Installed, the headers keep their module folders under include/mrta (`#include "agents/agent.hpp"`).
target_include_directories(mrta_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/mrta>)
if(NOT mrta_arch STREQUAL "none")
  # A program built against the installed library must see Eigen's types as the library does
  # (their alignment follows the instruction set), so it compiles for the same one.
  target_compile_options(mrta_core INTERFACE $<INSTALL_INTERFACE:-march=${mrta_arch}>)
endif()
# Eigen's matrix products take their packing scratch from the heap above this
# size; 1 MiB keeps forward/backward of the default agents allocation-free.
target_compile_definitions(mrta_core PUBLIC EIGEN_STACK_ALLOCATION_LIMIT=1048576)
# Shipped models are found by name here unless MRTA_MODELS says otherwise.
target_compile_definitions(mrta_core PRIVATE MRTA_DEFAULT_MODELS="${PROJECT_SOURCE_DIR}/models")
target_link_libraries(mrta_core PUBLIC Eigen3::Eigen NLopt::nlopt box2d::box2d
                      nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)
if(MRTA_MPI)
  target_link_libraries(mrta_core PUBLIC MPI::MPI_CXX)
  target_compile_definitions(mrta_core PUBLIC MRTA_MPI)
endif()

# The subcommands live in a library of their own so tests can call them without
# a process; `mrta bench`'s suites (benchmarks/suite/) are part of it.
file(GLOB MRTA_CLI_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cli/*.cpp ${PROJECT_SOURCE_DIR}/benchmarks/suite/*.cpp)
list(REMOVE_ITEM MRTA_CLI_SOURCES ${PROJECT_SOURCE_DIR}/cli/main.cpp)
add_library(mrta_cli STATIC ${MRTA_CLI_SOURCES})
target_link_libraries(mrta_cli PUBLIC mrta_core CLI11::CLI11 fmt::fmt)
# `mrta bench` finds the TSPLIB files here unless --tsplib or MRTA_DATA says
# otherwise, and records the build's instruction set with its results.
get_filename_component(MRTA_DEFAULT_DATA_DIR ${PROJECT_SOURCE_DIR}/../shared/data ABSOLUTE)
target_compile_definitions(mrta_cli PRIVATE MRTA_DEFAULT_DATA_DIR="${MRTA_DEFAULT_DATA_DIR}"
                           MRTA_BUILD_ARCH="${mrta_arch}")
add_executable(mrta ${PROJECT_SOURCE_DIR}/cli/main.cpp)
target_link_libraries(mrta PRIVATE mrta_cli)

if(MRTA_PYTHON)
  # The extension module links both libraries into a shared object. Without
  # semantic interposition the code is optimised as the executables' (PIE) is.
  set_target_properties(mrta_core mrta_cli PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(mrta_core PRIVATE -fno-semantic-interposition)
  target_compile_options(mrta_cli PRIVATE -fno-semantic-interposition)
endif()
if(MRTA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MRTA_PYTHON)
  add_subdirectory(python)
endif()
if(MRTA_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# `cmake --install`: the program, the library (exported as mrta::mrta) and its
# headers, the shipped models, and the CMake package for find_package(mrta).
set_target_properties(mrta_core PROPERTIES EXPORT_NAME mrta)
install(TARGETS mrta RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS mrta_core EXPORT mrtaTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(module IN ITEMS env distributed plots solvers agents learners)
  install(DIRECTORY ${module} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mrta FILES_MATCHING PATTERN "*.hpp")
endforeach()
# The program finds them at ../share/mrta/models from wherever it is (learners/agent_allocator.hpp).
install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/mrta/models)
set(mrta_package_dir ${CMAKE_INSTALL_LIBDIR}/cmake/mrta)
install(EXPORT mrtaTargets NAMESPACE mrta:: DESTINATION ${mrta_package_dir})
configure_package_config_file(cmake/mrtaConfig.cmake.in ${PROJECT_BINARY_DIR}/mrtaConfig.cmake
                              INSTALL_DESTINATION ${mrta_package_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/mrtaConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/mrtaConfig.cmake ${PROJECT_BINARY_DIR}/mrtaConfigVersion.cmake
        DESTINATION ${mrta_package_dir})
