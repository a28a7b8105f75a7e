# The Google Benchmark suite: every bench_*.cpp here goes into one binary,
# tfservo-bench (`make bench`, JSON in build/bench.json). ctest runs it once,
# briefly, as the test "bench" (label bench), so that CI keeps it working;
# the figures come from `make bench` (docs/performance.md).
find_package(benchmark REQUIRED)
file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
add_executable(tfservo-bench ${bench_sources} alloc_counter.cpp main.cpp)
target_link_libraries(tfservo-bench PRIVATE
  tfservo::robot benchmark::benchmark tfservo_warnings)
foreach(module IN ITEMS control vision render experiment campaign executors)
  if(TARGET tfservo::${module})
    target_link_libraries(tfservo-bench PRIVATE tfservo::${module})
  endif()
endforeach()
target_compile_definitions(tfservo-bench PRIVATE
  TFSERVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The URDF files made to size (tests/support, header only).
target_include_directories(tfservo-bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support/include)
if(VISP_FOUND)
  target_link_libraries(tfservo-bench PRIVATE ${VISP_LIBRARIES})
  target_compile_definitions(tfservo-bench PRIVATE TFSERVO_HAVE_VISP=1)
endif()

# A short run of every benchmark (Google Benchmark 1.7: min time in seconds,
# no unit); it fails if a benchmark reports an error.
add_test(NAME bench
  COMMAND tfservo-bench --benchmark_min_time=0.01
    --benchmark_out=${CMAKE_BINARY_DIR}/bench-ci.json --benchmark_out_format=json)
set_tests_properties(bench PROPERTIES LABELS bench TIMEOUT 300
  FAIL_REGULAR_EXPRESSION "ERROR OCCURRED")

# The Python package's costs beside their C++ figures (bench_python.py;
# `make bench` runs it in full): a short run here too.
if(TFSERVO_BUILD_PYTHON)
  add_test(NAME bench_python
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench_python.py --quick
      --bench $<TARGET_FILE:tfservo-bench> --run $<TARGET_FILE:tfservo-run>)
  set_tests_properties(bench_python PROPERTIES LABELS bench TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1")
endif()
