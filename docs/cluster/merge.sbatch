#!/bin/bash
# Merges the shards of docs/cluster/sweep.sbatch once its array has finished:
#   sbatch --dependency=afterok:$jobid docs/cluster/merge.sbatch
#SBATCH --job-name=deft-sweep-merge
#SBATCH --cpus-per-task=1
#SBATCH --mem=1G
#SBATCH --time=00:10:00
#SBATCH --output=results/slurm-merge-%j.out

set -euo pipefail
deft sweep merge results/shard-*-of-*.csv \
    --csv results/grasp-friction.csv \
    --summary results/grasp-friction.summary.json
