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
# Eigen 3.4 ones at run time and abort (see shared/DESIGN.md, pitfalls).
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

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fcl REQUIRED)
find_package(ompl REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(assimp REQUIRED)
find_package(Threads REQUIRED)

# One library target per layer (shared/DESIGN.md, "Layers"); each depends only
# on the layers above it.
function(regrip_layer name)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/${name}/*.cpp)
  if(NOT srcs)  # a layer being started: a library with nothing in it yet
    set(srcs ${CMAKE_BINARY_DIR}/empty_${name}.cpp)
    file(WRITE ${srcs} "// empty layer ${name}\n")
  endif()
  add_library(regrip_${name} STATIC ${srcs})
  add_library(regrip::${name} ALIAS regrip_${name})
  target_include_directories(regrip_${name} PUBLIC ${CMAKE_SOURCE_DIR}/include)
endfunction()

regrip_layer(core)
target_link_libraries(regrip_core PUBLIC Eigen3::Eigen)

regrip_layer(geometry)
target_link_libraries(regrip_geometry PUBLIC regrip::core PRIVATE assimp::assimp)

regrip_layer(collision)
target_link_libraries(regrip_collision PUBLIC regrip::geometry fcl)

regrip_layer(scene)
target_link_libraries(regrip_scene PUBLIC regrip::collision PRIVATE yaml-cpp)
target_compile_definitions(regrip_scene PRIVATE REGRIP_DATA_DIR="${CMAKE_SOURCE_DIR}/data")

# The OMPL adapter lives with the roadmap layer (DESIGN.md); for now it holds the
# object-only state space and validity checkers used by `regrip bench ompl`.
regrip_layer(roadmap)
target_include_directories(regrip_roadmap SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
find_package(SQLite3 REQUIRED)
target_link_libraries(regrip_roadmap PUBLIC regrip::scene ${OMPL_LIBRARIES} PRIVATE SQLite::SQLite3)

# Later layers, one CMake fragment each (kept apart so they can grow independently).
include(${CMAKE_SOURCE_DIR}/cmake/object_planning.cmake OPTIONAL)
include(${CMAKE_SOURCE_DIR}/cmake/robot.cmake OPTIONAL)

file(GLOB app_srcs CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/src/app/*.cpp)
list(FILTER app_srcs EXCLUDE REGEX ".*/main\\.cpp$")
add_library(regrip_app STATIC ${app_srcs})
target_include_directories(regrip_app PUBLIC ${CMAKE_SOURCE_DIR}/include ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(regrip_app PUBLIC regrip::object_planning CLI11::CLI11 nlohmann_json::nlohmann_json)

add_executable(regrip src/app/main.cpp)
target_link_libraries(regrip PRIVATE regrip_app)

if(REGRIP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
# Fragments that add app code, tests or browser tests after the targets above exist.
include(${CMAKE_SOURCE_DIR}/cmake/robot_app.cmake OPTIONAL)
include(${CMAKE_SOURCE_DIR}/cmake/viewer.cmake OPTIONAL)
if(REGRIP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
