#!/usr/bin/env bash
# skillopt's simulator against MuJoCo on the same Nao, side by side in one sitting, one core
# each (both pinned to the same CPU, runs alternated so both see the same machine load).
#
#   scripts/bench-compare.sh [--runs N] [--seconds S] [--cpu C]
#
# skillopt: `skillopt bench sim --scenario standing|getup-back --json` (release build).
# MuJoCo:   bench.py of the MuJoCo Nao (nao.xml, generated from the same robot facts,
#           ../shared/reference/nao-model.md; 5 ms steps, 4 mj_step per 20 ms cycle), its
#           "pure mj_step" figure (the recorded commands replayed: MuJoCo's own cost).
#           Set MUJOCO_NAO_DIR (default: ../shared/mujoco_nao beside the repository or its
#           worktree directory) and have
#           `python3 -c 'import mujoco'` work (pip install mujoco numpy).
# Workloads: (a) standing in the zero pose under holding commands, 20 s simulated, both;
#           (b) a get-up from lying on the back: skillopt's `getup-back` scenario (a looping
#           keyframe tuck-push-stretch) against MuJoCo's FCPCodebase Get_Up_Back (r1) + 2 s
#           hold, if a get-up skill file is given (GETUP_SKILL=path, or found in the
#           FCPCodebase mirror); similar contact-rich motions, not the same commands.
# Prints cycles/s (median of the runs) and the ratio skillopt / MuJoCo per workload.
# SKILLOPT_BENCH_ARGS adds flags to skillopt's `bench sim` (e.g. a `--physics` variant).
set -euo pipefail

runs=3
seconds=20
cpu=0
while [ $# -gt 0 ]; do
    case "$1" in
        --runs) runs="$2"; shift 2 ;;
        --seconds) seconds="$2"; shift 2 ;;
        --cpu) cpu="$2"; shift 2 ;;
        -h|--help) sed -n '2,20p' "$0"; exit 0 ;;
        *) echo "bench-compare.sh: unknown argument '$1' (expected --runs N, --seconds S, --cpu C)" >&2; exit 2 ;;
    esac
done

root="$(cd "$(dirname "$0")/.." && pwd)"
mj_dir="${MUJOCO_NAO_DIR:-}"
if [ -z "$mj_dir" ]; then
    # ../shared beside the repository (or beside its worktree directory)
    for d in "$root/../shared/mujoco_nao" "$root/../../shared/mujoco_nao"; do
        [ -f "$d/bench.py" ] && { mj_dir="$d"; break; }
    done
    mj_dir="${mj_dir:-$root/../shared/mujoco_nao}"
fi
if [ ! -f "$mj_dir/bench.py" ]; then
    echo "bench-compare.sh: no MuJoCo Nao bench at $mj_dir/bench.py (set MUJOCO_NAO_DIR)" >&2
    exit 1
fi
if ! python3 -c 'import mujoco, numpy' 2>/dev/null; then
    echo "bench-compare.sh: python3 cannot import mujoco and numpy (pip install mujoco numpy)" >&2
    exit 1
fi

skill="${GETUP_SKILL:-}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fcp_git="${FCP_GIT_DIR:-/work/.mirror/m-abr+FCPCodebase/repo}"
if [ -z "$skill" ] && [ -d "$fcp_git" ]; then
    if git --git-dir="$fcp_git" show HEAD:behaviors/slot/r1/Get_Up_Back.xml >"$tmp/Get_Up_Back.xml" 2>/dev/null; then
        skill="$tmp/Get_Up_Back.xml"
    fi
fi

(cd "$root" && cargo build --release -q -p skillopt-cli --bin skillopt)
skillopt="$root/target/release/skillopt"

median() { sort -g | awk '{a[NR]=$1} END {if (NR == 0) print "nan"; else if (NR % 2) print a[(NR+1)/2]; else print (a[NR/2]+a[NR/2+1])/2}'; }

echo "machine: $(nproc) CPUs, load average $(cut -d' ' -f1-3 /proc/loadavg); pinned to CPU $cpu; $runs runs each, alternated"
: >"$tmp/so_standing"; : >"$tmp/so_getup"; : >"$tmp/mj_standing"; : >"$tmp/mj_getup"
for r in $(seq "$runs"); do
    for scenario in standing getup-back; do
        # SKILLOPT_BENCH_ARGS: extra `bench sim` flags, e.g. "--physics condensed_motor_contacts
        # --pgs-iterations 8" (a physics variant against the same MuJoCo runs).
        # shellcheck disable=SC2086
        taskset -c "$cpu" "$skillopt" bench sim --scenario "$scenario" --seconds "$seconds" --json ${SKILLOPT_BENCH_ARGS:-} \
            | python3 -c 'import json,sys; print(round(json.load(sys.stdin)["cycles_per_s"]))' \
            >>"$tmp/so_${scenario%%-*}"
    done
    args=(--dt 0.005 --runs 1)
    [ -n "$skill" ] && args+=(--skill "$skill")
    # bench.py pins itself to CPU 0; taskset first so --cpu is honoured where it differs.
    out="$(cd "$mj_dir" && taskset -c "$cpu" python3 bench.py "${args[@]}")"
    echo "$out" | awk '/^stand/ {for (i=1;i<=NF;i++) if ($i=="pure") print $(i+2)}' >>"$tmp/mj_standing"
    echo "$out" | awk '/^getup/ {for (i=1;i<=NF;i++) if ($i=="pure") print $(i+2)}' >>"$tmp/mj_getup"
    echo "run $r/$runs: skillopt standing $(tail -1 "$tmp/so_standing"), getup-back $(tail -1 "$tmp/so_getup"); mujoco standing $(tail -1 "$tmp/mj_standing")${skill:+, getup $(tail -1 "$tmp/mj_getup")}"
done

so_s=$(median <"$tmp/so_standing"); mj_s=$(median <"$tmp/mj_standing")
so_g=$(median <"$tmp/so_getup"); mj_g=$(median <"$tmp/mj_getup")
printf '%-10s %16s %16s %8s\n' workload "skillopt cyc/s" "mujoco cyc/s" ratio
printf '%-10s %16.0f %16.0f %8.2f\n' standing "$so_s" "$mj_s" "$(awk -v a="$so_s" -v b="$mj_s" 'BEGIN {print a/b}')"
if [ -n "$skill" ]; then
    printf '%-10s %16.0f %16.0f %8.2f\n' get-up "$so_g" "$mj_g" "$(awk -v a="$so_g" -v b="$mj_g" 'BEGIN {print a/b}')"
else
    printf '%-10s %16.0f %16s %8s\n' get-up "$so_g" "(no skill)" "-"
    echo "no get-up skill for MuJoCo: set GETUP_SKILL=path/to/Get_Up_Back.xml (FCPCodebase behaviors/slot/r1)"
fi
