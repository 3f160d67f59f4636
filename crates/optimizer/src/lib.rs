//! skillopt-optimizer (see ARCHITECTURE.md)
