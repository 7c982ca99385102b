# ClusterFuzzLite: the fuzz targets are C++ (fuzz/fuzz_*.cc), built by build.sh.
language: c++
