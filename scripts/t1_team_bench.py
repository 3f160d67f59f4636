#!/usr/bin/env python3
"""Cycles/s of a team of two T1 agents on one RCSSServerMJ-protocol server.

shared/rcssservermj/agent.py bench drives one agent; this drives two (Blue 1 and Blue 2, the
prepare stand, beamed 2 m apart) with agent.py's own server start-up, connection and messages:
the real server (`python3 -m rcsssmj --sync --no-realtime`) by default, or another through
RCSSSMJ_SERVER_CMD as agent.py takes it (e.g. `skillopt serve --protocol rcssservermj --robots
2 --agent-port {aport} --monitor-port {mport}`).

    python3 scripts/t1_team_bench.py --cycles 2000 --runs 2 [--aport P --mport Q]
"""
import argparse
import json
import os
import select
import statistics
import sys
import time

# agent.py: RCSSSMJ_HARNESS_DIR, else ../shared/rcssservermj beside the repository (a git
# worktree one level deeper: ../../shared).
_here = os.path.dirname(os.path.abspath(__file__))
for _d in [os.path.join(_here, '..', '..', '..', 'shared', 'rcssservermj'),
           os.path.join(_here, '..', '..', 'shared', 'rcssservermj'),
           os.environ.get('RCSSSMJ_HARNESS_DIR', '')]:
    if _d and os.path.exists(os.path.join(_d, 'agent.py')):
        sys.path.insert(0, _d)
import agent  # noqa: E402


def server_cpu_s(pid: int) -> float:
    """User + system CPU of the server process so far, s (/proc/PID/stat)."""
    with open(f'/proc/{pid}/stat') as f:
        fields = f.read().rsplit(')', 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf('SC_CLK_TCK')


def episode(a: argparse.Namespace) -> dict:
    srv = agent.Server(a.aport, a.mport, False, cpu=a.server_cpu)
    try:
        stand = agent.motor_msg(agent.stand_targets())
        p = agent.Conn('127.0.0.1', a.aport)
        p.send('(init T1 Blue 1)')
        p.recv()
        q = agent.Conn('127.0.0.1', a.aport, settle=0.0)
        q.send('(init T1 Blue 2)')
        # q is activated at the start of a cycle; p steps until q's first perception.
        for _ in range(200):
            p.send('(beam -5 0 0)' + stand)
            p.recv()
            if select.select([q.sock], [], [], 0.05)[0]:
                q.recv()
                break
        else:
            raise RuntimeError('the second agent got no perception')
        p.send(stand)
        q.send('(beam -5 2 0)' + stand)
        for i in range(1, a.warmup + a.cycles + 1):
            if i == a.warmup + 1:
                t0 = time.perf_counter()
                s0 = server_cpu_s(srv.proc.pid)
            sp, sq = agent.parse_state(p.recv()), agent.parse_state(q.recv())
            p.send(stand)
            q.send(stand)
        t1 = time.perf_counter()
        s1 = server_cpu_s(srv.proc.pid)
        sp, sq = agent.parse_state(p.recv()), agent.parse_state(q.recv())
        p.close()
        q.close()
    finally:
        srv.stop()
    return {'cycles': a.cycles, 'seconds': t1 - t0, 'cycles_per_s': a.cycles / (t1 - t0),
            'server_cpu_ms_per_cycle': 1000 * (s1 - s0) / a.cycles,
            'torso_1': sp['pos'], 'torso_2': sq['pos'], 'now': sp['now']}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument('--cycles', type=int, default=2000)
    ap.add_argument('--warmup', type=int, default=50)
    ap.add_argument('--runs', type=int, default=2)
    ap.add_argument('--aport', type=int, default=60000)
    ap.add_argument('--mport', type=int, default=60001)
    ap.add_argument('--server-cpu', default=None)
    a = ap.parse_args()
    res = []
    for _ in range(a.runs):
        la = ' '.join(f'{x:.2f}' for x in os.getloadavg())
        out = episode(a)
        out['loadavg_before'] = la
        res.append(out)
        print(json.dumps(out), flush=True)
    print(json.dumps({'agents': 2, 'runs': a.runs,
                      'median_cycles_per_s': statistics.median(r['cycles_per_s'] for r in res)}))


if __name__ == '__main__':
    main()
