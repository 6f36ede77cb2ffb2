# PATHLAB_X86_64_V3 (AUTO, ON or OFF): compile renderer/ (Release builds) for
# x86-64-v3 (AVX2, FMA, BMI2, ...: Intel since Haswell, 2013, AMD since
# Excavator, 2015, though some later low-end parts lack it) instead of the
# x86-64 baseline (SSE2). AUTO turns it on when the building machine runs such
# code, so a program built here runs here; a package for other machines wants
# OFF. The renderer keeps -ffp-contract=off with it: no fused multiply-adds,
# every product rounded as before, so the images are the same bits either way
# (tests/test_image_hashes); what changes is the instructions (VEX: three
# operands, fewer register copies). The check's result is cached: a build
# directory moved to another machine checks again after
# `cmake -U PATHLAB_MACHINE_RUNS_X86_64_V3 build`.
set(PATHLAB_X86_64_V3 AUTO CACHE STRING "renderer/ for x86-64-v3: AUTO (if this machine runs it), ON or OFF")
set_property(CACHE PATHLAB_X86_64_V3 PROPERTY STRINGS AUTO ON OFF)
if(NOT PATHLAB_X86_64_V3 MATCHES "^(AUTO|ON|OFF)$")
  message(FATAL_ERROR "PATHLAB_X86_64_V3 must be AUTO, ON or OFF, not '${PATHLAB_X86_64_V3}'")
endif()
set(PATHLAB_X86_64_V3_FLAGS "")
set(v3_flags -march=x86-64-v3 -ffp-contract=off)
set(why "")
if(NOT PATHLAB_OPTIMISED)  # CMakeLists.txt
  set(why "not an optimised Release build")
elseif(NOT CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" OR NOT CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  if(PATHLAB_X86_64_V3 STREQUAL "ON")
    message(FATAL_ERROR "PATHLAB_X86_64_V3=ON needs an x86-64 target and GCC or Clang")
  endif()
  set(why "not an x86-64 GCC or Clang build")
elseif(PATHLAB_X86_64_V3 STREQUAL "ON")
  set(PATHLAB_X86_64_V3_FLAGS ${v3_flags})
elseif(PATHLAB_X86_64_V3 STREQUAL "AUTO")
  if(CMAKE_CROSSCOMPILING AND NOT CMAKE_CROSSCOMPILING_EMULATOR)
    set(why "cross-compiling: set ON or OFF")
  else()
    include(CheckCXXSourceRuns)
    include(CMakePushCheckState)
    cmake_push_check_state()
    set(CMAKE_REQUIRED_FLAGS "-march=x86-64-v3")
    # Compiled for x86-64-v3 itself, so a machine without it fails (an illegal
    # instruction) or reports the missing features.
    check_cxx_source_runs([[
      #include <cpuid.h>
      int main() {
        __builtin_cpu_init();
      #if defined(__clang__) || __GNUC__ < 12
        unsigned a, b, c, d, movbeF16c, lzcnt;
        __get_cpuid(1, &a, &b, &c, &d);
        movbeF16c = c & (1u << 22) && c & (1u << 29);  // MOVBE, F16C
        __get_cpuid(0x80000001u, &a, &b, &c, &d);
        lzcnt = c & (1u << 5);                     // LZCNT
        return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
               __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2") && movbeF16c && lzcnt ? 0 : 1;
      #else
        return __builtin_cpu_supports("x86-64-v3") ? 0 : 1;
      #endif
      }]] PATHLAB_MACHINE_RUNS_X86_64_V3)
    cmake_pop_check_state()
    if(PATHLAB_MACHINE_RUNS_X86_64_V3)
      set(PATHLAB_X86_64_V3_FLAGS ${v3_flags})
    else()
      set(why "this machine or compiler does not run it")
    endif()
  endif()
else()
  set(why "PATHLAB_X86_64_V3=OFF")
endif()
if(PATHLAB_X86_64_V3_FLAGS)
  message(STATUS "renderer/ for x86-64-v3 (Release builds; PATHLAB_X86_64_V3=${PATHLAB_X86_64_V3})")
else()
  message(STATUS "renderer/ for the x86-64 baseline (${why})")
endif()
