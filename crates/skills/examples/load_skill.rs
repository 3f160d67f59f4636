//! Loads each skill file given on the command line and prints the result: the tool behind
//! docs/hardening.md's time and memory figures (`/usr/bin/time -v cargo run --release
//! --example load_skill -- FILE`).

fn main() {
    let mut failed = false;
    for path in std::env::args().skip(1) {
        let t = std::time::Instant::now();
        match skillopt_skills::Behavior::load(&path) {
            Ok(b) => println!("{path}: read `{}` in {:?}", b.name, t.elapsed()),
            Err(e) => {
                failed = true;
                println!("refused in {:?}: {e}", t.elapsed())
            }
        }
    }
    std::process::exit(i32::from(failed));
}
