// Fuzz target: instance files in TSPLIB format (.tsp), through `mrta solve --instance FILE.tsp`
// with an allocator, planner and objective chosen by the input (instance_solve.hpp).
#include <cstddef>
#include <cstdint>

#include "instance_solve.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mrta::fuzz::solve_instance(".tsp", data, size);
  return 0;
}
