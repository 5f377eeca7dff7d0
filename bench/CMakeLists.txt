# Google Benchmark kernels (docs/benchmarks.md): one binary over every bench/*.cpp.
find_package(benchmark REQUIRED)
file(GLOB bench_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(bench_srcs)
  add_executable(regrip_bench_kernels ${bench_srcs})
  target_link_libraries(regrip_bench_kernels PRIVATE regrip::object_planning regrip::grasps benchmark::benchmark
                                                     benchmark::benchmark_main)
endif()
