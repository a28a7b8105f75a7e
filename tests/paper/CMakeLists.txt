# The fit of the paper's unknowns to its Tables 1 and 2 (docs/paper.md), run
# again from scratch: ini/paper/ must hold what it finds (--check). About
# 4000 short projection runs, 10-15 min on two cores: label slow.
find_program(TFSERVO_PYTHON3 python3)
if(TFSERVO_PYTHON3)
  add_test(NAME paper_fit
    COMMAND ${TFSERVO_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/fit_paper_tables.py
            --bin ${PROJECT_BINARY_DIR}/apps --src ${PROJECT_SOURCE_DIR}
            --out ${CMAKE_CURRENT_BINARY_DIR}/work -j 2 --check)
  set_tests_properties(paper_fit PROPERTIES LABELS slow TIMEOUT 3600)
endif()
