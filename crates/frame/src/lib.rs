//! The length-prefixed framing every skillopt connection speaks: a u32 big-endian byte count,
//! then that many bytes of payload. SimSpark and RCSSServerMJ frame their S-expressions this
//! way, and skillopt's coordinator/worker network frames its JSON messages the same way.
//!
//! This crate is the one implementation of the framing rules; it owns no socket and no I/O
//! model, so the async network (`net`), the blocking lock-step clients (`simspark`, and through
//! it `rcssservermj`) and the non-blocking `poll(2)` server (`serve`) all use it:
//!
//! * [`payload_len`]: a header's length, checked against the cap before anything is allocated
//!   for it (a hostile or garbage prefix, "GET " = 1.2 GB, costs nothing);
//! * [`encode`]: header and payload appended to an output buffer, the cap checked first;
//! * [`RecvBuf`]: a bounded receive buffer. It holds at most one capped frame (`max + 4`
//!   bytes) of input, reads at most that much from its reader, and hands out whole frames.

use std::io::{self, Read};
use std::ops::Range;

/// Bytes of the length prefix.
pub const HEADER_BYTES: usize = 4;

/// How much one [`RecvBuf::fill_from`] reads at most.
const READ_CHUNK: usize = 64 * 1024;

/// A frame longer than the cap (announced by a header, or offered for sending).
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("frame of {len} bytes exceeds the cap of {max} bytes")]
pub struct Oversized {
    pub len: u32,
    pub max: u32,
}

/// The payload length `header` announces, if it is within `max`.
pub fn payload_len(header: [u8; HEADER_BYTES], max: u32) -> Result<u32, Oversized> {
    let len = u32::from_be_bytes(header);
    if len > max {
        return Err(Oversized { len, max });
    }
    Ok(len)
}

/// Appends one frame (header, then `payload`) to `out`. Over the cap nothing is appended.
pub fn encode(out: &mut Vec<u8>, payload: &[u8], max: u32) -> Result<(), Oversized> {
    let len = u32::try_from(payload.len()).unwrap_or(u32::MAX);
    if len > max {
        return Err(Oversized { len, max });
    }
    out.reserve(HEADER_BYTES + payload.len());
    out.extend_from_slice(&len.to_be_bytes());
    out.extend_from_slice(payload);
    Ok(())
}

/// The payload of the first whole frame at the start of `buf` (its range in `buf`; the frame
/// ends where the range does), `None` while the frame is incomplete.
pub fn split(buf: &[u8], max: u32) -> Result<Option<Range<usize>>, Oversized> {
    let Some(header) = buf.first_chunk::<HEADER_BYTES>() else {
        return Ok(None);
    };
    let len = payload_len(*header, max)? as usize;
    if buf.len() < HEADER_BYTES + len {
        return Ok(None);
    }
    Ok(Some(HEADER_BYTES..HEADER_BYTES + len))
}

/// What one [`RecvBuf::fill_from`] did.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fill {
    /// This many bytes arrived (never 0).
    Read(usize),
    /// The reader is at its end (the peer closed the connection).
    Eof,
    /// The buffer already holds a whole capped frame's worth: nothing was read. Take frames
    /// ([`RecvBuf::next_frame`]) before reading more.
    Full,
}

/// A bounded receive buffer for one connection: bytes in from any [`Read`], whole frames out.
///
/// Input is capped at one frame of the largest allowed size (`max + 4` bytes); a header over
/// the cap is an error as soon as its 4 bytes are in, before anything is reserved for it.
#[derive(Debug)]
pub struct RecvBuf {
    buf: Vec<u8>,
    /// Start of the bytes not yet handed out as frames.
    start: usize,
    max: u32,
}

impl RecvBuf {
    /// An empty buffer for frames of at most `max` payload bytes (nothing allocated yet).
    pub fn new(max: u32) -> RecvBuf {
        RecvBuf {
            buf: Vec::new(),
            start: 0,
            max,
        }
    }

    /// The cap on one frame's payload.
    pub fn max(&self) -> u32 {
        self.max
    }

    fn limit(&self) -> usize {
        self.max as usize + HEADER_BYTES
    }

    /// One read from `r` into the buffer: at most what the buffer may still hold, and at most
    /// 64 KiB. Frames handed out before are dropped first, so the ranges [`next_frame`]
    /// returned are void after this call. An error from `r` (`WouldBlock`, `TimedOut`, ...)
    /// comes back as is, with nothing buffered from it.
    ///
    /// [`next_frame`]: RecvBuf::next_frame
    pub fn fill_from<R: Read + ?Sized>(&mut self, r: &mut R) -> io::Result<Fill> {
        if self.start == self.buf.len() {
            self.buf.clear();
        } else if self.start > 0 {
            self.buf.drain(..self.start);
        }
        self.start = 0;
        let held = self.buf.len();
        if held >= self.limit() {
            return Ok(Fill::Full);
        }
        if let Some(len) = self
            .buf
            .first_chunk::<HEADER_BYTES>()
            .and_then(|h| payload_len(*h, self.max).ok())
        {
            // The next frame's size is known and within the cap: reserve it once, so a
            // large message is read without repeated re-allocation.
            self.buf
                .reserve_exact((HEADER_BYTES + len as usize).saturating_sub(held));
        }
        let room = (self.limit() - held).min(READ_CHUNK);
        self.buf.resize(held + room, 0);
        let got = r.read(&mut self.buf[held..]);
        self.buf.truncate(held + *got.as_ref().unwrap_or(&0));
        Ok(match got? {
            0 => Fill::Eof,
            n => Fill::Read(n),
        })
    }

    /// The next whole frame's payload, as a range for [`get`](RecvBuf::get), or `None` while
    /// it is incomplete. The frame counts as taken (the next call looks past it); its range
    /// stays valid until the next [`fill_from`](RecvBuf::fill_from). An oversized header is
    /// an error every time it is looked at (the stream cannot be resynchronized).
    pub fn next_frame(&mut self) -> Result<Option<Range<usize>>, Oversized> {
        let avail = &self.buf[self.start..];
        match split(avail, self.max)? {
            Some(r) => {
                let at = self.start;
                self.start += r.end;
                Ok(Some(at + r.start..at + r.end))
            }
            None => Ok(None),
        }
    }

    /// The bytes of a range [`next_frame`](RecvBuf::next_frame) returned.
    pub fn get(&self, range: Range<usize>) -> &[u8] {
        &self.buf[range]
    }

    /// Bytes buffered that are not yet handed out (part of a frame, or whole frames).
    pub fn pending(&self) -> usize {
        self.buf.len() - self.start
    }

    /// Bytes the buffer holds allocated.
    pub fn capacity(&self) -> usize {
        self.buf.capacity()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn frame(payload: &[u8]) -> Vec<u8> {
        let mut v = Vec::new();
        encode(&mut v, payload, u32::MAX).unwrap();
        v
    }

    /// A reader that hands out its bytes in the given piece sizes, then `WouldBlock` until
    /// `eof` (then end of stream).
    struct Pieces {
        data: Vec<u8>,
        at: usize,
        sizes: Vec<usize>,
        eof: bool,
    }

    impl Read for Pieces {
        fn read(&mut self, out: &mut [u8]) -> io::Result<usize> {
            if self.at == self.data.len() {
                return if self.eof {
                    Ok(0)
                } else {
                    Err(io::ErrorKind::WouldBlock.into())
                };
            }
            let want = self.sizes.pop().unwrap_or(usize::MAX).max(1);
            let n = want.min(out.len()).min(self.data.len() - self.at);
            out[..n].copy_from_slice(&self.data[self.at..self.at + n]);
            self.at += n;
            Ok(n)
        }
    }

    #[test]
    fn header_is_big_endian_and_round_trips() {
        let f = frame(b"(syn)");
        assert_eq!(f, b"\0\0\0\x05(syn)");
        assert_eq!(split(&f, 100), Ok(Some(4..9)));
        assert_eq!(split(&f[..8], 100), Ok(None));
        assert_eq!(split(&f[..3], 100), Ok(None));
        assert_eq!(payload_len([0, 0, 1, 0], 256), Ok(256));
    }

    #[test]
    fn cap_is_checked_on_both_sides() {
        let mut out = b"kept".to_vec();
        assert_eq!(
            encode(&mut out, &[0u8; 101], 100),
            Err(Oversized { len: 101, max: 100 })
        );
        assert_eq!(out, b"kept", "nothing appended over the cap");
        assert_eq!(
            split(&frame(&[7u8; 101]), 100),
            Err(Oversized { len: 101, max: 100 })
        );
        // Exactly the cap is allowed.
        assert_eq!(split(&frame(&[7u8; 100]), 100), Ok(Some(4..104)));
    }

    #[test]
    fn hostile_prefix_is_rejected_before_anything_is_reserved() {
        // An HTTP request as a length prefix: "GET " = 0x47455420 bytes, far over the cap.
        let mut r: &[u8] = b"GET / HTTP/1.1\r\nHost: x\r\n\r\n";
        let mut b = RecvBuf::new(1 << 20);
        assert_eq!(b.fill_from(&mut r).unwrap(), Fill::Read(27));
        let e = b.next_frame().unwrap_err();
        assert_eq!(
            e,
            Oversized {
                len: 0x4745_5420,
                max: 1 << 20
            }
        );
        assert!(b.capacity() < 1 << 17, "reserved {} bytes", b.capacity());
        // The stream cannot be resynchronized: it stays an error.
        assert_eq!(b.next_frame(), Err(e));
    }

    #[test]
    fn split_delivery_and_two_frames_in_one_read() {
        let mut data = frame(b"(a)\n");
        data.extend(frame(b"(b)"));
        data.extend(frame(b""));
        let mut r = Pieces {
            data,
            at: 0,
            sizes: vec![100, 3, 1, 3],
            eof: true,
        };
        let mut b = RecvBuf::new(1000);
        let mut got: Vec<Vec<u8>> = Vec::new();
        loop {
            while let Some(f) = b.next_frame().unwrap() {
                got.push(b.get(f).to_vec());
            }
            match b.fill_from(&mut r).unwrap() {
                Fill::Read(_) => {}
                Fill::Eof => break,
                Fill::Full => panic!("never full with frames taken"),
            }
        }
        assert_eq!(got, [b"(a)\n".to_vec(), b"(b)".to_vec(), vec![]]);
        assert_eq!(b.pending(), 0);
    }

    #[test]
    fn a_truncated_frame_stays_pending_at_eof() {
        let mut r: &[u8] = &[0, 0, 0, 10, b'a', b'b'];
        let mut b = RecvBuf::new(100);
        assert_eq!(b.fill_from(&mut r).unwrap(), Fill::Read(6));
        assert_eq!(b.next_frame(), Ok(None));
        assert_eq!(b.fill_from(&mut r).unwrap(), Fill::Eof);
        assert_eq!(
            b.pending(),
            6,
            "the caller sees the peer closed inside a frame"
        );
    }

    #[test]
    fn a_peer_that_floods_frames_fills_one_capped_frame_then_is_refused_reads() {
        // 1000 frames of 10 bytes, never taken: the buffer stops at max + 4 bytes.
        let data: Vec<u8> = (0..1000).flat_map(|_| frame(&[1u8; 10])).collect();
        let mut r = &data[..];
        let mut b = RecvBuf::new(50);
        let mut read = 0;
        loop {
            match b.fill_from(&mut r).unwrap() {
                Fill::Read(n) => read += n,
                Fill::Full => break,
                Fill::Eof => panic!("stopped before the stream ended"),
            }
        }
        assert_eq!(read, 54);
        assert_eq!(b.pending(), 54);
        // Taking frames makes room again.
        assert_eq!(b.next_frame().unwrap().map(|r| r.len()), Some(10));
        assert!(matches!(b.fill_from(&mut r).unwrap(), Fill::Read(14)));
    }

    #[test]
    fn reader_errors_pass_through_with_nothing_buffered() {
        let mut r = Pieces {
            data: vec![],
            at: 0,
            sizes: vec![],
            eof: false,
        };
        let mut b = RecvBuf::new(100);
        let e = b.fill_from(&mut r).unwrap_err();
        assert_eq!(e.kind(), io::ErrorKind::WouldBlock);
        assert_eq!(b.pending(), 0);
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(256))]

        /// Any byte stream, delivered in any pieces, with frames taken as they complete:
        /// the same frames (and the same first error) as splitting the whole stream at once,
        /// and never more than one capped frame buffered.
        #[test]
        fn pieces_yield_the_frames_of_the_whole_stream(
            chunks in proptest::collection::vec(
                prop_oneof![
                    // well-formed frames, some over the cap
                    proptest::collection::vec(any::<u8>(), 0..40).prop_map(|p| frame(&p)),
                    // raw garbage (hostile prefixes)
                    proptest::collection::vec(any::<u8>(), 0..8),
                ],
                0..12,
            ),
            sizes in proptest::collection::vec(1usize..20, 0..64),
            max in 0u32..48,
        ) {
            let data: Vec<u8> = chunks.concat();
            // Expected: split the whole stream.
            let mut want = Vec::new();
            let mut want_err = None;
            let mut at = 0;
            loop {
                match split(&data[at..], max) {
                    Ok(Some(r)) => {
                        want.push(data[at + r.start..at + r.end].to_vec());
                        at += r.end;
                    }
                    Ok(None) => break,
                    Err(e) => {
                        want_err = Some(e);
                        break;
                    }
                }
            }
            let mut r = Pieces { data: data.clone(), at: 0, sizes, eof: true };
            let mut b = RecvBuf::new(max);
            let mut got = Vec::new();
            let mut got_err = None;
            'outer: loop {
                loop {
                    match b.next_frame() {
                        Ok(Some(f)) => got.push(b.get(f).to_vec()),
                        Ok(None) => break,
                        Err(e) => {
                            got_err = Some(e);
                            break 'outer;
                        }
                    }
                }
                match b.fill_from(&mut r).unwrap() {
                    Fill::Read(_) => prop_assert!(b.pending() <= max as usize + HEADER_BYTES),
                    Fill::Eof => break,
                    Fill::Full => prop_assert!(false, "full with every whole frame taken"),
                }
            }
            prop_assert_eq!(got, want);
            prop_assert_eq!(got_err, want_err);
            prop_assert!(b.capacity() <= 2 * (max as usize + HEADER_BYTES) + 64);
        }
    }
}
