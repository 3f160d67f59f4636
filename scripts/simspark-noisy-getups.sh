#!/bin/bash
# FC Portugal's get-ups (types 1-3, back and front) on a running real SimSpark with skillopt's
# noise played on the agent's side (`skillopt run --server --agent-noise`), 20 seeds each:
# the oracle's own success rate under the perturbations skillopt's noisy closed loop has
# (docs/fidelity.md, "The oracle under skillopt's noise").
#   . ../shared/simspark/env.sh
#   python3 ../shared/simspark/agent.py serve --agent-port 3300 --monitor-port 3400 &
#   scripts/simspark-noisy-getups.sh            # extra args go to `skillopt run`
# FCPCodebase's slot files: $FCP_SLOT_DIR (default /tmp/fcp-slots/behaviors/slot; GPL-3.0,
# never committed). AGENT=127.0.0.1:3300 MONITOR=127.0.0.1:3400 SEEDS=20 override.
set -euo pipefail
S=${FCP_SLOT_DIR:-/tmp/fcp-slots/behaviors/slot}
AGENT=${AGENT:-127.0.0.1:3300}
MONITOR=${MONITOR:-127.0.0.1:3400}
SEEDS=${SEEDS:-20}
cd "$(dirname "$0")/.."
for side in back front; do
  F=Get_Up_Back.xml; [ $side = front ] && F=Get_Up_Front.xml
  for t in 1 2 3; do
    echo "== $side t$t"
    ./target/release/skillopt run $S/r$t/$F --scenario getup-$side --robot-type $t --server "$AGENT" --monitor "$MONITOR" --seed 0 --repeat "$SEEDS" --agent-noise "$@" 2>&1 | grep -E '^SimSpark seed|experiments on'
  done
done
