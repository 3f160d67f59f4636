//! The messages, serde_json inside frames (`frame.rs`). Each message is a JSON
//! object whose `"type"` field names it. The thesis's payloads are kept verbatim:
//! `TrialSpec::skill_wire` is the 5.5.2 wire string and `TrialOutcome::data_line`
//! the 5.7 experiment-data line.
//!
//! Sequence (C = coordinator, W = worker):
//! ```text
//! C: challenge{protocol, version, coordinator_nonce}
//! W: hello{version, worker_nonce, proof, threads, name}
//! C: welcome{proof, heartbeat_interval_ms, silence_timeout_ms, max_frame_bytes} | reject{reason}
//! W: request{slots}                  (pull: one per free slot, again after each result)
//! C: job{generation, job}            (before the first trial of each job generation)
//! C: trial{ticket, generation, trial}
//! W: heartbeat{running}  C: heartbeat  (both ways, every heartbeat interval)
//! W: result{ticket, outcome}
//! C: shutdown                        (the run is over: the worker exits 0)
//! ```

use serde::{Deserialize, Serialize};

use super::{JobSpec, TrialOutcome, TrialSpec};

/// Bumped on any incompatible change; both sides refuse a different version. 2 (session
/// 16): a result's experiment-data line may carry a ninth field (`up_time`), which a
/// version-1 coordinator would refuse and score as a failed trial.
pub const PROTOCOL_VERSION: u32 = 2;

/// The protocol's name in the challenge, so that a worker that reached something
/// else (a web server, a SimSpark port) says so clearly.
pub const PROTOCOL_NAME: &str = "skillopt";

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum ToWorker {
    Challenge {
        protocol: String,
        version: u32,
        /// Hex, `auth::NONCE_BYTES` bytes.
        coordinator_nonce: String,
    },
    Welcome {
        /// Hex HMAC, see `auth`.
        proof: String,
        heartbeat_interval_ms: u64,
        silence_timeout_ms: u64,
        max_frame_bytes: u32,
    },
    Reject {
        reason: String,
    },
    Job {
        generation: u64,
        job: JobSpec,
    },
    Trial {
        /// The coordinator's id for this assignment; the result must quote it.
        ticket: u64,
        generation: u64,
        trial: TrialSpec,
    },
    Heartbeat,
    Shutdown,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum ToCoordinator {
    Hello {
        version: u32,
        /// Hex, `auth::NONCE_BYTES` bytes.
        worker_nonce: String,
        /// Hex HMAC, see `auth`.
        proof: String,
        threads: u32,
        /// Free text for logs (host name, pid).
        name: String,
    },
    Request {
        slots: u32,
    },
    Result {
        ticket: u64,
        outcome: TrialOutcome,
    },
    Heartbeat {
        /// Tickets running now.
        running: Vec<u64>,
    },
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_are_tagged_json_and_round_trip() {
        let m = ToWorker::Trial {
            ticket: 7,
            generation: 1,
            trial: TrialSpec {
                trial_id: 3,
                candidate: 1,
                experiment: 2,
                seed: 99,
                skill_wire: "0.1 0.2\n0.3".into(),
            },
        };
        let s = serde_json::to_string(&m).unwrap();
        assert!(s.starts_with(r#"{"type":"trial","ticket":7"#), "{s}");
        assert_eq!(serde_json::from_str::<ToWorker>(&s).unwrap(), m);
        let r = ToCoordinator::Result {
            ticket: 7,
            outcome: TrialOutcome {
                trial_id: 3,
                data_line: "1 0 0.5 0 0 0 0".into(),
                failed: None,
            },
        };
        let s = serde_json::to_string(&r).unwrap();
        assert_eq!(serde_json::from_str::<ToCoordinator>(&s).unwrap(), r);
        assert!(serde_json::from_str::<ToCoordinator>(r#"{"type":"launch_missiles"}"#).is_err());
    }
}
