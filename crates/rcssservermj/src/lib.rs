//! A client for RCSSServerMJ (PyPI `rcsssmj` 0.2.1, MuJoCo 3.5.0), the RoboCup 3D league's
//! simulator since 2026, and its Booster T1: the reference skillopt's T1 is measured against,
//! and the official server a T1 skill is finally checked on.
//!
//! * [`joints`]: the T1's effector and perceptor names, effector order;
//! * [`percept`]: the agent's perception (time, game state, torso pose, gyro, accelerometer,
//!   joint angles and velocities), bounded parse (SimSpark's S-expression reader);
//! * [`effector`]: init, beam, per-joint PD motor commands `(q dq kp kd tau)`, syn, and the
//!   monitor's placement commands;
//! * [`client`]: a lock-step sync-mode [`Session`] (the framing is SimSpark's: 4-byte
//!   big-endian length prefix, capped, a deadline on every read) with the server's quirks
//!   guarded;
//! * [`server`]: [`LocalServer`], `python3 -m rcsssmj` on given ports, killed on drop;
//! * [`trace`]: golden-trace rows, CSV writer and reader;
//! * [`record`]: scripted motions and their recording (`rcssservermj-record`);
//! * [`world`]: [`ServerWorld`], a session as a `skillopt_sim::T1Env`, so the T1 trial flow
//!   of `skillopt_trial::t1` plays on the server unchanged.

pub mod client;
pub mod effector;
pub mod joints;
pub mod percept;
pub mod record;
pub mod server;
pub mod trace;
pub mod world;

pub use client::{ClientError, Session, SessionConfig};
pub use percept::Perception;
pub use server::{LocalServer, ServerOptions};
pub use world::ServerWorld;
