# The robot and grasps layers' CLI commands (src/app/cmd_robot.cpp), tests and
# benchmark kernels. Included by the top-level CMakeLists after test/ is added.
target_link_libraries(regrip_app PUBLIC regrip::grasps)

if(REGRIP_BUILD_TESTS AND COMMAND regrip_test_binary)
  # GTest's imported targets are local to the directory that found them (test/),
  # so find them again here, at the top level.
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # regrip_test_binary globs ${CMAKE_CURRENT_SOURCE_DIR}/<layer>; inside this
  # function that variable names test/, without leaking to the rest of the file.
  function(regrip_robot_tests)
    set(CMAKE_CURRENT_SOURCE_DIR ${CMAKE_SOURCE_DIR}/test)
    regrip_test_binary(robot regrip::robot)
    regrip_test_binary(grasps regrip::grasps)
    regrip_test_binary(manipulation regrip::manipulation)
  endfunction()
  regrip_robot_tests()
  # The CLI exit-status tests run the regrip executable.
  foreach(t test_robot test_grasps)
    if(TARGET ${t})
      add_dependencies(${t} regrip)
    endif()
  endforeach()
endif()

if(REGRIP_BUILD_BENCH)
  # bench/ is added after this file; link the kernels once the target exists.
  cmake_language(DEFER DIRECTORY ${CMAKE_SOURCE_DIR} CALL _regrip_link_robot_bench)
  function(_regrip_link_robot_bench)
    if(TARGET regrip_bench_kernels)
      target_link_libraries(regrip_bench_kernels PRIVATE regrip::grasps)
    endif()
  endfunction()
endif()
