//! skillopt-sim: SimSpark's RoboCup 3D Nao on rapier3d.
//!
//! See `crates/sim/README.md` for the frames, the SimSpark semantics implemented here and the
//! deviations from SimSpark (with the measurements behind them).

pub mod bench;
pub mod model;
pub mod world;

pub use model::{
    BodySpec, Geometry, JOINT_NAMES_BY_ID, JointSpec, ModelError, RobotModel, joint_id,
};
pub use world::{
    CYCLE_S, FootForce, NoiseConfig, Perception, PhysicsSettings, SimError, StartState, World,
    WorldConfig, WorldState,
};
