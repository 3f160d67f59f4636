//! SimSpark's transport: every message is a u32 big-endian byte count, then that many bytes
//! of S-expression text. Blocking sockets with a deadline on every read: the session is a
//! lock-step loop (send, wait for the one answer), so there is nothing for an async runtime
//! to overlap, and a deadline per read is what turns a stalled or dead server into an error.
//!
//! The framing rules and the receive buffer are `skillopt_frame`'s: the length prefix is
//! checked against a cap before anything is allocated, so a hostile or garbage prefix
//! ("GET " = 1.2 GB) costs nothing, and at most one capped message is buffered.

use std::io::{ErrorKind, Write};
use std::net::{SocketAddr, TcpStream, ToSocketAddrs};
use std::ops::Range;
use std::time::{Duration, Instant};

use skillopt_frame::{Fill, RecvBuf};

/// Cap on one agent message (a Nao percept with vision is ~2-3 KB).
pub const AGENT_MAX_FRAME_BYTES: u32 = 256 * 1024;
/// Cap on one monitor message (a full scene graph of one Nao on the field is ~60 KB; 22 robots
/// stay under 2 MB).
pub const MONITOR_MAX_FRAME_BYTES: u32 = 8 * 1024 * 1024;

#[derive(Debug, thiserror::Error)]
pub enum FrameError {
    #[error("{peer}: cannot connect to {addr}: {source}")]
    Connect {
        peer: &'static str,
        addr: String,
        source: std::io::Error,
    },
    #[error("{peer} {addr}: no complete message within {after_s:.1} s (server stalled or gone)")]
    Timeout {
        peer: &'static str,
        addr: String,
        after_s: f64,
    },
    #[error("{peer} {addr}: connection closed by the server{}", if *.inside_frame { " in the middle of a message" } else { "" })]
    Closed {
        peer: &'static str,
        addr: String,
        inside_frame: bool,
    },
    #[error(
        "{peer} {addr}: message of {len} bytes exceeds the cap of {max} bytes (not SimSpark's framing?)"
    )]
    Oversized {
        peer: &'static str,
        addr: String,
        len: u32,
        max: u32,
    },
    #[error("{peer} {addr}: message is not text (invalid UTF-8 at byte {at})")]
    NotText {
        peer: &'static str,
        addr: String,
        at: usize,
    },
    #[error("{peer} {addr}: i/o error: {source}")]
    Io {
        peer: &'static str,
        addr: String,
        source: std::io::Error,
    },
}

/// One framed TCP connection (agent or monitor port).
#[derive(Debug)]
pub struct Conn {
    stream: TcpStream,
    peer: &'static str,
    addr: String,
    inbuf: RecvBuf,
}

impl Conn {
    /// Connects, retrying refused connections until `deadline` (a server that is still
    /// starting opens its ports after a second or two).
    pub fn connect(
        peer: &'static str,
        addr: &str,
        max_bytes: u32,
        timeout: Duration,
    ) -> Result<Conn, FrameError> {
        let t0 = Instant::now();
        let err = |source| FrameError::Connect {
            peer,
            addr: addr.to_string(),
            source,
        };
        let sockaddrs: Vec<SocketAddr> = addr.to_socket_addrs().map_err(err)?.collect();
        let first = *sockaddrs.first().ok_or_else(|| {
            err(std::io::Error::new(
                ErrorKind::InvalidInput,
                "no address to connect to",
            ))
        })?;
        loop {
            let left = timeout.saturating_sub(t0.elapsed());
            match TcpStream::connect_timeout(&first, left.max(Duration::from_millis(10))) {
                Ok(stream) => return Conn::from_stream(peer, addr, stream, max_bytes),
                Err(e)
                    if e.kind() == ErrorKind::ConnectionRefused
                        && t0.elapsed() + Duration::from_millis(100) < timeout =>
                {
                    std::thread::sleep(Duration::from_millis(100));
                }
                Err(e) => return Err(err(e)),
            }
        }
    }

    pub fn from_stream(
        peer: &'static str,
        addr: &str,
        stream: TcpStream,
        max_bytes: u32,
    ) -> Result<Conn, FrameError> {
        let c = Conn {
            stream,
            peer,
            addr: addr.to_string(),
            inbuf: RecvBuf::new(max_bytes),
        };
        // Lock-step: one small message each way per cycle; Nagle would add its 40 ms delay.
        c.stream.set_nodelay(true).map_err(|e| c.io(e))?;
        Ok(c)
    }

    pub fn addr(&self) -> &str {
        &self.addr
    }

    fn io(&self, source: std::io::Error) -> FrameError {
        FrameError::Io {
            peer: self.peer,
            addr: self.addr.clone(),
            source,
        }
    }

    fn oversized(
        &self,
        skillopt_frame::Oversized { len, max }: skillopt_frame::Oversized,
    ) -> FrameError {
        FrameError::Oversized {
            peer: self.peer,
            addr: self.addr.clone(),
            len,
            max,
        }
    }

    /// Sends one message (header and payload in one write).
    pub fn send(&mut self, text: &str) -> Result<(), FrameError> {
        let mut out = Vec::new();
        skillopt_frame::encode(&mut out, text.as_bytes(), self.inbuf.max())
            .map_err(|e| self.oversized(e))?;
        self.stream
            .set_write_timeout(Some(Duration::from_secs(5)))
            .map_err(|e| self.io(e))?;
        self.stream.write_all(&out).map_err(|e| self.io(e))
    }

    /// A whole message already buffered, if any (checks the cap first).
    fn take(&mut self) -> Result<Option<Range<usize>>, FrameError> {
        self.inbuf.next_frame().map_err(|e| self.oversized(e))
    }

    /// Reads what the socket has, waiting at most `wait` (`None`: do not wait).
    /// Returns false when nothing arrived in time. Called only when no whole message is
    /// buffered, so the buffer has room.
    fn fill(&mut self, wait: Option<Duration>) -> Result<bool, FrameError> {
        match wait {
            None => self.stream.set_nonblocking(true),
            Some(w) => self.stream.set_nonblocking(false).and_then(|_| {
                self.stream
                    .set_read_timeout(Some(w.max(Duration::from_millis(1))))
            }),
        }
        .map_err(|e| self.io(e))?;
        let r = self.inbuf.fill_from(&mut self.stream);
        match r {
            Ok(Fill::Eof) => Err(FrameError::Closed {
                peer: self.peer,
                addr: self.addr.clone(),
                inside_frame: self.inbuf.pending() > 0,
            }),
            Ok(Fill::Read(_)) => Ok(true),
            // Unreachable (a whole capped message would have been taken first); as "nothing
            // arrived" the caller's deadline still ends the wait.
            Ok(Fill::Full) => Ok(false),
            Err(e) if matches!(e.kind(), ErrorKind::WouldBlock | ErrorKind::TimedOut) => Ok(false),
            Err(e) if e.kind() == ErrorKind::Interrupted => Ok(false),
            Err(e) if e.kind() == ErrorKind::ConnectionReset => Err(FrameError::Closed {
                peer: self.peer,
                addr: self.addr.clone(),
                inside_frame: self.inbuf.pending() > 0,
            }),
            Err(e) => Err(self.io(e)),
        }
    }

    fn text(&self, range: Range<usize>) -> Result<&str, FrameError> {
        match std::str::from_utf8(self.inbuf.get(range)) {
            Ok(t) => Ok(t),
            Err(err) => Err(FrameError::NotText {
                peer: self.peer,
                addr: self.addr.clone(),
                at: err.valid_up_to(),
            }),
        }
    }

    /// One whole message, waiting at most `timeout` for it.
    pub fn recv(&mut self, timeout: Duration) -> Result<&str, FrameError> {
        let t0 = Instant::now();
        loop {
            if let Some(range) = self.take()? {
                return self.text(range);
            }
            let left = timeout.saturating_sub(t0.elapsed());
            if left.is_zero() || (!self.fill(Some(left))? && t0.elapsed() >= timeout) {
                return Err(FrameError::Timeout {
                    peer: self.peer,
                    addr: self.addr.clone(),
                    after_s: timeout.as_secs_f64(),
                });
            }
        }
    }

    /// A whole message if one is already available (never waits).
    pub fn try_recv(&mut self) -> Result<Option<&str>, FrameError> {
        loop {
            if let Some(range) = self.take()? {
                return self.text(range).map(Some);
            }
            if !self.fill(None)? {
                return Ok(None);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Read;
    use std::net::TcpListener;

    fn pair(max: u32) -> (Conn, TcpStream) {
        let l = TcpListener::bind("127.0.0.1:0").unwrap();
        let addr = l.local_addr().unwrap().to_string();
        let c = Conn::connect("agent", &addr, max, Duration::from_secs(2)).unwrap();
        let (s, _) = l.accept().unwrap();
        (c, s)
    }

    #[test]
    fn round_trip_big_endian_and_split_delivery() {
        let (mut c, mut s) = pair(1000);
        c.send("(syn)").unwrap();
        let mut hdr = [0u8; 9];
        s.read_exact(&mut hdr).unwrap();
        assert_eq!(&hdr, b"\0\0\0\x05(syn)");
        // A message that arrives in pieces, then two in one segment.
        s.write_all(&[0, 0, 0]).unwrap();
        s.flush().unwrap();
        std::thread::sleep(Duration::from_millis(20));
        s.write_all(&[4, b'(', b'a']).unwrap();
        s.write_all(b")\n\0\0\0\x03(b)").unwrap();
        assert_eq!(c.recv(Duration::from_secs(2)).unwrap(), "(a)\n");
        assert_eq!(c.recv(Duration::from_secs(2)).unwrap(), "(b)");
        assert!(c.try_recv().unwrap().is_none());
    }

    #[test]
    fn oversized_prefix_is_rejected_before_reading_the_body() {
        let (mut c, mut s) = pair(AGENT_MAX_FRAME_BYTES);
        s.write_all(b"GET / HTTP/1.1\r\n").unwrap();
        match c.recv(Duration::from_secs(2)) {
            Err(FrameError::Oversized { len, max, .. }) => {
                assert_eq!(len, 0x4745_5420);
                assert_eq!(max, AGENT_MAX_FRAME_BYTES);
            }
            other => panic!("expected Oversized, got {other:?}"),
        }
        assert!(
            c.inbuf.capacity() < 1 << 20,
            "nothing allocated for the bogus length"
        );
    }

    #[test]
    fn stall_times_out_and_close_is_reported() {
        let (mut c, mut s) = pair(1000);
        s.write_all(&[0, 0, 0, 9, b'(']).unwrap();
        let t0 = Instant::now();
        let e = c.recv(Duration::from_millis(300)).unwrap_err();
        assert!(matches!(e, FrameError::Timeout { .. }), "{e}");
        assert!(t0.elapsed() < Duration::from_secs(2));
        assert!(
            e.to_string().contains("no complete message within 0.3 s"),
            "{e}"
        );
        drop(s);
        let e = c.recv(Duration::from_secs(2)).unwrap_err();
        assert!(
            matches!(
                e,
                FrameError::Closed {
                    inside_frame: true,
                    ..
                }
            ),
            "{e}"
        );
    }

    #[test]
    fn non_utf8_is_an_error_not_a_panic() {
        let (mut c, mut s) = pair(1000);
        s.write_all(&[0, 0, 0, 2, 0xff, 0xfe, 0, 0, 0, 1, b'x'])
            .unwrap();
        assert!(matches!(
            c.recv(Duration::from_secs(2)),
            Err(FrameError::NotText { at: 0, .. })
        ));
        // The bad message is skipped; the stream stays in sync.
        assert_eq!(c.recv(Duration::from_secs(2)).unwrap(), "x");
    }

    #[test]
    fn refused_connection_is_a_clear_error_within_the_timeout() {
        let l = TcpListener::bind("127.0.0.1:0").unwrap();
        let addr = l.local_addr().unwrap().to_string();
        drop(l);
        let t0 = Instant::now();
        let e = Conn::connect("monitor", &addr, 1000, Duration::from_millis(500)).unwrap_err();
        assert!(t0.elapsed() < Duration::from_secs(3));
        assert!(e.to_string().contains("cannot connect"), "{e}");
    }
}
