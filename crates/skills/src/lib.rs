//! skillopt-skills (see ARCHITECTURE.md)
