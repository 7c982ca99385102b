#!/bin/bash -eu
# ClusterFuzzLite / OSS-Fuzz build of celldda's fuzz targets, unchanged: compiled with $CXX and
# $CXXFLAGS (which carry the sanitizers and -fsanitize=fuzzer-no-link), linked with
# $LIB_FUZZING_ENGINE. GMP and MPFR are linked statically (the compiler finds their .a files,
# CGAL's find modules take them from the cache): the machines that run the fuzzers have
# neither. Each target goes to $OUT with its seed corpus (<target>_seed_corpus.zip) and the
# dictionary (<target>.dict). By hand, outside Docker:
#   CXX=clang++ CXXFLAGS="-fsanitize=address,fuzzer-no-link" LIB_FUZZING_ENGINE=-fsanitize=fuzzer \
#     SRC=/path/to/parent-of-celldda OUT=/tmp/out .clusterfuzzlite/build.sh
source_dir="$SRC/celldda"
build_dir="${WORK:-/tmp}/celldda-build"  # OSS-Fuzz sets $WORK
targets=()  # one target a fuzz/fuzz_<what>.cc
for source in "$source_dir"/fuzz/fuzz_*.cc; do targets+=("$(basename "$source" .cc)"); done
static_library() { "$CXX" -print-file-name="lib$1.a"; }

# Portable binaries (no -march=x86-64-v3): the fuzzing machines are not known in advance.
cmake -S "$source_dir" -B "$build_dir" -G Ninja \
  -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$CXX" -DCMAKE_CXX_FLAGS="$CXXFLAGS" \
  -DGMP_LIBRARIES="$(static_library gmp)" -DGMP_LIBRARY_RELEASE="$(static_library gmp)" \
  -DGMPXX_LIBRARIES="$(static_library gmpxx)" \
  -DMPFR_LIBRARIES="$(static_library mpfr)" \
  -DCELLDDA_BUILD_FUZZ=ON -DCELLDDA_FUZZ_ENGINE="$LIB_FUZZING_ENGINE" \
  -DCELLDDA_BUILD_ORACLE=ON -DCELLDDA_BUILD_TESTS=OFF -DCELLDDA_BUILD_PROPS=OFF \
  -DCELLDDA_BUILD_TOOLS=OFF -DCELLDDA_INSTALL=OFF -DCELLDDA_X86_64_V3=OFF
cmake --build "$build_dir" --target "${targets[@]}"

for target in "${targets[@]}"; do
  cp "$build_dir/fuzz/$target" "$OUT/"
  rm -f "$OUT/${target}_seed_corpus.zip"
  zip -q -j "$OUT/${target}_seed_corpus.zip" "$source_dir/fuzz/corpus/$target"/*
  cp "$source_dir/fuzz/celldda.dict" "$OUT/$target.dict"
done
