//! skillopt-worker (see ARCHITECTURE.md)
