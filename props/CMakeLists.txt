# RapidCheck property tests: filled by the harness issue (#4).
message(STATUS "celldda: no property tests yet")
