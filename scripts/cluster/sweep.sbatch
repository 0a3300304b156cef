#!/bin/bash
# A vbix sweep as a Slurm job array: each array task computes one shard of
# the grid (rows K, K+N, K+2N, ...; K and N from SLURM_ARRAY_TASK_ID, _MIN,
# _STEP and _COUNT, so --array=0-15 and --array=1-16 both give 16 shards)
# into $VBIX_SHARDS/part-<task id>.jsonl, a row at a time. A task that is
# stopped (time limit, preemption, node failure) loses at most the row it
# was computing: when it runs again (requeued, or submitted again with the
# same --array) it resumes its file. Then merge on any machine:
#
#   sbatch --array=0-15 scripts/cluster/sweep.sbatch pakrashi \
#       --vary crack.depth=0:0.35:0.05 --vary vehicle.v0=40:120:2km/h
#   vbix merge shards/part-*.jsonl --csv fig8.csv     # what `vbix sweep --csv` writes
#
# The arguments are those of `vbix sweep` without its output options. Every
# task must see the same vbix, presets and road.file: the shards carry a
# hash of the sweep's definition (parameters, axes, road file, vbix
# version) and `vbix merge` refuses shards that differ, a grid index
# missing or twice. One task again alone: `scontrol requeue JOBID_TASK`
# (keeps the array's size), or `sbatch --array=TASK ... --shard K/N ...`.
#
# Environment: VBIX (default: vbix on the PATH), VBIX_SHARDS (default
# shards, under the submission directory). Rows that fail (a parameter out
# of range) are kept with their error and make the task exit 2.
#SBATCH --job-name=vbix-sweep
#SBATCH --cpus-per-task=1
#SBATCH --output=vbix-sweep-%A_%a.log
#SBATCH --open-mode=append
#SBATCH --requeue
set -euo pipefail

if [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
	echo "sweep.sbatch: not an array task: submit with sbatch --array=0-(N-1)" >&2
	exit 1
fi
vbix=${VBIX:-vbix}
shards=${VBIX_SHARDS:-shards}
mkdir -p "$shards"
exec "$vbix" sweep "$@" --jobs "${SLURM_CPUS_PER_TASK:-1}" --resume "$shards/part-$SLURM_ARRAY_TASK_ID.jsonl"
