# Installs celldda into a fresh prefix and builds an outside project against it with
# find_package(celldda CONFIG): the package works as its users will use it. Where the OpenVDB
# or NanoVDB adapter is built, another project uses it through the package's `openvdb` or
# `nanovdb` component.
if(TARGET celldda_openvdb)
  set(openvdb_consumer -DCONSUMER_OPENVDB=${CMAKE_CURRENT_SOURCE_DIR}/consumer_openvdb)
endif()
if(TARGET celldda_nanovdb)
  set(nanovdb_consumer -DCONSUMER_NANOVDB=${CMAKE_CURRENT_SOURCE_DIR}/consumer_nanovdb)
endif()
add_test(NAME package.find_package_consumer
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work
    -DGENERATOR=${CMAKE_GENERATOR} -DCONSUMER=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    ${openvdb_consumer} ${nanovdb_consumer} -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
