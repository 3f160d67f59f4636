//! A `skillopt serve` on loopback ephemeral ports in a thread, and a raw framed peer.
#![allow(dead_code)]

use skillopt_serve::simspark::{Options, ServeError, Server, Stats};
use std::io::{Read, Write};
use std::net::TcpStream;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::thread::JoinHandle;
use std::time::Duration;

pub struct Running {
    pub agent: String,
    pub monitor: String,
    stop: Arc<AtomicBool>,
    handle: Option<JoinHandle<Result<Stats, ServeError>>>,
}

pub fn options() -> Options {
    Options {
        agent_port: 0,
        monitor_port: 0,
        ..Options::default()
    }
}

impl Running {
    pub fn start(opts: Options) -> Running {
        let mut server = Server::bind(opts).expect("bind on loopback");
        let agent = server.agent_addr().to_string();
        let monitor = server.monitor_addr().to_string();
        let stop = server.stop_handle();
        let handle = std::thread::spawn(move || server.run());
        Running {
            agent,
            monitor,
            stop,
            handle: Some(handle),
        }
    }

    /// Stops the server and returns its counters.
    pub fn stop(mut self) -> Stats {
        self.stop.store(true, Ordering::Relaxed);
        self.handle
            .take()
            .expect("running")
            .join()
            .expect("server thread panicked")
            .expect("server error")
    }

    /// Waits (bounded) for the server to end by itself (`killsim`).
    pub fn join(mut self) -> Stats {
        self.handle
            .take()
            .expect("running")
            .join()
            .expect("server thread panicked")
            .expect("server error")
    }
}

impl Drop for Running {
    fn drop(&mut self) {
        self.stop.store(true, Ordering::Relaxed);
        if let Some(h) = self.handle.take() {
            let _ = h.join();
        }
    }
}

/// A framed peer with blocking reads under a deadline.
pub struct Raw {
    pub s: TcpStream,
}

impl Raw {
    pub fn connect(addr: &str) -> Raw {
        let s = TcpStream::connect(addr).expect("connect");
        s.set_nodelay(true).unwrap();
        s.set_read_timeout(Some(Duration::from_secs(10))).unwrap();
        Raw { s }
    }

    pub fn send(&mut self, text: &str) -> std::io::Result<()> {
        let mut b = (text.len() as u32).to_be_bytes().to_vec();
        b.extend_from_slice(text.as_bytes());
        self.s.write_all(&b)
    }

    pub fn recv(&mut self) -> std::io::Result<String> {
        let mut h = [0u8; 4];
        self.s.read_exact(&mut h)?;
        let n = u32::from_be_bytes(h) as usize;
        let mut b = vec![0u8; n];
        self.s.read_exact(&mut b)?;
        Ok(String::from_utf8(b).expect("server sends text"))
    }

    /// True when the server closed the connection (EOF or reset) within the read timeout.
    pub fn closed_by_server(&mut self) -> bool {
        let mut buf = [0u8; 4096];
        loop {
            match self.s.read(&mut buf) {
                Ok(0) => return true,
                Ok(_) => continue,
                Err(e) if e.kind() == std::io::ErrorKind::ConnectionReset => return true,
                Err(_) => return false,
            }
        }
    }
}
