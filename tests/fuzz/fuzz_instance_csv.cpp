// Fuzz target: instance files in CSV (.csv), through `mrta solve --instance FILE.csv`
// with an allocator, planner and objective chosen by the input (instance_solve.hpp).
#include <cstddef>
#include <cstdint>

#include "instance_solve.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mrta::fuzz::solve_instance(".csv", data, size);
  return 0;
}
