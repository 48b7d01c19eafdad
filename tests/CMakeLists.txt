find_package(GTest REQUIRED)
include(GoogleTest)

# Every tests/<module>/test_*.cpp joins one test binary; CTest sees each TEST separately.
file(GLOB_RECURSE MRTA_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/test_*.cpp)
add_executable(mrta_tests ${MRTA_TEST_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/test_support.cpp)
target_include_directories(mrta_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(mrta_tests PRIVATE mrta_cli GTest::gtest GTest::gtest_main)
# Where the TSPLIB instances live; tests that need them skip when absent. MRTA_DATA overrides.
get_filename_component(MRTA_DEFAULT_DATA ${PROJECT_SOURCE_DIR}/../shared/data ABSOLUTE)
target_compile_definitions(mrta_tests PRIVATE
  MRTA_DEFAULT_DATA="${MRTA_DEFAULT_DATA}"
  MRTA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MRTA_CLI_PATH="$<TARGET_FILE:mrta>")
add_dependencies(mrta_tests mrta)
gtest_discover_tests(mrta_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The installed package from outside the tree (tests/consumer). Not under the
# sanitizers: the consumer would need their runtime too.
if(NOT MRTA_SANITIZE)
  add_test(NAME install.consumer
           COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                   -DWORK=${PROJECT_BINARY_DIR}/install-check -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/check_install.cmake)
  set_tests_properties(install.consumer PROPERTIES TIMEOUT 600)
endif()

add_subdirectory(fuzz)
