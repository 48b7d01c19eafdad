find_package(benchmark REQUIRED)

file(GLOB MRTA_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
add_executable(mrta_bench ${MRTA_BENCH_SOURCES})
target_link_libraries(mrta_bench PRIVATE mrta_core benchmark::benchmark benchmark::benchmark_main)
get_filename_component(MRTA_DEFAULT_DATA ${PROJECT_SOURCE_DIR}/../shared/data ABSOLUTE)
target_compile_definitions(mrta_bench PRIVATE MRTA_DEFAULT_DATA="${MRTA_DEFAULT_DATA}")
