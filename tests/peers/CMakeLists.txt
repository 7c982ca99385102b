# Tests that run OpenVDB's and NanoVDB's traversals (through celldda_peers, so that no test
# source includes their headers): built when both are found, as the peers are.
if(NOT TARGET celldda_peers OR NOT CELLDDA_BUILD_ORACLE)
  return()
endif()
add_executable(celldda_peer_tests seed_is_openvdb_test.cpp ${PROJECT_SOURCE_DIR}/oracle/gate/gate_corpus.cpp)
target_link_libraries(celldda_peer_tests PRIVATE celldda_peers celldda_project_options GTest::gtest_main)
target_include_directories(celldda_peer_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/oracle/gate)
gtest_discover_tests(celldda_peer_tests)
