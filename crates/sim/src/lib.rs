//! skillopt-sim (see ARCHITECTURE.md)
