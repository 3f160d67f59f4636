"""Records one RCSSServerMJ agent session (rcsssmj 0.2.1, sync mode) as JSON: [[who, text], ...];
who: 'agent>' sent by the agent, 'agent<' received by it, 'monitor<' received on the monitor.
Usage: record_rcssservermj_session.py AGENT_PORT MONITOR_PORT OUT.json (a server must be running)."""
import json, math, select, socket, struct, sys, time

EFF = ['he1', 'he2', 'lae1', 'lae2', 'lae3', 'lae4', 'rae1', 'rae2', 'rae3', 'rae4', 'te1',
       'lle1', 'lle2', 'lle3', 'lle4', 'lle5', 'lle6', 'rle1', 'rle2', 'rle3', 'rle4', 'rle5', 'rle6']
# Booster's "prepare" stand (rad) and gains, effector order (as ../shared/rcssservermj/agent.py).
Q = [0, 0, 0.25, -1.4, 0, -0.5, 0.25, 1.4, 0, 0.5, 0, -0.1, 0, 0, 0.2, -0.1, 0, -0.1, 0, 0, 0.2, -0.1, 0]
KP = [5, 5, 40, 50, 20, 10, 40, 50, 20, 10, 100, 350, 350, 180, 350, 450, 450, 350, 350, 180, 350, 450, 450]
KD = [0.1, 0.1, 0.5, 1.5, 0.2, 0.2, 0.5, 1.5, 0.2, 0.2, 5, 7.5, 7.5, 3, 5.5, 0.5, 0.5, 7.5, 7.5, 3, 5.5, 0.5, 0.5]
log = []


def conn(p):
    s = socket.create_connection(('127.0.0.1', p), timeout=10)
    s.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
    return s


def send(s, t, who):
    b = t.encode()
    s.sendall(struct.pack('!I', len(b)) + b)
    log.append([who + '>', t])


def recv(s, who):
    def exact(n):
        b = b''
        while len(b) < n:
            c = s.recv(n - len(b))
            if not c:
                raise EOFError
            b += c
        return b
    n = struct.unpack('!I', exact(4))[0]
    t = exact(n).decode()
    log.append([who + '<', t])
    return t


def drain(s):
    while select.select([s], [], [], 0)[0]:
        recv(s, 'monitor')


def motors(k):
    # A knee bend from cycle 10 on, so joints, torso and gyro move.
    q = list(Q)
    if k >= 10:
        b = 0.3 * math.sin(math.pi * (k - 10) * 0.02)
        for i, f in ((11, -0.5), (14, 1.0), (15, -0.5), (17, -0.5), (20, 1.0), (21, -0.5)):
            q[i] = Q[i] + f * b
    return ''.join(f'({n} {math.degrees(q[i]):.4f} 0 {KP[i]:g} {KD[i]:g} 0)' for i, n in enumerate(EFF))


ap, mp, out = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
m = conn(mp)
recv(m, 'monitor')   # the simulation has stepped: an init can no longer kill it
time.sleep(0.5)
drain(m)
log.clear()          # the monitor's free-running messages before the agent are not part of the session
a = conn(ap)
send(a, '(init T1 Test 1)', 'agent')
recv(a, 'agent')
send(a, '(beam -5 0 0)' + motors(0), 'agent')
for k in range(1, 40):
    recv(a, 'agent')
    send(a, '(syn)' if 30 <= k < 35 else motors(k), 'agent')
recv(a, 'agent')
a.close()
json.dump([e for e in log if e[0] != 'monitor<'] , open(out, 'w'), indent=0)
drain(m)
mons = [e for e in log if e[0] == 'monitor<']
json.dump(mons[:3], open(out.replace('.json', '_monitor.json'), 'w'), indent=0)
