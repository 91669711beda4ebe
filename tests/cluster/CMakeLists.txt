# The batch-array scripts of scripts/cluster, run as a user runs them: a real
# single-node Slurm (skipped only when slurm-wlm/munge are not installed) and
# the Kubernetes Indexed Job's commands with JOB_COMPLETION_INDEX.
add_test(NAME Cluster.SlurmArrayAndDependentMergeEqualTheUnshardedBatch
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_array_test.sh $<TARGET_FILE:plume> ${PROJECT_SOURCE_DIR})
set_tests_properties(Cluster.SlurmArrayAndDependentMergeEqualTheUnshardedBatch PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 400
  # One Slurm per host at a time: its daemons, jobs and CPUs.
  RESOURCE_LOCK slurm)
add_test(NAME Cluster.IndexedJobCommandsEqualTheUnshardedBatch
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/indexed_job_test.sh $<TARGET_FILE:plume> ${PROJECT_SOURCE_DIR})
set_tests_properties(Cluster.IndexedJobCommandsEqualTheUnshardedBatch PROPERTIES TIMEOUT 300)
