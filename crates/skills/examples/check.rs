//! Loads skill files and prints what they are, or the error: `cargo run -p skillopt-skills --example check -- FILE...`
fn main() {
    let mut bad = false;
    for f in std::env::args().skip(1) {
        match skillopt_skills::Behavior::load(&f) {
            Ok(b) => println!("{f}: ok, {} `{}`", b.type_name(), b.name),
            Err(e) => {
                bad = true;
                println!("{e}")
            }
        }
    }
    std::process::exit(i32::from(bad));
}
