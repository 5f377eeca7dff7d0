find_package(GTest REQUIRED)
include(GoogleTest)

# One GoogleTest binary per layer, test_<layer>, from test/<layer>/*.cpp, linked
# with that layer (and test_extra_<layer>, when a test needs more). Every layer
# declared in the top-level CMakeLists gets one as soon as its folder has a .cpp
# (the glob is re-checked at build time).
set(REGRIP_TEST_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(test_extra_roadmap SQLite::SQLite3)  # the store tests read the SQLite file directly
# Plans to validate are made with the grasps layer, their identity as solve makes it (manipulation).
set(test_extra_plan regrip::grasps regrip::manipulation)
function(regrip_test_binary layer)
  file(GLOB srcs CONFIGURE_DEPENDS ${REGRIP_TEST_DIR}/${layer}/*.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(test_${layer} ${srcs})
  target_link_libraries(test_${layer} PRIVATE regrip::${layer} ${test_extra_${layer}} GTest::gtest GTest::gtest_main
                                              GTest::gmock)
  target_include_directories(test_${layer} PRIVATE ${REGRIP_TEST_DIR})
  target_compile_definitions(test_${layer} PRIVATE REGRIP_TEST_DATA="${REGRIP_TEST_DIR}/data"
                                                   REGRIP_BINARY="$<TARGET_FILE:regrip>")
  gtest_discover_tests(test_${layer} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

get_property(layers GLOBAL PROPERTY REGRIP_LAYERS)
foreach(layer IN LISTS layers ITEMS app)
  regrip_test_binary(${layer})
endforeach()

# These tests also run the regrip executable (REGRIP_BINARY): build it first.
foreach(layer app robot grasps plan manipulation)
  if(TARGET test_${layer})
    add_dependencies(test_${layer} regrip)
  endif()
endforeach()

# The layering rule (docs/architecture.md): every #include "regrip/<layer>/..." and
# "app/..." in src/ and include/ names the file's own layer or one it depends on,
# and no file includes another layer's private (src/<layer>/, detail/) headers.
# The dependency table comes from the top-level CMakeLists and must equal the
# table in docs/architecture.md.
set(layer_table "")
foreach(layer IN LISTS layers ITEMS app)
  get_property(deps GLOBAL PROPERTY REGRIP_LAYER_DEPENDS_${layer})
  list(JOIN deps "," deps)
  list(APPEND layer_table "${layer}:${deps}")
endforeach()
list(JOIN layer_table "|" layer_table)  # a ";" would split the argument
add_test(NAME layering
         COMMAND ${CMAKE_COMMAND} "-DLAYER_TABLE=${layer_table}" -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                 -P ${REGRIP_TEST_DIR}/layering/check_layers.cmake)

# The viewer (docs/viewer.md; Node's built-in runner): viewer.fixtures writes a small
# store, a path and the pages; viewer.browser drives them in headless Chromium;
# viewer.cli checks the command's errors, written files and --png; viewer.robot the
# robot's bodies and the grasp zones on the roadmap; viewer.plan a two-arm plan played; viewer.solved_plan a plan of `regrip solve`.
set(viewer_test_env REGRIP_BINARY=$<TARGET_FILE:regrip> REGRIP_VIEWER_FIXTURES=${CMAKE_BINARY_DIR}/test/viewer)
add_test(NAME viewer.fixtures
         COMMAND ${CMAKE_COMMAND} -E env ${viewer_test_env} ${REGRIP_NODE} ${REGRIP_TEST_DIR}/viewer/make_fixtures.mjs)
set_tests_properties(viewer.fixtures PROPERTIES FIXTURES_SETUP viewer_pages TIMEOUT 300)
foreach(t browser cli robot plan solved_plan)
  add_test(NAME viewer.${t}
           COMMAND ${CMAKE_COMMAND} -E env ${viewer_test_env} ${REGRIP_NODE} --test ${REGRIP_TEST_DIR}/viewer/${t}.test.mjs)
  set_tests_properties(viewer.${t} PROPERTIES FIXTURES_REQUIRED viewer_pages TIMEOUT 180)
endforeach()

# scripts/plot-bench (bench table1|table2 --out) on hand-written tables: PNG and SVG
# made and valid. Debian's python3, which scripts/install-deps gives
# python3-matplotlib: without it the test fails, it is not skipped.
add_test(NAME plot_bench COMMAND /usr/bin/python3 ${REGRIP_TEST_DIR}/scripts/plot_bench_test.py
                                 ${CMAKE_SOURCE_DIR}/scripts/plot-bench ${CMAKE_BINARY_DIR}/test/plot_bench)
set_tests_properties(plot_bench PROPERTIES TIMEOUT 120)
