//! A client for the real SimSpark (rcssserver3d 0.7.3), the simulator the RoboCup 3D league
//! ran its Nao in: the reference skillopt's own physics is measured against.
//!
//! * [`frame`]: 4-byte big-endian length-prefixed messages, capped, every read with a deadline;
//! * [`sexp`]: a bounded S-expression reader;
//! * [`percept`]: the agent's percept (time, GS, GYR, ACC, HJ, FRP, See mypos/myorien);
//! * [`effector`]: scene, init, beam, joint speeds by skill id, syn;
//! * [`monitor`]: the scene-graph stream (torso pose) and trainer commands;
//! * [`client`]: a lock-step sync-mode session (agent + monitor);
//! * [`server`]: starting a local rcssserver3d with the measuring configuration;
//! * [`trace`]: golden-trace rows, CSV writer and reader;
//! * [`tracecsv`]: the file form shared with RCSSServerMJ's T1 traces (meta lines, header,
//!   `cycle,time_s,phase` rows, compact numbers).

pub mod client;
pub mod effector;
pub mod frame;
pub mod monitor;
pub mod percept;
pub mod record;
pub mod server;
pub mod sexp;
pub mod trace;
pub mod tracecsv;
pub mod trial;

pub use client::{ClientError, Session, SessionConfig};
pub use monitor::{BodyPose, SceneTracker};
pub use percept::Percept;
pub use server::{LocalServer, RsgEdit, ServerOptions};
