#!/bin/bash
# A Slurm job array of skillopt workers: each array task is one `skillopt-worker`
# with all the CPUs of its allocation, joining a coordinator that was started with
# `skillopt optimize --listen 0.0.0.0:7878 ...` on a host the compute nodes reach.
#
#   SKILLOPT_COORDINATOR=head01:7878 SKILLOPT_TOKEN_FILE=~/.skillopt-token \
#     sbatch --array=0-15 deploy/slurm/skillopt-worker.sbatch
#
# The token is read from a file only you can read (chmod 600) rather than passed on
# the command line, where every user of the cluster would see it (`squeue`, `ps`).
# Workers exit 0 when the coordinator ends the run, so the array finishes with it;
# cancel early with `scancel <jobid>` (the coordinator re-queues their trials).
# docs/distributed.md explains the rest.
#SBATCH --job-name=skillopt-worker
#SBATCH --array=0-7
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=4
#SBATCH --mem-per-cpu=512M
#SBATCH --time=08:00:00
#SBATCH --output=skillopt-worker-%A_%a.log

set -euo pipefail

: "${SKILLOPT_COORDINATOR:?set SKILLOPT_COORDINATOR=host:port of the coordinator}"
if [[ -n "${SKILLOPT_TOKEN_FILE:-}" ]]; then
    SKILLOPT_TOKEN="$(<"${SKILLOPT_TOKEN_FILE}")"
    export SKILLOPT_TOKEN
fi
: "${SKILLOPT_TOKEN:?set SKILLOPT_TOKEN_FILE (or SKILLOPT_TOKEN) to the coordinator token}"

# The binary: on PATH, or wherever SKILLOPT_WORKER_BIN points (e.g. target/release).
worker="${SKILLOPT_WORKER_BIN:-skillopt-worker}"

exec "${worker}" \
    --connect "${SKILLOPT_COORDINATOR}" \
    --threads "${SLURM_CPUS_PER_TASK:-1}" \
    --name "slurm-${SLURM_ARRAY_JOB_ID:-0}_${SLURM_ARRAY_TASK_ID:-0}@$(hostname)"
