# The robot and grasps layers (shared/DESIGN.md, "Layers"): robot model from URDF,
# kinematics, our own IK and robot collision; grasp sets, feasibility, zones and
# suggestions. Included by the top-level CMakeLists before the app target.

# Debian's liburdfdom-dev ships a CMake config (urdfdom-config.cmake) that defines
# imported targets urdfdom::urdfdom_model etc. and pulls in console_bridge and
# urdfdom_headers; a pkg-config file (urdfdom.pc) is the fallback.
find_package(urdfdom CONFIG QUIET)
if(TARGET urdfdom::urdfdom_model)
  set(REGRIP_URDFDOM_LIBS urdfdom::urdfdom_model)
else()
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
  set(REGRIP_URDFDOM_LIBS PkgConfig::URDFDOM)
endif()
find_package(TBB REQUIRED)

regrip_layer(robot)
target_link_libraries(regrip_robot PUBLIC regrip::collision PRIVATE regrip::scene ${REGRIP_URDFDOM_LIBS} yaml-cpp)

regrip_layer(grasps)
target_link_libraries(regrip_grasps PUBLIC regrip::robot regrip::roadmap PRIVATE TBB::tbb yaml-cpp)
target_compile_definitions(regrip_grasps PRIVATE REGRIP_DATA_DIR="${CMAKE_SOURCE_DIR}/data")

# The manipulation level (paper III-D): grasp-sequence search over a mockable model.
regrip_layer(manipulation)
target_link_libraries(regrip_manipulation PUBLIC regrip::grasps regrip::object_planning PRIVATE TBB::tbb)
