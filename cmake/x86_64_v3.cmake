# PATHLAB_X86_64_V3 (AUTO, ON or OFF): compile renderer/ for x86-64-v3 (AVX2,
# BMI2, FMA, ...: x86 CPUs since about 2013-2015) instead of the x86-64
# baseline (SSE2). AUTO turns it on when the building machine runs such code,
# so a program built here runs here; a package for other machines wants OFF.
# The renderer keeps -ffp-contract=off with it: no fused multiply-adds, every
# product rounded as before, so the images are the same bits either way
# (tests/test_image_hashes); what changes is the instructions' encoding (VEX:
# three operands, fewer register copies) and a few single instructions for
# what took several.
set(PATHLAB_X86_64_V3 AUTO CACHE STRING "renderer/ for x86-64-v3: AUTO (if this machine runs it), ON or OFF")
set_property(CACHE PATHLAB_X86_64_V3 PROPERTY STRINGS AUTO ON OFF)
set(PATHLAB_X86_64_V3_FLAGS "")
if(NOT PATHLAB_X86_64_V3 MATCHES "^(AUTO|ON|OFF)$")
  message(FATAL_ERROR "PATHLAB_X86_64_V3 must be AUTO, ON or OFF, not '${PATHLAB_X86_64_V3}'")
endif()
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  if(PATHLAB_X86_64_V3 STREQUAL "AUTO")
    include(CheckCXXSourceRuns)
    set(CMAKE_REQUIRED_FLAGS "-march=x86-64-v3")
    # Compiled for x86-64-v3 itself, so a machine without it fails (an illegal
    # instruction) or reports the missing features.
    check_cxx_source_runs([[
      int main() {
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
               __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2") ? 0 : 1;
      }]] PATHLAB_MACHINE_RUNS_X86_64_V3)
    unset(CMAKE_REQUIRED_FLAGS)
    if(PATHLAB_MACHINE_RUNS_X86_64_V3)
      set(PATHLAB_X86_64_V3_FLAGS -march=x86-64-v3 -ffp-contract=off)
    endif()
  elseif(PATHLAB_X86_64_V3 STREQUAL "ON")
    set(PATHLAB_X86_64_V3_FLAGS -march=x86-64-v3 -ffp-contract=off)
  endif()
elseif(PATHLAB_X86_64_V3 STREQUAL "ON")
  message(FATAL_ERROR "PATHLAB_X86_64_V3=ON needs an x86-64 target and GCC or Clang")
endif()
