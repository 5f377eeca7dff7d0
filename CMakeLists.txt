cmake_minimum_required(VERSION 3.22)
project(regrip VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Hidden visibility everywhere: Debian's libompl16 exports Eigen 3.3 template
# instantiations (JacobiSVD<MatrixXd>) that would otherwise interpose on our
# Eigen 3.4 ones at run time and abort (docs/architecture.md, "Build").
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

option(REGRIP_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(REGRIP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(REGRIP_BUILD_BENCH "Build the Google Benchmark kernels" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(REGRIP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---------------------------------------------------------------------------
# Third-party packages (all Debian 12; nothing is downloaded at build time).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(assimp REQUIRED)
find_package(fcl REQUIRED)
find_package(Qhull CONFIG REQUIRED)  # convex hulls of robot meshes (libqhull-dev: the reentrant library)
find_package(ompl REQUIRED)  # variables, not targets; headers under /usr/include/ompl-1.5
find_package(SQLite3 REQUIRED)
find_package(TBB REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(tinyxml2 REQUIRED)  # SRDF files (robot layer); libtinyxml2-dev
# Debian's liburdfdom-dev ships a CMake config with imported targets; its
# pkg-config file is the fallback.
find_package(urdfdom CONFIG QUIET)
if(TARGET urdfdom::urdfdom_model)
  set(REGRIP_URDFDOM_LIBS urdfdom::urdfdom_model)
else()
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
  set(REGRIP_URDFDOM_LIBS PkgConfig::URDFDOM)
endif()

# ---------------------------------------------------------------------------
# The layers (docs/architecture.md): one static library regrip_<layer> (alias
# regrip::<layer>) per folder src/<layer>/, all in this one file, in order, each
# linking only the layers it depends on. Why one file: the whole dependency table
# reads on one screen, and no layer needs a target defined later (which is what
# made fragments need cmake_language(DEFER)).
#
#   regrip_layer(<name> [DEPENDS <layer>...] [PUBLIC_LIBS <lib>...] [PRIVATE_LIBS <lib>...])
#
# DEPENDS names layers (declared earlier; linked PUBLIC), the libraries are third-
# party targets. Sources are globbed with CONFIGURE_DEPENDS, so a .cpp dropped into
# src/<layer>/ builds without touching CMake; a layer with no sources yet is an
# empty library, so its dependants link today. The dependency table is recorded
# for test/layering/check_layers.cmake, which checks every #include against it.
set(REGRIP_INCLUDE_DIR ${CMAKE_SOURCE_DIR}/include)
set_property(GLOBAL PROPERTY REGRIP_LAYERS "")

function(regrip_layer name)
  cmake_parse_arguments(PARSE_ARGV 1 L "" "" "DEPENDS;PUBLIC_LIBS;PRIVATE_LIBS")
  get_property(declared GLOBAL PROPERTY REGRIP_LAYERS)
  foreach(dep IN LISTS L_DEPENDS)
    if(NOT dep IN_LIST declared)
      message(FATAL_ERROR "layer ${name} depends on ${dep}, which is not declared before it")
    endif()
  endforeach()
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${name}/*.cpp)
  if(NOT srcs)
    set(srcs ${CMAKE_BINARY_DIR}/empty_layers/${name}.cpp)
    # CONFIGURE writes only when the text changes, so a re-run of CMake rebuilds nothing.
    file(CONFIGURE OUTPUT ${srcs} CONTENT "// layer ${name}: no sources yet (src/${name}/*.cpp is globbed)\n")
  endif()
  add_library(regrip_${name} STATIC ${srcs})
  add_library(regrip::${name} ALIAS regrip_${name})
  target_include_directories(regrip_${name} PUBLIC ${REGRIP_INCLUDE_DIR})
  list(TRANSFORM L_DEPENDS PREPEND regrip:: OUTPUT_VARIABLE dep_targets)
  target_link_libraries(regrip_${name} PUBLIC ${dep_targets} ${L_PUBLIC_LIBS} PRIVATE ${L_PRIVATE_LIBS})
  set_property(GLOBAL APPEND PROPERTY REGRIP_LAYERS ${name})
  set_property(GLOBAL PROPERTY REGRIP_LAYER_DEPENDS_${name} ${L_DEPENDS})
endfunction()

regrip_layer(core PUBLIC_LIBS Eigen3::Eigen)
regrip_layer(io DEPENDS core PUBLIC_LIBS yaml-cpp)
regrip_layer(geometry DEPENDS core PRIVATE_LIBS assimp::assimp Qhull::qhull_r)
regrip_layer(collision DEPENDS geometry PUBLIC_LIBS fcl)
regrip_layer(ompl_support DEPENDS core PUBLIC_LIBS ${OMPL_LIBRARIES})
target_include_directories(regrip_ompl_support SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
regrip_layer(scene DEPENDS collision io)
# The data folder the library finds by default (REGRIP_DATA_DIR in the environment overrides it).
target_compile_definitions(regrip_scene PRIVATE REGRIP_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
regrip_layer(roadmap DEPENDS scene ompl_support PRIVATE_LIBS SQLite::SQLite3)
regrip_layer(object_planning DEPENDS roadmap)
regrip_layer(robot DEPENDS collision io PRIVATE_LIBS ${REGRIP_URDFDOM_LIBS} tinyxml2::tinyxml2)
regrip_layer(grasps DEPENDS robot roadmap PRIVATE_LIBS TBB::tbb)
target_compile_definitions(regrip_grasps PRIVATE REGRIP_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
regrip_layer(plan DEPENDS robot collision PUBLIC_LIBS nlohmann_json::nlohmann_json)
regrip_layer(arm_planning DEPENDS robot ompl_support plan)
regrip_layer(manipulation DEPENDS grasps object_planning arm_planning plan PRIVATE_LIBS TBB::tbb)

# ---------------------------------------------------------------------------
# app: the CLI. Its headers are private: they are included as "app/..." through
# an include directory that holds only the app folder (a link to src/app), so no
# other target, and no app source, sees the rest of src/ as includable.
include(cmake/viewer.cmake)  # bundles the viewer page (npm + esbuild) into REGRIP_VIEWER_PAGE_CPP

set(REGRIP_APP_INCLUDE_DIR ${CMAKE_BINARY_DIR}/app_include)
file(MAKE_DIRECTORY ${REGRIP_APP_INCLUDE_DIR})
file(CREATE_LINK ${CMAKE_SOURCE_DIR}/src/app ${REGRIP_APP_INCLUDE_DIR}/app SYMBOLIC)

file(GLOB_RECURSE app_srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/app/*.cpp)
list(FILTER app_srcs EXCLUDE REGEX "/src/app/main\\.cpp$")
add_library(regrip_app STATIC ${app_srcs} ${REGRIP_VIEWER_PAGE_CPP})
add_library(regrip::app ALIAS regrip_app)
target_include_directories(regrip_app PUBLIC ${REGRIP_INCLUDE_DIR} PRIVATE ${REGRIP_APP_INCLUDE_DIR})
target_link_libraries(regrip_app PUBLIC regrip::manipulation regrip::grasps regrip::object_planning
                                        regrip::arm_planning regrip::plan CLI11::CLI11 nlohmann_json::nlohmann_json)
# The benchmarks' JSON names the version; `bench table1|table2 --out` runs scripts/plot-bench.
set_source_files_properties(src/app/bench_report.cpp PROPERTIES COMPILE_DEFINITIONS
                            "REGRIP_VERSION=\"${PROJECT_VERSION}\";REGRIP_SCRIPTS_DIR=\"${CMAKE_SOURCE_DIR}/scripts\"")
set_property(GLOBAL PROPERTY REGRIP_LAYER_DEPENDS_app manipulation grasps object_planning arm_planning plan)

add_executable(regrip src/app/main.cpp)
target_include_directories(regrip PRIVATE ${REGRIP_APP_INCLUDE_DIR})
target_link_libraries(regrip PRIVATE regrip_app)

# ---------------------------------------------------------------------------
if(REGRIP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(REGRIP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
