#!/usr/bin/env bash
# One ship run with its stations spread over MPI ranks (plane id % ranks), as a Slurm batch job:
#   sbatch scripts/slurm/run_mpi.sh                      # the defaults below
#   CASE=assets/cases/kvlcc2_15kn.toml OUT=$SCRATCH/k15 sbatch --ntasks=32 scripts/slurm/run_mpi.sh
# One rank per core and one OpenMP thread per rank is the simplest layout; keep ranks <= stations
# (a rank without a plane only waits). Rank 0 writes OUT/traces.csv and OUT/summary.json.
#
#SBATCH --job-name=ssfsrvm-run
#SBATCH --ntasks=16
#SBATCH --cpus-per-task=1
#SBATCH --time=04:00:00
#SBATCH --output=ssfsrvm-run_%j.log
set -euo pipefail
SSFSRVM=${SSFSRVM:-build/release/bin/ssfsrvm}
CASE=${CASE:-assets/cases/kvlcc2_0kn.toml}
OUT=${OUT:-out/run_mpi_${SLURM_JOB_ID:-local}}
export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-1}
# srun starts the ranks through Slurm's PMI (--mpi=pmix or pmi2, as the site's Open MPI was built).
exec srun "$SSFSRVM" run "$CASE" --quiet --out "$OUT"
