# The fuzz targets (issue #4): one entry point LLVMFuzzerTestOneInput per fuzz_<what>.cc, all
# decoding bytes with ray_decoder.hpp (the tree target with tree_decoder.hpp, built on it).
# Three builds of the same sources:
#  - libFuzzer: CELLDDA_BUILD_FUZZ=ON with clang (preset "fuzz"), with AddressSanitizer and
#    UndefinedBehaviorSanitizer;
#  - another engine: CELLDDA_FUZZ_ENGINE holds its link flags (OSS-Fuzz and ClusterFuzzLite
#    pass $LIB_FUZZING_ENGINE, their $CXXFLAGS carry the sanitizers);
#  - replay: otherwise (g++; or added by props/ while CELLDDA_BUILD_FUZZ is off), plain
#    programs with replay_main.cpp, so that every ctest run replays the corpora.
# Corpora: corpus/<target>/ (seeds from make_seed_corpus.py, findings merged by
# run_campaign.sh); dictionary: celldda.dict. See README.md.
set(CELLDDA_FUZZ_ENGINE "" CACHE STRING
  "Link flags of an external fuzzing engine ($LIB_FUZZING_ENGINE); empty: libFuzzer under clang, else the replay main")

if(NOT TARGET celldda_oracle)
  message(FATAL_ERROR "the fuzz targets compare against the oracle: set CELLDDA_BUILD_ORACLE=ON")
endif()

if(CELLDDA_BUILD_FUZZ AND CELLDDA_FUZZ_ENGINE)
  set(fuzz_engine external)
elseif(CELLDDA_BUILD_FUZZ AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(fuzz_engine libfuzzer)
else()
  set(fuzz_engine replay)
endif()
message(STATUS "celldda: fuzz targets built for ${fuzz_engine}")

# celldda_fuzz_target(<name> LINK <libraries...> [INPUTS <more corpus folders...>])
function(celldda_fuzz_target name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LINK;INPUTS")
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${arg_LINK} celldda_project_options)
  set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${arg_INPUTS})
  if(fuzz_engine STREQUAL replay)
    target_sources(${name} PRIVATE replay_main.cpp)
    add_test(NAME fuzz.replay.${name} COMMAND ${name} ${inputs})
  elseif(fuzz_engine STREQUAL libfuzzer)
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
    # -runs=0: run every corpus input once, fuzz nothing.
    add_test(NAME fuzz.corpus.${name} COMMAND ${name} -runs=0 ${inputs})
  else()
    separate_arguments(engine_flags UNIX_COMMAND "${CELLDDA_FUZZ_ENGINE}")
    target_link_options(${name} PRIVATE ${engine_flags})
  endif()
endfunction()

celldda_fuzz_target(fuzz_trace_vs_oracle LINK celldda_oracle)
celldda_fuzz_target(fuzz_trace_robust LINK celldda_oracle)
# The tree target's tree and brute force are the tests' own (tests/support/set_tree*.hpp).
celldda_fuzz_target(fuzz_tree_vs_oracle LINK celldda_oracle)
target_include_directories(fuzz_tree_vs_oracle PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# The points target's set-held scene is the tests' own (tests/support/set_point_scene.hpp); its
# reference is oracle/points.
if(TARGET celldda_oracle_points)
  celldda_fuzz_target(fuzz_points_vs_bruteforce LINK celldda_oracle_points celldda_oracle)
  target_include_directories(fuzz_points_vs_bruteforce PRIVATE ${PROJECT_SOURCE_DIR}/tests)
endif()
# The text target also reads the hard cases and the contract's inputs and outputs as text.
celldda_fuzz_target(fuzz_trace_text LINK celldda::celldda
  INPUTS ${PROJECT_SOURCE_DIR}/oracle/cases ${PROJECT_SOURCE_DIR}/tests/data/contract)
