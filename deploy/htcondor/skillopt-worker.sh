#!/bin/sh
# HTCondor wrapper for skillopt-worker: reads the transferred token file into the
# environment (never the command line) and runs the worker on the job's CPUs.
# Arguments: COORDINATOR_HOST:PORT THREADS JOB_ID
set -eu
coordinator="$1"
threads="$2"
job_id="${3:-0.0}"
SKILLOPT_TOKEN="$(cat ./skillopt-token)"
export SKILLOPT_TOKEN
rm -f ./skillopt-token
chmod +x ./skillopt-worker
exec ./skillopt-worker --connect "$coordinator" --threads "$threads" \
    --name "condor-${job_id}@$(hostname)"
