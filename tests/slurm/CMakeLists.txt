# A private one-node Slurm cluster on localhost runs a tiny ablation study through
# scripts/slurm/ablation.sbatch (skipped where Slurm or munge is not installed).
ompl_pushr_add_test(slurm_ablation_test SOURCES SlurmAblationTest.cpp LABELS slurm TIMEOUT 240)
add_dependencies(slurm_ablation_test pushr)
