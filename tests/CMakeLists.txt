find_package(GTest REQUIRED)
include(GoogleTest)

# vkclouds_test(<name> SOURCES ... LIBS ...): one GoogleTest binary, its
# tests registered with ctest individually.
function(vkclouds_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE VKCLOUDS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             VKCLOUDS_BINARY_DIR="${PROJECT_BINARY_DIR}")
  vkclouds_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

# Tier 1: logic without a GPU.
vkclouds_test(graph_tests
  SOURCES graph/render_graph_test.cpp graph/graph_barrier_test.cpp graph/graph_misuse_test.cpp
          graph/device_selection_test.cpp
  LIBS engine LABELS cpu)
