# MRTA_ARCH picks the instruction set the whole build targets. The networks'
# matrix products are most of a training step, and Eigen's kernels for them are
# 2-4x faster with AVX2 + FMA than on baseline x86-64, and about 2x faster again
# with AVX-512 on a CPU with full-width AVX-512 units (measured: docs/benchmarks.md).
#   auto (default): the newest of x86-64-v4 / x86-64-v3 that this machine runs;
#   x86-64-v4, x86-64-v3, native, or any other -march value; none: compiler default.
# A binary built for v4 or v3 does not run on an older CPU: build it there with
# -DMRTA_ARCH=none (or that CPU's level).
set(MRTA_ARCH "auto" CACHE STRING "Target instruction set: auto, none, or a -march value such as x86-64-v3")

include(CheckCXXSourceRuns)
include(CheckCXXCompilerFlag)

function(mrta_detect_arch out)
  set(${out} "none" PARENT_SCOPE)
  if(NOT CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
    return()
  endif()
  check_cxx_compiler_flag(-march=x86-64-v4 MRTA_COMPILER_HAS_V4)
  check_cxx_source_runs([[
    int main() {
      __builtin_cpu_init();
      return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
             __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl") ? 0 : 1;
    }]] MRTA_HOST_RUNS_V4)
  check_cxx_source_runs([[
    int main() {
      __builtin_cpu_init();
      return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
             __builtin_cpu_supports("bmi2") ? 0 : 1;
    }]] MRTA_HOST_RUNS_V3)
  if(MRTA_COMPILER_HAS_V4 AND MRTA_HOST_RUNS_V4)
    set(${out} "x86-64-v4" PARENT_SCOPE)
  elseif(MRTA_HOST_RUNS_V3)
    set(${out} "x86-64-v3" PARENT_SCOPE)
  endif()
endfunction()

set(mrta_arch "${MRTA_ARCH}")
if(mrta_arch STREQUAL "auto")
  mrta_detect_arch(mrta_arch)
  if(MRTA_SANITIZE AND mrta_arch STREQUAL "x86-64-v4" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND
     CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    # Under the sanitizers GCC 12's AVX-512 headers also trip -Wuninitialized
    # (bug 105593). That build is for finding memory and UB errors, with every
    # warning on; speed does not matter there, so it targets x86-64-v3.
    set(mrta_arch "x86-64-v3")
  endif()
endif()
message(STATUS "mrta: target instruction set: ${mrta_arch} (MRTA_ARCH=${MRTA_ARCH})")
if(NOT mrta_arch STREQUAL "none")
  add_compile_options(-march=${mrta_arch})
endif()
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13 AND
   mrta_arch MATCHES "v4|native")
  # GCC 12's own AVX-512 intrinsics (avx512fintrin.h, `__m512d __Y = __Y;`)
  # trip -Wmaybe-uninitialized hundreds of times in Eigen's kernels: GCC bug
  # 105593, fixed in 13. The x86-64-v3 build keeps the warning.
  add_compile_options(-Wno-maybe-uninitialized)
endif()
