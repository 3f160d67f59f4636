//! `skillopt-worker --connect host:port`: joins a running `skillopt optimize`.

fn main() {
    eprintln!("skillopt-worker: not implemented yet");
    std::process::exit(2);
}
