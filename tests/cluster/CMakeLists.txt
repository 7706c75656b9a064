# Cluster sweeps on a real scheduler (label `cluster`): a private single-node
# Slurm started by each test, and GNU parallel. Exit 77 = skipped, with the
# reason printed (slurm-wlm, munge or parallel missing, not root, slurmd down).
foreach(t slurm_doc_array slurm_generated_kill gnu_parallel_doc)
  add_test(NAME cluster_${t}
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${t}_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
            ${PROJECT_BINARY_DIR}/test-scratch/cluster_${t})
  set_tests_properties(cluster_${t} PROPERTIES LABELS cluster SKIP_RETURN_CODE 77 TIMEOUT 300)
endforeach()
# Two private clusters at once would share the 2 CPUs they each announce.
set_tests_properties(cluster_slurm_doc_array cluster_slurm_generated_kill PROPERTIES RESOURCE_LOCK slurm_cluster)
