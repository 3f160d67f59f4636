#!/usr/bin/env bash
# Instructions per 20 ms cycle of the simulator, load-independent (valgrind's callgrind counts
# instructions, so other processes on the machine do not change the figure).
#
#   scripts/bench-instructions.sh [BINARY...]
#
# BINARY: builds of `cargo build --release -p skillopt-sim --example cycles` to compare
# (default: target/release/examples/cycles, built first). Per scenario (standing, getup-back,
# T1 standing, T1 get-up-back) the cycles example runs 100 and 600 cycles under callgrind; the
# difference of the two instruction counts / 500 is the cost of one cycle without the set-up (world building,
# settling the start state). Also prints the final state hash of the 600-cycle run: equal hashes
# mean bit-identical trajectories. BENCH_CYCLES_A / BENCH_CYCLES_B (default 100 / 600) change the
# two cycle counts (fewer for a quicker comparison on a loaded machine); BENCH_SCENARIOS (default
# "standing getup-back t1 t1-getup-back") the scenarios.
set -euo pipefail
ca="${BENCH_CYCLES_A:-100}"
cb="${BENCH_CYCLES_B:-600}"
root="$(cd "$(dirname "$0")/.." && pwd)"
if [ $# -eq 0 ]; then
    (cd "$root" && cargo build --release -q -p skillopt-sim --example cycles)
    set -- "$root/target/release/examples/cycles"
fi
command -v valgrind >/dev/null || { echo "bench-instructions.sh: valgrind not found" >&2; exit 1; }
ir() { valgrind --tool=callgrind --callgrind-out-file=/dev/null "$@" 2>&1 | awk '/I *refs:/ {gsub(",", "", $NF); print $NF}'; }
printf '%-14s %16s %18s  %s\n' scenario "instr/cycle" "state hash ($cb)" binary
for bin in "$@"; do
    for scenario in ${BENCH_SCENARIOS:-standing getup-back t1 t1-getup-back}; do
        a=$(ir "$bin" "$scenario" "$ca")
        b=$(ir "$bin" "$scenario" "$cb")
        hash=$("$bin" "$scenario" "$cb" | awk '{print $NF}')
        printf '%-14s %16d %18s  %s\n' "$scenario" $(( (b - a) / (cb - ca) )) "$hash" "$bin"
    done
done
