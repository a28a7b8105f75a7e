find_package(GTest REQUIRED)
include(GoogleTest)

# tfservo_add_test(<name> SOURCES ... LIBS ... [LABELS ...])
# One GoogleTest executable; each TEST is its own ctest entry. Default
# label "unit"; long runs get "slow" and stay out of `make test`.
function(tfservo_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_LABELS)
    set(T_LABELS unit)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main tfservo_warnings)
  target_compile_definitions(${name} PRIVATE
    TFSERVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name}
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    PROPERTIES LABELS "${T_LABELS}"
    DISCOVERY_TIMEOUT 60)
endfunction()

# tests/<topic>/CMakeLists.txt, one folder per module (bench/ is the
# Google Benchmark suite, not part of ctest).
file(GLOB test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS test_dirs)
  get_filename_component(topic ${dir} NAME)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    if(topic STREQUAL "bench")
      if(TFSERVO_BUILD_BENCHMARKS)
        add_subdirectory(${dir})
      endif()
    elseif(TFSERVO_BUILD_TESTS)
      add_subdirectory(${dir})
    endif()
  endif()
endforeach()
