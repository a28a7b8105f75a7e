# A real single-node Slurm cluster (Debian's slurm-wlm and munge) started by
# the test in a temporary folder: a 40-run summary-only campaign through
# --backend slurm --wait, a cancelled array resumed with --resume, both
# compared with the local backend, and the same campaign from Python
# (tfservo.run_campaign(backend="slurm"), when the package is built). Root only (slurmd runs jobs as any user
# only as root): skipped otherwise, and without the Slurm commands. Two
# array tasks run at once beside a -j 2 local campaign: PROCESSORS 2.
add_test(NAME cluster_slurm
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster_test.sh
          $<TARGET_FILE:tfservo-campaign> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work
          $<$<BOOL:${TFSERVO_BUILD_PYTHON}>:${PROJECT_BINARY_DIR}/python>)
set_tests_properties(cluster_slurm PROPERTIES
  LABELS cluster
  SKIP_RETURN_CODE 77
  PROCESSORS 2
  TIMEOUT 600)
