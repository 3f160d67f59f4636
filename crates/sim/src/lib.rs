//! skillopt-sim: SimSpark's RoboCup 3D Nao on rapier3d, and the Booster T1 on RCSSServerMJ's
//! rules beside it (`t1`).
//!
//! See `crates/sim/README.md` for the frames, the SimSpark semantics implemented here and the
//! deviations from SimSpark (with the measurements behind them).

pub mod bench;
pub mod model;
pub mod quat;
pub mod t1;
pub mod world;

pub use model::{
    BodySpec, Geometry, JOINT_NAMES_BY_ID, JointSpec, ModelError, RobotModel, joint_id,
};
/// ODE's joint-stop parameters (vendored rapier, VENDORED.md change 11).
pub use rapier3d::dynamics::OdeJointStops;
pub use t1::{
    MotorCommand, T1_MAX_ROBOTS, T1BallState, T1Config, T1Env, T1MechState, T1Model, T1Perception,
    T1Physics, T1World, T1WorldState,
};
pub use world::{
    CYCLE_S, FootBox, FootForce, KinematicState, NoiseConfig, Perception, PhysicsSettings,
    SIMSPARK_CONTACT_ERP_CFM, SIMSPARK_CONTACT_SURFACE_LAYER_M, SIMSPARK_JOINT_STOPS, SimError,
    StartState, World, WorldConfig, WorldState,
};
