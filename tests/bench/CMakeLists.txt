# The Google Benchmark suite: every bench_*.cpp here goes into one binary,
# tfservo-bench (`make bench`). Not part of ctest.
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
add_executable(tfservo-bench ${bench_sources})
target_link_libraries(tfservo-bench PRIVATE
  tfservo::robot benchmark::benchmark benchmark::benchmark_main tfservo_warnings)
foreach(module IN ITEMS control vision)
  if(TARGET tfservo::${module})
    target_link_libraries(tfservo-bench PRIVATE tfservo::${module})
  endif()
endforeach()
if(VISP_FOUND)
  target_link_libraries(tfservo-bench PRIVATE ${VISP_LIBRARIES})
  target_compile_definitions(tfservo-bench PRIVATE TFSERVO_HAVE_VISP=1)
endif()
