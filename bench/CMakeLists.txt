# Google Benchmark suite: filled by the benchmark issue (#5).
message(STATUS "celldda: no benchmarks yet")
