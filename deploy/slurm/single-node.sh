#!/bin/bash
# A single-node Slurm on this machine, used to run deploy/slurm/skillopt-worker.sbatch for
# real: starts munged, slurmctld and slurmd (Debian's slurm-wlm + munge), a coordinator
# (`skillopt optimize --listen 127.0.0.1:0 --local-workers 0`), submits the worker job
# array against it, then runs the same config with the same seed on local workers and
# checks the two results.json agree (best score, best decision vector, trial count).
#
#   deploy/slurm/single-node.sh [--install] [options]     (as root; see --help)
#
# Everything stays on this host: slurmctld and slurmd bind 127.0.0.1 (NodeName and
# SlurmctldHost are `localhost`, CommunicationParameters=NoInAddrAny,NoCtldInAddrAny),
# munged listens on a Unix socket in the work directory, the coordinator binds loopback.
# Config, state, spool, logs, munge key and socket all live in one work directory
# (SLURM_CONF points the client commands at it; nothing is written to /etc/slurm or
# /etc/munge). The daemons run in the foreground as children of this script and are
# stopped on every exit path (trap). Needs root: slurmd starts jobs as their user.
# docs/distributed.md ("Slurm") has the figures of a run.

set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
install=0
config="${repo}/configs/demo.toml"
iterations=6
seed=7
tasks=2
cpus_per_task=1
bin_dir="${repo}/target/release"
work=""
keep=0
run_timeout_s=900
ctld_port=6817
slurmd_port=6818

usage() {
    cat <<EOF
usage: $0 [options]
  --install          apt-get update and install slurm-wlm, munge and jq first (Debian)
  --config FILE      optimizer config [configs/demo.toml]
  --iterations N     iterations (replaces the config's n_max) [${iterations}]
  --seed S           run seed [${seed}]
  --tasks N          job-array size, one skillopt-worker per task [${tasks}]
  --cpus-per-task N  CPUs (= worker threads) per task [${cpus_per_task}]
  --bin-dir DIR      where skillopt and skillopt-worker are [target/release]
  --work-dir DIR     keep everything (configs, logs, both runs) in DIR [a temporary
                     directory, removed at the end unless --keep]
  --keep             do not remove the temporary work directory
  --timeout S        bound on each optimization run, in seconds [${run_timeout_s}]
  --ports C,D        slurmctld and slurmd ports [${ctld_port},${slurmd_port}]
Exit status: 0 when the Slurm run's result equals the local run's, 1 otherwise.
EOF
}

while [[ $# -gt 0 ]]; do
    case "$1" in
        --install) install=1 ;;
        --config) config="$2"; shift ;;
        --iterations) iterations="$2"; shift ;;
        --seed) seed="$2"; shift ;;
        --tasks) tasks="$2"; shift ;;
        --cpus-per-task) cpus_per_task="$2"; shift ;;
        --bin-dir) bin_dir="$2"; shift ;;
        --work-dir) work="$2"; keep=1; shift ;;
        --keep) keep=1 ;;
        --timeout) run_timeout_s="$2"; shift ;;
        --ports) ctld_port="${2%,*}"; slurmd_port="${2#*,}"; shift ;;
        -h|--help) usage; exit 0 ;;
        *) echo "$0: unknown option $1" >&2; usage >&2; exit 2 ;;
    esac
    shift
done

say() { echo "single-node.sh: $*" >&2; }
die() { say "error: $*"; exit 1; }

# The daemons live in /usr/sbin, which a non-login root shell may lack.
PATH="${PATH}:/usr/sbin:/sbin"
[[ ${EUID} -eq 0 ]] || die "run as root (slurmd must be root to start jobs)"

if [[ ${install} -eq 1 ]]; then
    missing=()
    for p in slurm-wlm munge jq; do
        dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
    done
    if [[ ${#missing[@]} -gt 0 ]]; then
        say "installing ${missing[*]}"
        apt-get update
        # The packages' own services are not needed (and policy-rc.d may refuse them):
        # this script starts the daemons itself, with its own configuration.
        DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}"
    fi
fi
for c in munged munge unmunge slurmctld slurmd sbatch sinfo squeue scontrol scancel jq timeout; do
    command -v "$c" >/dev/null || die "$c not found (Debian: --install, or apt-get install slurm-wlm munge jq)"
done
for b in skillopt skillopt-worker; do
    [[ -x "${bin_dir}/$b" ]] || die "${bin_dir}/$b missing (cargo build --release -p skillopt-cli)"
done
[[ -r "${config}" ]] || die "cannot read config ${config}"
config="$(cd "$(dirname "${config}")" && pwd)/$(basename "${config}")"
for port in "${ctld_port}" "${slurmd_port}"; do
    if (exec 3<>"/dev/tcp/127.0.0.1/${port}") 2>/dev/null; then
        die "port ${port} on 127.0.0.1 is in use (another Slurm?); choose others with --ports"
    fi
done

if [[ -z "${work}" ]]; then
    work="$(mktemp -d /tmp/skillopt-slurm.XXXXXX)"
else
    # A used one would hold another run's Slurm state and run directories.
    [[ ! -e "${work}" || -z "$(ls -A "${work}")" ]] || die "--work-dir ${work} is not empty"
    mkdir -p "${work}"
    work="$(cd "${work}" && pwd)"
fi
# munged refuses a socket directory that is not searchable by everyone, and a key that
# anyone but its owner can read.
chmod 755 "${work}"
mkdir -p "${work}"/{etc,state,spool,log,munge,munge-key,jobs}
chmod 700 "${work}/munge-key"

daemons=()
job_id=""
cleanup() {
    local rc=$?
    trap - EXIT INT TERM
    if [[ -n "${job_id}" ]]; then
        # Cancelled tasks are killed by slurmd's step daemons: keep slurmd up until
        # they are gone (bounded), or the workers would outlive it.
        scancel "${job_id}" 2>/dev/null || true
        wait_for 30 "the cancelled job to end" not_array_alive || true
    fi
    if [[ -n "${coordinator_pid:-}" ]]; then
        kill "${coordinator_pid}" 2>/dev/null || true
        wait "${coordinator_pid}" 2>/dev/null || true
    fi
    # slurmd, then slurmctld, then munged (they were started in that reverse order).
    local i
    for ((i = ${#daemons[@]} - 1; i >= 0; i--)); do
        kill "${daemons[i]}" 2>/dev/null || true
        wait "${daemons[i]}" 2>/dev/null || true
    done
    if [[ ${keep} -eq 0 ]]; then
        rm -rf "${work}"
    else
        say "work directory kept: ${work}"
    fi
    exit "${rc}"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

# Polls CONDITION (a command) every 0.2 s until it succeeds or SECONDS pass.
wait_for() {
    local seconds="$1" what="$2"
    shift 2
    local deadline=$((SECONDS + seconds))
    until "$@"; do
        ((SECONDS < deadline)) || { say "timed out after ${seconds} s waiting for ${what}"; return 1; }
        sleep 0.2
    done
}
# Seconds since START (an EPOCHREALTIME value), to 0.1 s.
elapsed_s() { awk -v a="$1" -v b="${EPOCHREALTIME}" 'BEGIN { printf "%.1f", b - a }'; }
alive() { kill -0 "$1" 2>/dev/null; }
array_alive() { [[ -n "$(squeue -h -j "${job_id}" -o %i 2>/dev/null)" ]]; }
not_array_alive() { ! array_alive; }
tail_logs() { for f in "$@"; do [[ -f "$f" ]] && { echo "== $f"; tail -n 20 "$f"; }; done >&2; }

# --- munge -----------------------------------------------------------------------------
sock="${work}/munge/munge.socket"
dd if=/dev/urandom of="${work}/munge-key/munge.key" bs=1024 count=1 status=none
chmod 600 "${work}/munge-key/munge.key"
munged --foreground --socket="${sock}" --key-file="${work}/munge-key/munge.key" \
    --pid-file="${work}/munge/munged.pid" --seed-file="${work}/munge/munged.seed" \
    --log-file="${work}/log/munged.log" >"${work}/log/munged.out" 2>&1 &
daemons+=($!)
munge_ok() { alive "${daemons[0]}" && munge -n -S "${sock}" 2>/dev/null | unmunge -S "${sock}" >/dev/null 2>&1; }
wait_for 20 "munged" munge_ok || { tail_logs "${work}/log/munged.out"; exit 1; }

# --- slurm.conf ------------------------------------------------------------------------
# The CPUs slurmd will find (a node reporting fewer than configured is drained).
cpus="$(slurmd -C | sed -n 's/.*CPUs=\([0-9]*\).*/\1/p' | head -n 1)"
[[ -n "${cpus}" ]] || die "slurmd -C did not report CPUs"
(( tasks * cpus_per_task <= cpus )) ||
    say "note: ${tasks} tasks x ${cpus_per_task} CPUs > ${cpus} CPUs: some tasks wait for others"
export SLURM_CONF="${work}/etc/slurm.conf"
cat >"${SLURM_CONF}" <<EOF
# Written by deploy/slurm/single-node.sh: one node, this host, loopback only.
ClusterName=skillopt-local
# localhost rather than the host name: it always resolves to 127.0.0.1, and with
# NoInAddrAny/NoCtldInAddrAny the daemons bind that address instead of 0.0.0.0.
SlurmctldHost=localhost
CommunicationParameters=NoInAddrAny,NoCtldInAddrAny
SlurmctldPort=${ctld_port}
SlurmdPort=${slurmd_port}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=${sock}
StateSaveLocation=${work}/state
SlurmdSpoolDir=${work}/spool
SlurmctldPidFile=${work}/state/slurmctld.pid
SlurmdPidFile=${work}/spool/slurmd.pid
SlurmctldLogFile=${work}/log/slurmctld.log
SlurmdLogFile=${work}/log/slurmd.log
# No cgroups: plain process tracking, no task binding, no accounting.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
SwitchType=switch/none
# CPUs are the consumable: two 1-CPU tasks run side by side on a 2-CPU node.
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
NodeName=localhost NodeAddr=127.0.0.1 CPUs=${cpus} RealMemory=1024 State=UNKNOWN
PartitionName=local Nodes=localhost Default=YES MaxTime=01:00:00 State=UP
EOF

# --- slurmctld, slurmd ---------------------------------------------------------------
t_start=${EPOCHREALTIME}
slurmctld -D -f "${SLURM_CONF}" >"${work}/log/slurmctld.out" 2>&1 &
daemons+=($!)
slurmd -D -N localhost -f "${SLURM_CONF}" >"${work}/log/slurmd.out" 2>&1 &
daemons+=($!)
node_idle() {
    alive "${daemons[1]}" && alive "${daemons[2]}" &&
        [[ "$(sinfo -h -n localhost -o %T 2>/dev/null)" == idle ]]
}
wait_for 60 "the node to be idle" node_idle || {
    tail_logs "${work}"/log/slurm*.out "${work}"/log/slurm*.log
    exit 1
}
node_up_s="$(elapsed_s "${t_start}")"
versions="$(sinfo -V), $(munged -V 2>&1 | head -n 1)"
say "node localhost idle after ${node_up_s} s (${versions})"

# --- the coordinator and the job array ---------------------------------------------
umask 077
head -c 32 /dev/urandom | od -An -tx1 | tr -d ' \n' >"${work}/token"
umask 022
# The runs read the token from the environment; only their processes get it (an
# environment is not shown to other users, a command line is). Each run is bounded by
# `timeout`, which passes on the signals it gets to skillopt.
optimize=(timeout --signal=INT --kill-after=10 "${run_timeout_s}"
    "${bin_dir}/skillopt" optimize "${config}" --seed "${seed}" --iterations "${iterations}"
    --listen 127.0.0.1:0 --no-motion --log info)
SKILLOPT_TOKEN="$(<"${work}/token")" "${optimize[@]}" --local-workers 0 --out "${work}/slurm-run" \
    </dev/null >"${work}/log/coordinator.log" 2>&1 &
coordinator_pid=$!
listening() {
    alive "${coordinator_pid}" && grep -q '^coordinator listening on ' "${work}/log/coordinator.log"
}
wait_for 60 "the coordinator to listen" listening || { tail_logs "${work}/log/coordinator.log"; exit 1; }
addr="$(sed -n 's/^coordinator listening on \([0-9.]*:[0-9]*\).*/\1/p' "${work}/log/coordinator.log" | head -n 1)"
say "coordinator on ${addr}; submitting ${tasks} worker tasks"

t_run=${EPOCHREALTIME}
job_id="$(
    cd "${work}/jobs" &&
        env -u SKILLOPT_TOKEN SKILLOPT_COORDINATOR="${addr}" SKILLOPT_TOKEN_FILE="${work}/token" \
            SKILLOPT_WORKER_BIN="${bin_dir}/skillopt-worker" \
            sbatch --parsable --array="0-$((tasks - 1))" --cpus-per-task="${cpus_per_task}" \
            --mem-per-cpu=256M --time=00:30:00 \
            --output="${work}/jobs/skillopt-worker-%A_%a.log" \
            "${repo}/deploy/slurm/skillopt-worker.sbatch"
)"
job_id="${job_id%%;*}"
say "job array ${job_id} submitted"

# The coordinator ends when the optimization does (bounded by its timeout). If every
# array task ended first, no worker is left to finish it: stop waiting then.
while alive "${coordinator_pid}"; do
    if ! array_alive; then
        sleep 2 # a worker's last result may still be in flight; then judge
        alive "${coordinator_pid}" || break
        tail_logs "${work}/log/coordinator.log" "${work}"/jobs/*.log
        die "every array task ended while the coordinator still runs"
    fi
    sleep 0.5
done
coordinator_rc=0
wait "${coordinator_pid}" || coordinator_rc=$?
coordinator_pid=""
slurm_run_s="$(elapsed_s "${t_run}")"
[[ ${coordinator_rc} -eq 0 ]] || {
    tail_logs "${work}/log/coordinator.log" "${work}"/jobs/*.log
    die "the coordinator exited ${coordinator_rc}"
}
wait_for 60 "the array tasks to end" not_array_alive || { tail_logs "${work}"/jobs/*.log; exit 1; }
# One line per array task: JobState and ExitCode as Slurm recorded them.
task_states="$(scontrol -o show job "${job_id}" | sed -n 's/.*ArrayTaskId=\([0-9]*\) .*JobState=\([A-Z]*\) .*ExitCode=\([0-9:]*\) .*/task \1: \2 \3/p' | sort)"
job_id="" # ended: nothing to cancel

# --- the local run ---------------------------------------------------------------------
local_threads=$((tasks * cpus_per_task))
say "local run: --local-workers ${local_threads}"
SKILLOPT_TOKEN="$(<"${work}/token")" "${optimize[@]}" --local-workers "${local_threads}" \
    --out "${work}/local-run" </dev/null >"${work}/log/local.log" 2>&1 ||
    { tail_logs "${work}/log/local.log"; die "the local run failed"; }

# --- compare and report ---------------------------------------------------------------
# results.json without its timings (per-iteration best and mean scores, best score and
# iteration, trials run, seeds, config) and the checkpoint's best decision vector.
summary() { # RUN_DIR
    jq -c -S 'del(.wall_time_s, .trials_per_s)' "$1/results.json" | sha256sum | cut -c1-16
    jq -c '{best_score, best_iteration, trials_run}' "$1/results.json"
    jq -c '{best_x: .best.x}' "$1/checkpoint.json"
}
slurm_result="$(summary "${work}/slurm-run")"
local_result="$(summary "${work}/local-run")"
best_skill="$(find "${work}/slurm-run" -maxdepth 1 -name 'best-*.xml' -printf '%f\n' | head -n 1)"
session_line() { grep '^this session: ' "$1" | tail -n 1; }

echo "== single-node Slurm: ${versions}, ${cpus} CPUs, node idle after ${node_up_s} s"
echo "config ${config#"${repo}/"}, seed ${seed}, ${iterations} iterations"
echo "slurm run (coordinator --local-workers 0, job array ${tasks} x ${cpus_per_task} CPU):"
echo "  $(session_line "${work}/log/coordinator.log") [sbatch to coordinator exit: ${slurm_run_s} s]"
echo "  ${task_states//$'\n'/$'\n'  }"
sed -n 's/\x1b\[[0-9;]*m//g; s/^[^ ]* *INFO \(worker .* joined .*\)/  coordinator: \1/p' "${work}/log/coordinator.log"
for f in "${work}"/jobs/skillopt-worker-*.log; do
    echo "  $(basename "$f"):"
    head -n 20 "$f" | sed 's/^/    /'
done
echo "local run (--local-workers ${local_threads}):"
echo "  $(session_line "${work}/log/local.log")"
echo "slurm run: ${slurm_result//$'\n'/ }"
echo "local run: ${local_result//$'\n'/ }"
ok=1
[[ "$(echo "${task_states}" | grep -c 'COMPLETED 0:0')" -eq ${tasks} ]] || { say "not every array task completed with 0:0"; ok=0; }
[[ "${slurm_result}" == "${local_result}" && "${slurm_result}" != *null* ]] || { say "the results differ"; ok=0; }
if [[ -z "${best_skill}" ]] || ! cmp -s "${work}/slurm-run/${best_skill}" "${work}/local-run/${best_skill}"; then
    say "the best skill files differ (or are missing)"
    ok=0
fi
if [[ ${ok} -eq 1 ]]; then
    echo "RESULT: equal (results.json but its timings, best decision vector, ${best_skill}: Slurm run = local run)"
else
    echo "RESULT: DIFFERENT"
    exit 1
fi
