#!/bin/bash
# A deft sweep as a Slurm job array: task K of N runs the K-th deterministic slice of the
# trials; once every task has finished, `merge.sbatch` (submitted with a dependency on
# this array) combines the slices into exactly what `deft sweep` gives on one machine.
#
#   jobid=$(sbatch --parsable docs/cluster/sweep.sbatch)
#   sbatch --dependency=afterok:$jobid docs/cluster/merge.sbatch
#
# Each task uses every core Slurm gives it (DEFT_WORKERS); the results do not depend
# on how many that is.
#SBATCH --job-name=deft-sweep
#SBATCH --array=1-8
#SBATCH --cpus-per-task=4
#SBATCH --mem=1G
#SBATCH --time=01:00:00
#SBATCH --output=results/slurm-%A_%a.out

set -euo pipefail
SWEEP=tasks/library/sweeps/grasp_friction.sweep.ron
SHARDS=${SLURM_ARRAY_TASK_COUNT}
K=${SLURM_ARRAY_TASK_ID}
mkdir -p results
export DEFT_WORKERS=${SLURM_CPUS_PER_TASK}
deft sweep "$SWEEP" --quiet --shard "$K/$SHARDS" \
    --csv "results/shard-$K-of-$SHARDS.csv" \
    --summary "results/shard-$K-of-$SHARDS.summary.json"
