"""Records one RCSSServerMJ session with the ball and a lying placement (rcsssmj 0.2.1, sync
mode) as JSON: [[who, text], ...]; who: 'agent>' sent by the agent, 'agent<' received by it,
'monitor>' sent on the monitor connection, 'monitor<' received on it, in the order they happened.
Usage: record_rcssservermj_ball.py AGENT_PORT MONITOR_PORT OUT.json (a server must be running).

The agent joins, beams to (-5, 0, 0) and holds Booster's prepare stand; before its reply to
perception 4 the monitor puts the ball 1 m ahead of it at rest, before perception 14 rolls it
across in front (from (-4, -1) at 2 m/s along +y), before perception 34 lays the robot on its
back (move3d, 0.25 m up, pitched -90 deg about y)."""
import json, math, select, socket, struct, sys, time

EFF = ['he1', 'he2', 'lae1', 'lae2', 'lae3', 'lae4', 'rae1', 'rae2', 'rae3', 'rae4', 'te1',
       'lle1', 'lle2', 'lle3', 'lle4', 'lle5', 'lle6', 'rle1', 'rle2', 'rle3', 'rle4', 'rle5', 'rle6']
Q = [0, 0, 0.25, -1.4, 0, -0.5, 0.25, 1.4, 0, 0.5, 0, -0.1, 0, 0, 0.2, -0.1, 0, -0.1, 0, 0, 0.2, -0.1, 0]
KP = [5, 5, 40, 50, 20, 10, 40, 50, 20, 10, 100, 350, 350, 180, 350, 450, 450, 350, 350, 180, 350, 450, 450]
KD = [0.1, 0.1, 0.5, 1.5, 0.2, 0.2, 0.5, 1.5, 0.2, 0.2, 5, 7.5, 7.5, 3, 5.5, 0.5, 0.5, 7.5, 7.5, 3, 5.5, 0.5, 0.5]
MONITOR = {
    4: '(ball (pos -4 0 0.11))',
    14: '(ball (pos -4 -1 0.11) (vel 0 2 0))',
    34: '(agent (unum 1) (team Left) (move3d -5 0 0.25 0.7071068 0 -0.7071068 0))',
}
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


def motors():
    return ''.join(f'({n} {math.degrees(Q[i]):.4f} 0 {KP[i]:g} {KD[i]:g} 0)' for i, n in enumerate(EFF))


ap, mp, out = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
m = conn(mp)
recv(m, 'monitor')
time.sleep(0.5)
drain(m)
log.clear()
a = conn(ap)
send(a, '(init T1 Test 1)', 'agent')
recv(a, 'agent')
send(a, '(beam -5 0 0)' + motors(), 'agent')
for k in range(1, 60):
    recv(a, 'agent')
    drain(m)
    if k in MONITOR:
        send(m, MONITOR[k], 'monitor')
        time.sleep(0.05)  # the command reaches the server before the agent's reply
    send(a, motors(), 'agent')
recv(a, 'agent')
a.close()
time.sleep(0.2)
drain(m)
# The monitor's state messages: the full one the server sends first is long (the whole scene
# with meshes); keep the diffs whole and of full messages only the ball's node.
for e in log:
    if e[0] == 'monitor<' and '(sg 1 0)full' in e[1]:
        i = e[1].find('(nd DSC(ball)')
        j = e[1].find('(nd SMN', i)
        e[1] = e[1][:e[1].find('full') + 4] + '...' + e[1][i:j] + '...'
json.dump(log, open(out, 'w'), indent=0)
