use skillopt_skills::*;
#[test]
fn smoke() {
    for f in [
        "thesis/original/GetUpBack.xml",
        "thesis/original/RotAroundLeft40.xml",
        "thesis/optimized/SideLeft.xml",
        "common/ZeroWalk.xml",
    ] {
        let p = format!("{}/../../behaviors/{f}", env!("CARGO_MANIFEST_DIR"));
        let b = Behavior::load(&p).unwrap_or_else(|e| panic!("{e}"));
        let x = b.to_xml();
        println!("{x}");
        let b2 = Behavior::from_str(&x, &p).unwrap_or_else(|e| panic!("{e}\n{x}"));
        assert_eq!(b, b2);
    }
}
