# libFuzzer targets: filled by the harness issue (#4).
message(STATUS "celldda: no fuzz targets yet")
