#!/usr/bin/env bash
# A parameter sweep as a Slurm array job: one task per variant, each an independent job (no MPI
# between them), then a merge job that writes OUT/sweep.csv once every task has ended.
#
#   scripts/slurm/sweep_array.sh submit   # on the login node: counts the variants, submits the array
#                                         # (--array=0-(N-1), overriding the line below) and the merge
#                                         # job after it (afterany: the table says which variants failed)
#   scripts/slurm/sweep_array.sh merge    # the merge by hand (what the dependent job runs)
#   sbatch runs this file once per task with SLURM_ARRAY_TASK_ID set: that task runs its variant.
#
# Settings (environment, exported to the jobs): SSFSRVM (the program), CASE (case file), VARY (the
# --vary / --set / --sweep arguments, one string), OUT (a directory every node sees). Example:
#   SSFSRVM=$PWD/build/release/bin/ssfsrvm CASE=assets/cases/kvlcc2_0kn.toml \
#   VARY="--vary condition.kg=0.16,0.17,0.18 --vary bilge_keel.span=0,0.01 --set numerics.t_end=40" \
#   OUT=$SCRATCH/kvlcc2_sweep scripts/slurm/sweep_array.sh submit
# Each variant uses the task's CPUs for its stations (OpenMP); its results go to OUT/<variant>/.
#
#SBATCH --job-name=ssfsrvm-sweep
#SBATCH --array=0-3
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=4
#SBATCH --time=02:00:00
#SBATCH --output=ssfsrvm-sweep_%A_%a.log
set -euo pipefail

SSFSRVM=${SSFSRVM:-build/release/bin/ssfsrvm}
CASE=${CASE:-assets/cases/default_roll_decay.toml}
VARY=${VARY:---vary initial.heel=5,10 --vary condition.kxx=0.15,0.17}
OUT=${OUT:-out/sweep}
SRUN=${SRUN-srun}  # SRUN= (empty) runs the task directly, e.g. to try this script without Slurm
export SSFSRVM CASE VARY OUT

# shellcheck disable=SC2086  # VARY is a list of arguments
case "${1:-task}" in
  submit)
    n=$("$SSFSRVM" sweep "$CASE" $VARY --list | wc -l)
    ((n > 0)) || { echo "sweep_array.sh: the sweep has no variant" >&2; exit 2; }
    job=$(sbatch --parsable --export=ALL --array="0-$((n - 1))" "$0")
    merge=$(sbatch --parsable --export=ALL --dependency="afterany:${job%%;*}" --job-name=ssfsrvm-sweep-merge \
      --ntasks=1 --cpus-per-task=1 --time=00:10:00 --output=ssfsrvm-sweep-merge_%j.log \
      --wrap="\"$SSFSRVM\" sweep \"$CASE\" $VARY --merge --out \"$OUT\"")
    echo "submitted array job $job ($n variants) and merge job $merge; the table: $OUT/sweep.csv"
    ;;
  merge)
    exec "$SSFSRVM" sweep "$CASE" $VARY --merge --out "$OUT"
    ;;
  task)
    : "${SLURM_ARRAY_TASK_ID:?run by sbatch as an array task (or use: submit, merge)}"
    export OMP_NUM_THREADS=${SLURM_CPUS_PER_TASK:-${OMP_NUM_THREADS:-1}}
    export SSFSRVM_MPI_INIT=0  # one process per task: no MPI start-up under srun (nor its PMI needs)
    exec $SRUN "$SSFSRVM" sweep "$CASE" $VARY --index "$SLURM_ARRAY_TASK_ID" --quiet --out "$OUT"
    ;;
  *)
    echo "usage: $0 [submit | merge]  (no argument: an array task)" >&2
    exit 2
    ;;
esac
