#!/usr/bin/env bash
# A skill on the real SimSpark (rcssserver3d 0.7.3): 4 x 5 seeds, a fresh server per 5 seeds
# (0.7.3 aborts after about seven agent reconnects), on ports 3330+k / 3430+k.
# Usage: scripts/simspark-validate.sh FILE SCENARIO [ROUNDS [RUN_ARGS...]]   (one JSON line per
# trial; RUN_ARGS go to `skillopt run`, e.g. --agent-noise)
set -u
file=$1; scenario=$2; rounds=${3:-4}
. /work/shared/simspark/env.sh
bin=${SKILLOPT:-target/release/skillopt}
for k in $(seq 0 $((rounds - 1))); do
  ap=$((3330 + k)); mp=$((3430 + k))
  ready=$(mktemp)
  nice -n 10 python3 /work/shared/simspark/agent.py serve --agent-port $ap --monitor-port $mp >"$ready" 2>&1 &
  spid=$!
  # Until the server says it is ready (its first line), at most 30 s: a fixed 3 s lost whole
  # rounds on a loaded machine.
  for _ in $(seq 60); do grep -q '"ready": true' "$ready" && break; sleep 0.5; done
  rm -f "$ready"
  nice -n 10 "$bin" run "$file" --scenario "$scenario" --server 127.0.0.1:$ap --monitor 127.0.0.1:$mp "${@:4}" \
    --seed $((5 * k)) --repeat 5 --json 2>&1 | grep '^{' 
  # agent.py serve stops on SIGINT; once it did not (session 12): SIGTERM after 10 s.
  kill -INT $spid 2>/dev/null
  for _ in $(seq 20); do kill -0 $spid 2>/dev/null || break; sleep 0.5; done
  kill -TERM $spid 2>/dev/null; wait $spid 2>/dev/null
done
