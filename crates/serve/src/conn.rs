//! A non-blocking, length-prefixed connection with bounded buffers, and the `poll(2)` wait
//! over many of them. Shared by every protocol the server speaks: SimSpark's agent and
//! monitor ports (and RCSSServerMJ's) frame each message as a u32 big-endian byte count
//! followed by the text.
//!
//! Bounds (the framing and the input buffer are `skillopt_frame`'s): a frame longer than
//! `max_frame` is refused as soon as its prefix is read (nothing is allocated for it); at most
//! `max_frame + 4` bytes are buffered for input, and output beyond `max_out` means the peer
//! does not read: the caller drops it.

use std::io::{ErrorKind, Write};
use std::net::{SocketAddr, TcpStream};
use std::os::fd::AsRawFd;
use std::time::Duration;

use skillopt_frame::{Fill, RecvBuf};

#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ConnError {
    #[error("closed the connection")]
    Closed,
    #[error("closed the connection in the middle of a message")]
    ClosedInFrame,
    #[error("sent a message of {len} bytes, more than the {max} allowed (not SimSpark's framing?)")]
    Oversized { len: u32, max: u32 },
    #[error("sent a message that is not text (invalid UTF-8 at byte {at})")]
    NotText { at: usize },
    #[error("does not read its messages ({pending} bytes pending, cap {max})")]
    SlowReader { pending: usize, max: usize },
    #[error("i/o error: {0}")]
    Io(String),
}

/// One framed connection.
pub struct Conn {
    stream: TcpStream,
    pub peer: SocketAddr,
    max_out: usize,
    inbuf: RecvBuf,
    out: Vec<u8>,
    /// Bytes of `out` already written.
    sent: usize,
}

impl Conn {
    pub fn new(
        stream: TcpStream,
        peer: SocketAddr,
        max_frame: u32,
        max_out: usize,
    ) -> std::io::Result<Conn> {
        stream.set_nonblocking(true)?;
        // Lock-step peers: one small message each way per cycle; Nagle would add 40 ms.
        stream.set_nodelay(true)?;
        Ok(Conn {
            stream,
            peer,
            max_out,
            inbuf: RecvBuf::new(max_frame),
            out: Vec::new(),
            sent: 0,
        })
    }

    pub fn fd(&self) -> i32 {
        self.stream.as_raw_fd()
    }

    /// Reads what the socket has (at most one capped frame's worth beyond what is
    /// buffered). Ok(false): nothing more to read now.
    pub fn fill(&mut self) -> Result<bool, ConnError> {
        match self.inbuf.fill_from(&mut self.stream) {
            Ok(Fill::Eof) => Err(if self.inbuf.pending() > 0 {
                ConnError::ClosedInFrame
            } else {
                ConnError::Closed
            }),
            Ok(Fill::Read(_)) => Ok(true),
            Ok(Fill::Full) => Ok(false),
            Err(e) => match e.kind() {
                ErrorKind::WouldBlock | ErrorKind::Interrupted => Ok(false),
                ErrorKind::ConnectionReset | ErrorKind::BrokenPipe => Err(ConnError::Closed),
                _ => Err(ConnError::Io(e.to_string())),
            },
        }
    }

    /// The next whole message buffered, if any. The text is copied out so the caller may
    /// keep it while answering on this connection.
    pub fn next_frame(&mut self) -> Result<Option<String>, ConnError> {
        let Some(range) = self
            .inbuf
            .next_frame()
            .map_err(|skillopt_frame::Oversized { len, max }| ConnError::Oversized { len, max })?
        else {
            return Ok(None);
        };
        let text = std::str::from_utf8(self.inbuf.get(range))
            .map_err(|e| ConnError::NotText {
                at: e.valid_up_to(),
            })?
            .to_string();
        Ok(Some(text))
    }

    /// Queues one message (prefix + text) and writes what the socket takes.
    pub fn send(&mut self, text: &str) -> Result<(), ConnError> {
        let pending = self.out.len() - self.sent;
        if pending + text.len() + 4 > self.max_out {
            return Err(ConnError::SlowReader {
                pending: pending + text.len() + 4,
                max: self.max_out,
            });
        }
        if self.sent > 0 && self.sent == self.out.len() {
            self.out.clear();
            self.sent = 0;
        }
        // Within the output cap, so within u32: no frame cap on what the server itself sends.
        skillopt_frame::encode(&mut self.out, text.as_bytes(), u32::MAX)
            .map_err(|skillopt_frame::Oversized { len, max }| ConnError::Oversized { len, max })?;
        self.flush()
    }

    /// Writes queued output until the socket would block.
    pub fn flush(&mut self) -> Result<(), ConnError> {
        while self.sent < self.out.len() {
            match self.stream.write(&self.out[self.sent..]) {
                Ok(0) => return Err(ConnError::Closed),
                Ok(n) => self.sent += n,
                Err(e) => match e.kind() {
                    ErrorKind::WouldBlock => break,
                    ErrorKind::Interrupted => {}
                    ErrorKind::ConnectionReset | ErrorKind::BrokenPipe => {
                        return Err(ConnError::Closed);
                    }
                    _ => return Err(ConnError::Io(e.to_string())),
                },
            }
        }
        if self.sent == self.out.len() {
            self.out.clear();
            self.sent = 0;
        } else if self.sent > (1 << 20) {
            self.out.drain(..self.sent);
            self.sent = 0;
        }
        Ok(())
    }

    pub fn has_output(&self) -> bool {
        self.sent < self.out.len()
    }

    /// Bytes held for this connection (input and output buffers).
    pub fn buffered_bytes(&self) -> usize {
        self.inbuf.capacity() + self.out.capacity()
    }
}

/// Waits until one of `fds` is ready or `timeout` passes; fills `revents` per fd.
pub fn poll(fds: &mut [libc::pollfd], timeout: Duration) -> std::io::Result<usize> {
    let ms = timeout.as_millis().min(i32::MAX as u128) as i32;
    // SAFETY: `fds` is a valid, exclusively borrowed slice of pollfd for the whole call.
    let n = unsafe { libc::poll(fds.as_mut_ptr(), fds.len() as libc::nfds_t, ms) };
    if n < 0 {
        let e = std::io::Error::last_os_error();
        if e.kind() == ErrorKind::Interrupted {
            return Ok(0);
        }
        return Err(e);
    }
    Ok(n as usize)
}

pub fn pollfd(fd: i32, want_write: bool) -> libc::pollfd {
    libc::pollfd {
        fd,
        events: libc::POLLIN | if want_write { libc::POLLOUT } else { 0 },
        revents: 0,
    }
}

/// What a protocol's server exposes of its connection `k` so that [`service_peer`] can run
/// the read loop both protocols share.
pub(crate) trait Peers {
    fn conn(&mut self, k: usize) -> &mut Conn;
    /// The peer is marked for dropping (nothing more is read from it).
    fn dropped(&self, k: usize) -> bool;
    /// Marks the peer for dropping, with the reason logged.
    fn mark(&mut self, k: usize, reason: String);
    /// The peer reads nothing more until the next step (a synced agent in sync mode).
    fn waits(&self, k: usize) -> bool;
    /// Handles every whole message buffered for the peer.
    fn handle_frames(&mut self, k: usize);
}

/// One wake-up's work on peer `k`: flush its output, then at most 8 reads, each followed by
/// handling its whole messages (a bounded number, so one chatty peer cannot starve the
/// others); a read error handles what arrived before it, then drops the peer.
pub(crate) fn service_peer<P: Peers>(p: &mut P, k: usize) {
    if p.dropped(k) {
        return;
    }
    if let Err(e) = p.conn(k).flush() {
        p.mark(k, e.to_string());
        return;
    }
    for _ in 0..8 {
        if p.waits(k) {
            break;
        }
        let filled = p.conn(k).fill();
        p.handle_frames(k);
        match filled {
            Ok(true) => {}
            Ok(false) => break,
            Err(e) => {
                p.mark(k, e.to_string());
                break;
            }
        }
        if p.dropped(k) {
            break;
        }
    }
}

/// One line on stderr, prefixed as every server's log line.
pub(crate) fn log(msg: std::fmt::Arguments) {
    eprintln!("skillopt serve: {msg}");
}

/// How [`accept_pending`] sets up the connections of one listener.
pub(crate) struct AcceptLimits {
    /// Open connections at most (all listeners together); more are closed at once.
    pub max_open: usize,
    pub max_frame: u32,
    /// Output a peer may leave unread before it is dropped.
    pub max_out: usize,
}

/// Accepts every connection pending on the non-blocking `listener` while fewer than
/// `limits.max_open` are open (`open` now, the returned ones included); the extra ones are
/// closed at once, counted in `refused` and logged at powers of two. Accept errors (EMFILE
/// and friends) end the round and are logged: the open connections are served on.
pub(crate) fn accept_pending(
    listener: &std::net::TcpListener,
    limits: &AcceptLimits,
    open: usize,
    refused: &mut u64,
) -> Vec<Conn> {
    let mut out = Vec::new();
    loop {
        let (stream, peer) = match listener.accept() {
            Ok(x) => x,
            Err(e) if e.kind() == ErrorKind::WouldBlock => break,
            Err(e) if e.kind() == ErrorKind::Interrupted => continue,
            Err(e) => {
                log(format_args!("accept failed: {e}"));
                break;
            }
        };
        let now = open + out.len();
        if now >= limits.max_open {
            *refused += 1;
            if refused.is_power_of_two() {
                log(format_args!(
                    "{peer}: refused, {now} connections open (cap {}); {refused} refused so far",
                    limits.max_open
                ));
            }
            continue;
        }
        match Conn::new(stream, peer, limits.max_frame, limits.max_out) {
            Ok(c) => out.push(c),
            Err(e) => log(format_args!("{peer}: cannot set up the connection: {e}")),
        }
    }
    out
}
