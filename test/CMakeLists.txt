find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per layer; tests are discovered one by one for CTest.
function(regrip_test_binary layer)
  # Paths from the test folder, so fragments elsewhere (cmake/*.cmake) can call this too.
  set(dir ${CMAKE_SOURCE_DIR}/test)
  file(GLOB srcs CONFIGURE_DEPENDS ${dir}/${layer}/*.cpp)
  if(NOT srcs)
    return()
  endif()
  add_executable(test_${layer} ${srcs})
  target_link_libraries(test_${layer} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main GTest::gmock)
  target_include_directories(test_${layer} PRIVATE ${dir})
  target_compile_definitions(test_${layer} PRIVATE REGRIP_TEST_DATA="${dir}/data"
                                                   REGRIP_BINARY="$<TARGET_FILE:regrip>")
  gtest_discover_tests(test_${layer} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

regrip_test_binary(core regrip::core)
regrip_test_binary(geometry regrip::geometry)
regrip_test_binary(collision regrip::collision)
regrip_test_binary(scene regrip::scene)
regrip_test_binary(app regrip_app)
regrip_test_binary(roadmap regrip::roadmap SQLite::SQLite3)
regrip_test_binary(object_planning regrip::object_planning)
if(TARGET test_app)
  add_dependencies(test_app regrip)  # the CLI tests run the executable
endif()
