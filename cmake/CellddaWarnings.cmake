# Compile settings for celldda's own binaries (tools, tests, oracle, benchmarks), carried on an
# INTERFACE target so that they never leak into a consumer of the installed library.
add_library(celldda_project_options INTERFACE)
target_compile_features(celldda_project_options INTERFACE cxx_std_17)
target_compile_options(celldda_project_options INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion>
  # GoogleTest's TYPED_TEST_SUITE leaves its variadic argument empty.
  $<$<CXX_COMPILER_ID:Clang>:-Wno-gnu-zero-variadic-macro-arguments>
  # Exactness arguments assume every operation rounds once: no contraction into fma
  # except where the code calls std::fma itself.
  $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)

# Hardware fma makes std::fma (TwoProduct, exact remainders) one instruction instead of a
# libm call; x86-64-v3 (Haswell, 2013) has it. Off for machines without AVX2/FMA.
include(CheckCXXCompilerFlag)
option(CELLDDA_X86_64_V3 "Build celldda's own binaries for x86-64-v3 (hardware fma)" ON)
if(CELLDDA_X86_64_V3 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  check_cxx_compiler_flag(-march=x86-64-v3 CELLDDA_HAS_X86_64_V3)
  if(CELLDDA_HAS_X86_64_V3)
    target_compile_options(celldda_project_options INTERFACE -march=x86-64-v3)
  endif()
endif()
