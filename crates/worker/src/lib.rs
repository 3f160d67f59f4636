//! skillopt-worker (see ARCHITECTURE.md)

pub mod output;
