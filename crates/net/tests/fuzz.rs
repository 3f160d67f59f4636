//! Proptest-driven fuzz targets for the network-facing parsers of this crate: the
//! length-prefixed frame reader (`frame::read_frame`), the JSON messages inside frames
//! (`proto::ToWorker`, `proto::ToCoordinator`, via `frame::read_message`) and the hex
//! nonces/proofs of the handshake (`auth::hex_decode`, `Token::verify_*`).
//!
//! Properties: no byte stream panics; a frame is accepted only when its length is 1..=cap,
//! so the reader never allocates more than the cap (a larger prefix is `Oversized` with the
//! prefix and the cap, before any payload is read); a truncated frame is an `Io` error of
//! kind `UnexpectedEof`, a clean end between frames `Closed`; and valid frames and messages
//! round-trip (encode -> decode == original), also when the stream arrives in tiny pieces.
//!
//! `cargo test -p skillopt-net --test fuzz` runs 512 cases per target; `-- --ignored` the
//! long variants (20,000 each). Run time and findings: docs/hardening.md.

use std::pin::Pin;
use std::task::{Context, Poll};

use proptest::prelude::*;
use proptest::test_runner::TestCaseError;
use skillopt_net::auth::{self, Token};
use skillopt_net::frame::{self, FrameError, HANDSHAKE_MAX_FRAME_BYTES};
use skillopt_net::proto::{ToCoordinator, ToWorker};
use skillopt_net::{DEFAULT_MAX_FRAME_BYTES, JobOptions, JobSpec, TrialOutcome, TrialSpec};
use tokio::io::{AsyncRead, ReadBuf};

const SHORT: u32 = 512;
const LONG: u32 = 20_000;

fn block_on<F: std::future::Future>(f: F) -> F::Output {
    tokio::runtime::Builder::new_current_thread()
        .build()
        .expect("a current-thread runtime")
        .block_on(f)
}

/// A reader that hands out at most `chunk` bytes per read, as a slow TCP peer does.
struct Trickle<'a> {
    data: &'a [u8],
    chunk: usize,
}

impl AsyncRead for Trickle<'_> {
    fn poll_read(
        mut self: Pin<&mut Self>,
        _cx: &mut Context<'_>,
        buf: &mut ReadBuf<'_>,
    ) -> Poll<std::io::Result<()>> {
        let n = self.chunk.min(self.data.len()).min(buf.remaining());
        buf.put_slice(&self.data[..n]);
        self.data = &self.data[n..];
        Poll::Ready(Ok(()))
    }
}

/// What the reader must say for one frame, computed independently of it.
#[derive(Debug, PartialEq)]
enum Expected {
    Payload(Vec<u8>),
    Closed,
    Eof,
    Oversized { len: u32, max: u32 },
    Empty,
}

/// The frame format's model: the outcomes of reading frames from `data` until the first error.
fn model(mut data: &[u8], max: u32) -> Vec<Expected> {
    let mut out = Vec::new();
    loop {
        if data.is_empty() {
            out.push(Expected::Closed);
            return out;
        }
        if data.len() < 4 {
            out.push(Expected::Eof);
            return out;
        }
        let len = u32::from_be_bytes([data[0], data[1], data[2], data[3]]);
        if len > max {
            out.push(Expected::Oversized { len, max });
            return out;
        }
        if len == 0 {
            out.push(Expected::Empty);
            return out;
        }
        if data.len() - 4 < len as usize {
            out.push(Expected::Eof);
            return out;
        }
        out.push(Expected::Payload(data[4..4 + len as usize].to_vec()));
        data = &data[4 + len as usize..];
    }
}

fn observe(data: &[u8], max: u32, chunk: usize) -> Result<Vec<Expected>, TestCaseError> {
    block_on(async {
        let mut r = Trickle { data, chunk };
        let mut out = Vec::new();
        loop {
            match frame::read_frame(&mut r, max).await {
                Ok(p) => {
                    prop_assert!(
                        !p.is_empty() && p.len() <= max as usize,
                        "{} bytes",
                        p.len()
                    );
                    out.push(Expected::Payload(p));
                    continue;
                }
                Err(FrameError::Closed) => out.push(Expected::Closed),
                Err(FrameError::Io(e)) => {
                    prop_assert_eq!(e.kind(), std::io::ErrorKind::UnexpectedEof, "{}", e);
                    out.push(Expected::Eof);
                }
                Err(FrameError::Oversized { len, max: m }) => {
                    // Refused before the body: nothing after the header was consumed.
                    prop_assert!(len > max && m == max);
                    let consumed = data.len() - r.data.len();
                    let header_end = out
                        .iter()
                        .map(|e| match e {
                            Expected::Payload(p) => 4 + p.len(),
                            _ => 0,
                        })
                        .sum::<usize>()
                        + 4;
                    prop_assert_eq!(consumed, header_end);
                    out.push(Expected::Oversized { len, max: m });
                }
                Err(FrameError::Empty) => out.push(Expected::Empty),
                Err(e @ FrameError::Malformed(_)) => {
                    return Err(TestCaseError::fail(format!("read_frame: {e}")));
                }
            }
            return Ok(out);
        }
    })
}

/// Byte streams that reach every branch: random bytes, and frames with chosen prefixes.
fn byte_stream() -> impl Strategy<Value = Vec<u8>> {
    let piece = prop_oneof![
        // A well-formed frame.
        prop::collection::vec(any::<u8>(), 1..40).prop_map(|p| {
            let mut v = (p.len() as u32).to_be_bytes().to_vec();
            v.extend(p);
            v
        }),
        // A length prefix at or around the caps, or anything (huge, zero).
        prop_oneof![
            Just(0u32),
            Just(u32::MAX),
            Just(HANDSHAKE_MAX_FRAME_BYTES),
            Just(HANDSHAKE_MAX_FRAME_BYTES + 1),
            Just(DEFAULT_MAX_FRAME_BYTES),
            Just(DEFAULT_MAX_FRAME_BYTES + 1),
            1u32..64,
            any::<u32>(),
        ]
        .prop_map(|n| n.to_be_bytes().to_vec()),
        prop::collection::vec(any::<u8>(), 0..12),
    ];
    prop::collection::vec(piece, 0..6).prop_map(|v| v.concat())
}

fn text() -> impl Strategy<Value = String> {
    prop_oneof![".{0,24}", "[a-f0-9]{0,70}", Just(String::new())]
}

fn finite() -> impl Strategy<Value = f64> {
    any::<f64>().prop_filter("finite", |v| v.is_finite())
}

fn json_value() -> impl Strategy<Value = serde_json::Value> {
    let leaf = prop_oneof![
        Just(serde_json::Value::Null),
        any::<bool>().prop_map(serde_json::Value::from),
        any::<i64>().prop_map(serde_json::Value::from),
        any::<u64>().prop_map(serde_json::Value::from),
        finite().prop_map(serde_json::Value::from),
        text().prop_map(serde_json::Value::from),
    ];
    leaf.prop_recursive(3, 16, 4, |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..4).prop_map(serde_json::Value::from),
            prop::collection::btree_map(text(), inner, 0..4)
                .prop_map(|m| serde_json::Value::Object(m.into_iter().collect())),
        ]
    })
}

fn trial_spec() -> impl Strategy<Value = TrialSpec> {
    (
        any::<u64>(),
        any::<u64>(),
        any::<u32>(),
        any::<u64>(),
        text(),
    )
        .prop_map(
            |(trial_id, candidate, experiment, seed, skill_wire)| TrialSpec {
                trial_id,
                candidate,
                experiment,
                seed,
                skill_wire,
            },
        )
}

fn to_worker() -> impl Strategy<Value = ToWorker> {
    prop_oneof![
        (text(), any::<u32>(), text()).prop_map(|(protocol, version, coordinator_nonce)| {
            ToWorker::Challenge {
                protocol,
                version,
                coordinator_nonce,
            }
        }),
        (text(), any::<u64>(), any::<u64>(), any::<u32>()).prop_map(|(proof, h, s, m)| {
            ToWorker::Welcome {
                proof,
                heartbeat_interval_ms: h,
                silence_timeout_ms: s,
                max_frame_bytes: m,
            }
        }),
        text().prop_map(|reason| ToWorker::Reject { reason }),
        (
            any::<u64>(),
            (text(), text(), any::<u8>(), text()),
            (
                prop::option::of(finite()),
                prop::option::of(finite()),
                json_value()
            ),
        )
            .prop_map(
                |(generation, (job_id, behavior_xml, robot_type, scenario), (m, w, extension))| {
                    ToWorker::Job {
                        generation,
                        job: JobSpec {
                            job_id,
                            behavior_xml,
                            robot_type,
                            scenario,
                            options: JobOptions {
                                max_sim_time_s: m,
                                wait_after_s: w,
                            },
                            extension,
                        },
                    }
                }
            ),
        (any::<u64>(), any::<u64>(), trial_spec()).prop_map(|(ticket, generation, trial)| {
            ToWorker::Trial {
                ticket,
                generation,
                trial,
            }
        }),
        Just(ToWorker::Heartbeat),
        Just(ToWorker::Shutdown),
    ]
}

fn to_coordinator() -> impl Strategy<Value = ToCoordinator> {
    prop_oneof![
        (any::<u32>(), text(), text(), any::<u32>(), text()).prop_map(
            |(version, worker_nonce, proof, threads, name)| ToCoordinator::Hello {
                version,
                worker_nonce,
                proof,
                threads,
                name,
            }
        ),
        any::<u32>().prop_map(|slots| ToCoordinator::Request { slots }),
        (any::<u64>(), any::<u64>(), text(), prop::option::of(text())).prop_map(
            |(ticket, trial_id, data_line, failed)| ToCoordinator::Result {
                ticket,
                outcome: TrialOutcome {
                    trial_id,
                    data_line,
                    failed,
                },
            }
        ),
        prop::collection::vec(any::<u64>(), 0..8)
            .prop_map(|running| ToCoordinator::Heartbeat { running }),
    ]
}

/// JSON-significant tokens for mutating valid messages.
const JSON_TOKENS: &[&str] = &[
    "{",
    "}",
    "[",
    "]",
    ",",
    ":",
    "\"",
    "\\",
    "\\u0000",
    "\\ud800",
    "null",
    "true",
    "-",
    "1e400",
    "18446744073709551616",
    "-1",
    "0.5",
    "\"type\"",
    "\"hello\"",
    "\"job\"",
    "\u{0}",
    "\u{ffff}",
];

#[derive(Debug, Clone)]
enum Edit {
    Insert(usize, usize),
    Delete(usize, usize),
}

fn edits() -> impl Strategy<Value = Vec<Edit>> {
    prop::collection::vec(
        prop_oneof![
            (any::<usize>(), 0..JSON_TOKENS.len()).prop_map(|(a, t)| Edit::Insert(a, t)),
            (any::<usize>(), 1usize..8).prop_map(|(a, n)| Edit::Delete(a, n)),
        ],
        1..5,
    )
}

fn mutate(text: &str, edits: &[Edit]) -> Vec<u8> {
    let mut b = text.as_bytes().to_vec();
    for e in edits {
        match *e {
            Edit::Insert(at, t) => {
                let at = at % (b.len() + 1);
                b.splice(at..at, JSON_TOKENS[t].bytes());
            }
            Edit::Delete(at, n) => {
                if !b.is_empty() {
                    let at = at % b.len();
                    let end = (at + n).min(b.len());
                    b.drain(at..end);
                }
            }
        }
    }
    b
}

/// Frames `payload` and reads it back as `T` at the handshake cap and the default cap:
/// no panic, and the only errors are the frame's.
fn decode_framed<T: serde::de::DeserializeOwned + std::fmt::Debug>(
    payload: &[u8],
) -> Result<(), TestCaseError> {
    for max in [HANDSHAKE_MAX_FRAME_BYTES, DEFAULT_MAX_FRAME_BYTES] {
        let mut buf = (payload.len() as u32).to_be_bytes().to_vec();
        buf.extend_from_slice(payload);
        let got: Result<T, _> = block_on(frame::read_message(&mut &buf[..], max));
        match got {
            Ok(_) => prop_assert!(!payload.is_empty() && payload.len() <= max as usize),
            Err(FrameError::Malformed(e)) => prop_assert!(!e.to_string().is_empty()),
            Err(FrameError::Empty) => prop_assert!(payload.is_empty()),
            Err(FrameError::Oversized { len, max: m }) => {
                prop_assert!(len as usize == payload.len() && len > max && m == max)
            }
            Err(e) => return Err(TestCaseError::fail(format!("unexpected {e}"))),
        }
    }
    Ok(())
}

fn round_trip<T>(msg: &T, chunk: usize) -> Result<(), TestCaseError>
where
    T: serde::Serialize + serde::de::DeserializeOwned + PartialEq + std::fmt::Debug,
{
    block_on(async {
        let mut buf = Vec::new();
        frame::write_message(&mut buf, msg, DEFAULT_MAX_FRAME_BYTES)
            .await
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        let mut r = Trickle { data: &buf, chunk };
        let back: T = frame::read_message(&mut r, DEFAULT_MAX_FRAME_BYTES)
            .await
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        prop_assert_eq!(&back, msg);
        prop_assert!(matches!(
            frame::read_frame(&mut r, DEFAULT_MAX_FRAME_BYTES).await,
            Err(FrameError::Closed)
        ));
        Ok(())
    })
}

skillopt_testkit::fuzz_targets! {
    short = SHORT, long = LONG;

    fn frame_streams(
        data in byte_stream(),
        max in prop_oneof![Just(HANDSHAKE_MAX_FRAME_BYTES), Just(DEFAULT_MAX_FRAME_BYTES), 1u32..64],
        chunk in 1usize..9,
    ) {
        prop_assert_eq!(observe(&data, max, chunk)?, model(&data, max));
    }

    fn frame_round_trip(
        payloads in prop::collection::vec(prop::collection::vec(any::<u8>(), 1..300), 0..6),
        chunk in 1usize..600,
    ) {
        let buf = block_on(async {
            let mut buf = Vec::new();
            for p in &payloads {
                frame::write_frame(&mut buf, p, 300).await.expect("under the cap");
            }
            buf
        });
        let mut want: Vec<Expected> = payloads.iter().cloned().map(Expected::Payload).collect();
        want.push(Expected::Closed);
        prop_assert_eq!(observe(&buf, 300, chunk)?, want);
    }

    fn message_mutations(
        w in to_worker(),
        c in to_coordinator(),
        e in edits(),
        raw in prop::collection::vec(any::<u8>(), 0..64),
    ) {
        let ws = serde_json::to_string(&w).expect("serializable");
        let cs = serde_json::to_string(&c).expect("serializable");
        for payload in [mutate(&ws, &e), mutate(&cs, &e), raw.clone()] {
            decode_framed::<ToWorker>(&payload)?;
            decode_framed::<ToCoordinator>(&payload)?;
        }
    }

    fn message_round_trip(w in to_worker(), c in to_coordinator(), chunk in 1usize..64) {
        round_trip(&w, chunk)?;
        round_trip(&c, chunk)?;
    }

    fn hex_and_proofs(
        s in prop_oneof![".{0,70}", "[0-9a-fA-F]{0,70}", "[0-9a-fA-Fg ]{64}"],
        bytes in prop::collection::vec(any::<u8>(), 0..40),
        secret in "[ -~]{1,20}",
    ) {
        // hex_decode: Some exactly for an even run of hex digits, and the inverse of
        // hex_encode.
        let valid = s.len() % 2 == 0 && s.bytes().all(|b| b.is_ascii_hexdigit());
        match auth::hex_decode(&s) {
            Some(b) => {
                prop_assert!(valid, "{:?} decoded", s);
                prop_assert_eq!(auth::hex_encode(&b), s.to_ascii_lowercase());
            }
            None => prop_assert!(!valid, "{:?} refused", s),
        }
        prop_assert_eq!(auth::hex_decode(&auth::hex_encode(&bytes)), Some(bytes.clone()));
        // A proof from the wire: any string is checked without panic, and only the
        // real one (in either case) verifies.
        let Ok(t) = Token::new(secret) else { return Ok(()) };
        let (cn, wn) = (&bytes[..bytes.len() / 2], &bytes[bytes.len() / 2..]);
        let real = t.worker_proof(cn, wn);
        prop_assert_eq!(t.verify_worker(cn, wn, &s), s.eq_ignore_ascii_case(&real));
        prop_assert!(t.verify_worker(cn, wn, &real.to_ascii_uppercase()));
        prop_assert!(!t.verify_coordinator(cn, wn, &real));
    }
}

/// Deep JSON nesting inside a frame under the cap: serde_json's recursion limit refuses it
/// (no stack overflow), and a huge prefix is refused before a byte of the body is read.
#[test]
fn deep_nesting_and_huge_prefixes_are_refused() {
    let mut payload = br#"{"type":"job","generation":1,"job":{"job_id":"","behavior_xml":"","robot_type":0,"scenario":"","extension":"#.to_vec();
    payload.extend(std::iter::repeat_n(b'[', 500_000));
    let got: Result<ToWorker, _> = block_on(frame::read_message(
        &mut &[(payload.len() as u32).to_be_bytes().to_vec(), payload].concat()[..],
        DEFAULT_MAX_FRAME_BYTES,
    ));
    assert!(
        matches!(&got, Err(FrameError::Malformed(e)) if e.to_string().contains("recursion limit")),
        "{got:?}"
    );
    for len in [u32::MAX, DEFAULT_MAX_FRAME_BYTES + 1] {
        let header = len.to_be_bytes();
        let mut r = Trickle {
            data: &header,
            chunk: 1,
        };
        match block_on(frame::read_frame(&mut r, DEFAULT_MAX_FRAME_BYTES)) {
            Err(FrameError::Oversized { len: l, max }) => {
                assert_eq!((l, max), (len, DEFAULT_MAX_FRAME_BYTES))
            }
            other => panic!("expected Oversized, got {other:?}"),
        }
    }
}

/// Bugs the targets found, each fixed; these pin the fixes.
mod findings {
    use super::*;

    /// Finding 1: without serde_json's `float_roundtrip` a job's `max_sim_time_s` of
    /// 5.8423998297244275e115 reached the worker as 5.842399829724427e115 (1 ulp off).
    #[test]
    fn job_option_floats_round_trip_bit_for_bit() {
        for v in [
            5.842_399_829_724_427_5e115,
            0.1 + 0.2,
            f64::MIN_POSITIVE,
            2.5e-308,
        ] {
            let opts = JobOptions {
                max_sim_time_s: Some(v),
                wait_after_s: Some(-v),
            };
            let back: JobOptions =
                serde_json::from_str(&serde_json::to_string(&opts).unwrap()).unwrap();
            assert_eq!(back.max_sim_time_s.map(f64::to_bits), Some(v.to_bits()));
            assert_eq!(back.wait_after_s.map(f64::to_bits), Some((-v).to_bits()));
        }
    }
}
