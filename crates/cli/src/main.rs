//! The `skillopt` binary: the command line of [`skillopt_cli`], with no test hooks.

fn main() {
    skillopt_cli::main_with(&skillopt_cli::Hooks::default());
}
