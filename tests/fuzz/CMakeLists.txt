# Fuzz targets (docs/fuzzing.md): one per input path of the CLI, each
# fuzz_<target>.cpp driving `mrta` in process (harness/), with its seeds and
# every finding so far, minimised, in corpus/<target>/.
#   MRTA_FUZZ=ON (clang): libFuzzer binaries. CTest replays each corpus
#     (fuzz.<target>.corpus) and, with MRTA_FUZZ_SECONDS > 0, fuzzes each target
#     for that long (fuzz.<target>.explore; a finding fails and prints the input).
#   Otherwise (GCC): the same targets with a replay main, so they build and their
#     corpus stays clean in every build.
file(GLOB harness_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/harness/*.cpp)
add_library(mrta_fuzz_harness STATIC ${harness_sources})
target_include_directories(mrta_fuzz_harness PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/harness)
target_link_libraries(mrta_fuzz_harness PUBLIC mrta_cli)
if(NOT MRTA_FUZZ)
  add_library(mrta_fuzz_replay STATIC ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp)
endif()

# instance_tsplib has no committed corpus: TSPLIB files are never committed,
# and its seeds are the shared data's instances, read from $MRTA_DATA/tsplib
# (default ../shared/data/tsplib, as the tests read them). Without them its
# corpus replay is skipped (the TSPLIB inputs that once crashed are unit
# tests: tests/cli/test_input_limits.cpp) and its exploration starts empty.
if(DEFINED ENV{MRTA_DATA})
  set(fuzz_tsplib_seeds $ENV{MRTA_DATA}/tsplib)
else()
  set(fuzz_tsplib_seeds ${MRTA_DEFAULT_DATA}/tsplib)
endif()
if(NOT IS_DIRECTORY ${fuzz_tsplib_seeds})
  message(STATUS "fuzz: no TSPLIB seeds in ${fuzz_tsplib_seeds} (set MRTA_DATA); instance_tsplib replays nothing")
  set(fuzz_tsplib_seeds "")
endif()

file(GLOB fuzz_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(source IN LISTS fuzz_sources)
  get_filename_component(binary ${source} NAME_WE)
  string(REGEX REPLACE "^fuzz_" "" target ${binary})
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  set(seeds "")
  if(target STREQUAL "instance_tsplib")
    set(corpus "")
    set(seeds ${fuzz_tsplib_seeds})
  elseif(NOT IS_DIRECTORY ${corpus})
    message(FATAL_ERROR "fuzz target ${target} has no seed corpus: add ${corpus}/")
  endif()
  add_executable(${binary} ${source})
  target_link_libraries(${binary} PRIVATE mrta_fuzz_harness)
  if(MRTA_FUZZ)
    target_link_options(${binary} PRIVATE -fsanitize=fuzzer)
    set(replay_flags -runs=0)  # run every corpus input once, then stop
  else()
    target_link_libraries(${binary} PRIVATE mrta_fuzz_replay)
    set(replay_flags "")
  endif()
  if(NOT "${corpus}${seeds}" STREQUAL "")  # else nothing to replay
    add_test(NAME fuzz.${target}.corpus COMMAND ${binary} ${replay_flags} ${corpus} ${seeds})
    set_tests_properties(fuzz.${target}.corpus PROPERTIES TIMEOUT 300)
  endif()
  if(MRTA_FUZZ AND MRTA_FUZZ_SECONDS GREATER 0)
    add_test(NAME fuzz.${target}.explore
             COMMAND ${CMAKE_COMMAND} -DFUZZER=$<TARGET_FILE:${binary}> -DCORPUS=${corpus} -DSEEDS=${seeds}
                     -DWORK=${CMAKE_CURRENT_BINARY_DIR}/explore/${target} -DSECONDS=${MRTA_FUZZ_SECONDS}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/explore.cmake)
    math(EXPR explore_timeout "${MRTA_FUZZ_SECONDS} * 2 + 120")
    set_tests_properties(fuzz.${target}.explore PROPERTIES TIMEOUT ${explore_timeout})
  endif()
endforeach()
