//! skillopt-skills: FC Portugal XML behaviours, their player, the wire string and the
//! experiment-data line. No physics here (see ARCHITECTURE.md and docs/skills.md).

mod dom;
pub mod entities;
pub mod error;
pub mod experiment;
pub mod fcp;
pub mod joints;
pub mod limits;
pub mod mirror;
pub mod model;
pub mod numbering;
pub mod player;
pub mod reader;
pub mod t1;
pub mod walk;
pub mod wire;
mod writer;

pub use error::{Location, SkillError, SkillErrorKind};
pub use experiment::{ExperimentData, ExperimentParseError};
pub use fcp::{
    FcpController, FcpError, FcpGetUp, FcpSlotPlayer, GetUpObservation, GetUpOutcome, GetUpPhase,
    Pose, Side, TargetStatus,
};
pub use joints::JointLimits;
pub use limits::Limits;
pub use model::{
    Behavior, BehaviorKind, CpgBehavior, Dialect, EntityDecl, EntityRef, Interpolation,
    ParamBehavior, Pattern, Slot, SlotBehavior, SlotMove, Step, StepBehavior, StepController,
    StepMove, Value,
};
pub use player::{Command, Player, PlayerError, PlayerOptions, cpg_envelope};
pub use reader::LoadOptions;
pub use t1::{T1Command, T1Player};
pub use walk::{LegGeometry, WalkBehavior, WalkParam};
pub use wire::WireError;
