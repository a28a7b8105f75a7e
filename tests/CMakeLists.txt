# GoogleTest only for the test suite (benchmarks alone do not need it).
if(TFSERVO_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # KDL: the independent reference of the URDF arms' kinematics (tests only).
  find_package(orocos_kdl REQUIRED)
endif()

# Every "unit" test executable, so that `make test-sanitize` builds only
# those (and tfservo-run), not the benchmarks, the viewer or the package.
add_custom_target(tfservo_unit_tests)
add_subdirectory(support)

# tfservo_add_test(<file> LIBS ... [LABELS <label>] [EXTRA sources...])
# One GoogleTest executable per test file, named by one rule:
# tests/<folder>/test_<name>.cpp is the target test_<folder>_<name> (the
# folders mirror modules/). Each TEST is its own ctest entry with one
# label: "unit" by default, "visp" for the ViSP cross-checks, "slow" for
# long runs (kept out of `make test`). One label only: gtest_discover_tests
# cannot pass a list through to the generated test properties. Every test
# links tests/support.
function(tfservo_add_test file)
  cmake_parse_arguments(T "" "" "LIBS;LABELS;EXTRA" ${ARGN})
  get_filename_component(folder ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  get_filename_component(stem ${file} NAME_WE)
  if(NOT stem MATCHES "^test_(.+)$")
    message(FATAL_ERROR "tfservo_add_test(${file}): a test file is named test_<name>.cpp")
  endif()
  set(name test_${folder}_${CMAKE_MATCH_1})
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  list(LENGTH T_LABELS label_count)
  if(label_count GREATER 1)
    message(FATAL_ERROR "tfservo_add_test(${file}): one label only, got ${T_LABELS}")
  endif()
  add_executable(${name} ${file} ${T_EXTRA})
  if(T_LABELS STREQUAL "unit")
    add_dependencies(tfservo_unit_tests ${name})
  endif()
  target_link_libraries(${name} PRIVATE ${T_LIBS} tfservo_test_support GTest::gtest_main tfservo_warnings)
  target_compile_definitions(${name} PRIVATE
    TFSERVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    PROPERTIES LABELS ${T_LABELS}
    DISCOVERY_TIMEOUT 60)
endfunction()

# tests/<folder>/CMakeLists.txt: one folder per module (core ... cli), the
# shared support library, and the suites across modules (invariance, paper,
# examples, packaging, viewer, cluster, lint); bench/ is the Google
# Benchmark suite, not part of ctest; fuzz/ is the libFuzzer targets, a
# clang project of its own (`make fuzz`).
file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS test_dirs)
  get_filename_component(topic ${dir} NAME)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    if(topic STREQUAL "fuzz" OR topic STREQUAL "support")
      continue()
    elseif(topic STREQUAL "bench")
      if(TFSERVO_BUILD_BENCHMARKS)
        add_subdirectory(${dir})
      endif()
    elseif(TFSERVO_BUILD_TESTS)
      add_subdirectory(${dir})
    endif()
  endif()
endforeach()
