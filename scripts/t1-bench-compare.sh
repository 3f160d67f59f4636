#!/usr/bin/env bash
# skillopt's T1 against bare MuJoCo (rcsssmj's own model) on the same workloads, side by side in
# one sitting, both pinned to the same CPU, runs alternated so both see the same machine load.
#
#   scripts/t1-bench-compare.sh [--runs N] [--loops L] [--cpu C]
#
# Workloads: (a) standing: `skillopt bench sim --robot t1 --scenario standing` against
#           `../shared/rcssservermj/agent.py raw` (prepare stand, PD by actuators);
#           (b) a get-up: the recorded RCSSServerMJ trace tests/golden/rcssservermj/getup_back.csv
#           (beam, fall, get-up attempt: contact-rich), its commands replayed open loop on both
#           (`skillopt-fidelity`'s example t1_trace_bench, scripts/t1_mj_trace_bench.py).
# Needs `pip install mujoco==3.5.0 rcsssmj==0.2.1 numpy`. Prints the medians and the ratios.
set -euo pipefail
runs=3
loops=10
cpu=0
while [ $# -gt 0 ]; do
    case "$1" in
        --runs) runs="$2"; shift 2 ;;
        --loops) loops="$2"; shift 2 ;;
        --cpu) cpu="$2"; shift 2 ;;
        -h|--help) sed -n '2,14p' "$0"; exit 0 ;;
        *) echo "unknown argument $1" >&2; exit 2 ;;
    esac
done
root="$(cd "$(dirname "$0")/.." && pwd)"
shared="${SHARED_DIR:-$root/../shared}"
[ -d "$shared/rcssservermj" ] || shared="$root/../../shared"
cd "$root"
# Two builds: with `--example` cargo builds only the examples of the packages named, so one
# command with both packages left target/release/skillopt stale.
cargo build --release -q -p skillopt-cli --bin skillopt
cargo build --release -q -p skillopt-fidelity --example t1_trace_bench
median() { sort -n | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
num() { python3 -c 'import json,sys; print(json.loads(sys.stdin.read().strip().splitlines()[-1])[sys.argv[1]])' "$1"; }
s_stand=(); m_stand=(); s_getup=(); m_getup=()
for _ in $(seq "$runs"); do
    s_stand+=("$(taskset -c "$cpu" target/release/skillopt bench sim --robot t1 --scenario standing --seconds 60 --json | num cycles_per_s)")
    m_stand+=("$(python3 "$shared/rcssservermj/agent.py" raw --cycles 3000 --runs 1 --agent-cpu "$cpu" 2>/dev/null | num median_cycles_per_s)")
    s_getup+=("$(taskset -c "$cpu" target/release/examples/t1_trace_bench "" "$loops" 1 | num median_cycles_per_s)")
    m_getup+=("$(python3 scripts/t1_mj_trace_bench.py "" "$loops" 1 --cpu "$cpu" 2>/dev/null | num median_cycles_per_s)")
done
ss=$(printf '%s\n' "${s_stand[@]}" | median); ms=$(printf '%s\n' "${m_stand[@]}" | median)
sg=$(printf '%s\n' "${s_getup[@]}" | median); mg=$(printf '%s\n' "${m_getup[@]}" | median)
printf 'T1 standing:  skillopt %s  MuJoCo %s cycles/s  ratio %s  (runs: %s | %s)\n' "$ss" "$ms" \
    "$(python3 -c "print(round($ss/$ms,3))")" "${s_stand[*]}" "${m_stand[*]}"
printf 'T1 get-up:    skillopt %s  MuJoCo %s cycles/s  ratio %s  (runs: %s | %s)\n' "$sg" "$mg" \
    "$(python3 -c "print(round($sg/$mg,3))")" "${s_getup[*]}" "${m_getup[*]}"
