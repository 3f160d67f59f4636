"""Records one agent + monitor session (sync mode) as JSON: [[who, text], ...];
who: 'agent>' sent by the agent, 'agent<' received, 'monitor>' sent on the monitor, 'monitor<' received."""
import socket, struct, time, sys, json, select
def conn(p):
    s=socket.create_connection(("127.0.0.1",p),timeout=10); s.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY,1); return s
log=[]
def send(s,t,who):
    b=t.encode(); s.sendall(struct.pack("!I",len(b))+b); log.append([who+">",t])
def recv(s,who,timeout=10):
    s.settimeout(timeout)
    h=b""
    while len(h)<4:
        c=s.recv(4-len(h))
        if not c: raise EOFError
        h+=c
    n=struct.unpack("!I",h)[0]; b=b""
    while len(b)<n:
        c=s.recv(n-len(b))
        if not c: raise EOFError
        b+=c
    t=b.decode(errors="replace"); log.append([who+"<",t]); return t
def drain(s,t):
    end=time.time()+t
    while time.time()<end:
        r,_,_=select.select([s],[],[],0.02)
        if r: recv(s,"monitor")
ap,mp,rt,out=int(sys.argv[1]),int(sys.argv[2]),int(sys.argv[3]),sys.argv[4]
m=conn(mp); recv(m,"monitor")
a=conn(ap)
send(a,"(scene rsg/agent/nao/nao_hetero.rsg %d)"%rt,"agent"); recv(a,"agent")
send(a,"(init (unum 1)(teamname Test))(syn)","agent"); recv(a,"agent")
drain(m,0.3)
send(a,"(beam -5 0 0)(syn)","agent"); recv(a,"agent"); drain(m,0.05)
for k in range(12):
    if k in (3,11): send(m,"(reqfullstate)","monitor")
    if k==6: send(m,"(playMode PlayOn)","monitor")
    send(a,"(he1 0.050000)(lae1 0.500000)(rae1 0.500000)(syn)","agent"); recv(a,"agent")
    drain(m,0.05)
json.dump(log,open(out,"w"),indent=0)
