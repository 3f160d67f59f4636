//! The hostile-input corpus (tests/hostile/xml/ at the repository root, plus inputs too
//! large to commit, generated here): every file is refused (or, for `-0`, read) with the
//! specific error, naming file, line, column and the limit, quickly and in little memory.
//!
//! "Quickly" is asserted as under 1 s of wall time per file (each takes milliseconds; the
//! bound only catches a lost budget, which takes minutes and gigabytes). "Little memory" is
//! asserted on the whole test process's peak resident size (VmHWM, Linux), which stays under
//! 100 MB only if every file here is refused without expanding it.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use skillopt_skills::*;

fn corpus(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/hostile/xml")
        .join(name)
}

/// Peak resident set size of this process, bytes (None off Linux).
fn peak_rss_bytes() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = s.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}

const MAX_TIME: Duration = Duration::from_secs(1);
const MAX_RSS: u64 = 100 << 20;

fn check_small() {
    if let Some(rss) = peak_rss_bytes() {
        assert!(rss < MAX_RSS, "peak RSS {} MB is over 100 MB", rss >> 20);
    }
}

/// Loads `path`, expecting an error of `kind` at `line` (and `column` when given) whose
/// message holds every one of `words`; checks time and memory.
fn refused(
    path: &Path,
    kind: SkillErrorKind,
    line: usize,
    column: Option<usize>,
    words: &[&str],
) -> SkillError {
    let t = Instant::now();
    let e = Behavior::load(path).expect_err("the hostile file must be refused");
    let took = t.elapsed();
    assert!(took < MAX_TIME, "{} took {took:?}", path.display());
    check_small();
    assert_eq!(e.kind(), kind, "{e}");
    let loc = e.location().unwrap_or_else(|| panic!("no location in {e}"));
    assert_eq!(loc.file, path.display().to_string(), "{e}");
    assert_eq!(loc.line, line, "{e}");
    if let Some(c) = column {
        assert_eq!(loc.column, c, "{e}");
    }
    let msg = e.to_string();
    assert!(
        msg.starts_with(&format!("{}:{}:{}: ", loc.file, loc.line, loc.column)),
        "{msg}"
    );
    for w in words {
        assert!(msg.contains(w), "`{w}` missing from: {msg}");
    }
    e
}

/// 1-based column of the first `needle` on 1-based `line` of the file.
fn column_of(path: &Path, line: usize, needle: &str) -> usize {
    let text = String::from_utf8_lossy(&std::fs::read(path).unwrap()).into_owned();
    let l = text.lines().nth(line - 1).unwrap();
    l[..l.find(needle).unwrap()].chars().count() + 1
}

#[test]
fn billion_laughs_7_levels_of_20_is_refused_by_the_expansion_budget() {
    let p = corpus("billion_laughs.xml");
    // The reference is on line 12: `<behavior name="&lol7;" ...>`.
    let col = column_of(&p, 12, "&lol7;");
    let e = refused(
        &p,
        SkillErrorKind::Limit,
        12,
        Some(col),
        &["entity expansion exceeds its budget", "64 KiB", "10 times"],
    );
    // It stopped just past the allowance (64 KiB; 10 x 1159 bytes is less), not at
    // 20^7 x 3 bytes = 3.8 GB.
    let n = spent(&e);
    assert!(n > 64 << 10 && n < (64 << 10) + 100, "{e}");
}

/// The expanded bytes an expansion-budget error reports ("over N bytes expanded").
fn spent(e: &SkillError) -> usize {
    e.to_string()
        .split("over ")
        .nth(1)
        .and_then(|r| r.split(' ').next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("no expanded size in {e}"))
}

#[test]
fn billion_laughs_10_levels_of_10_is_refused() {
    let p = corpus("billion_laughs_10x10.xml");
    let col = column_of(&p, 15, "&lol10;");
    refused(
        &p,
        SkillErrorKind::Limit,
        15,
        Some(col),
        &["entity expansion exceeds its budget"],
    );
}

#[test]
fn quadratic_blowup_is_refused_by_the_amplification_factor() {
    // A 16 KiB entity referenced 1,000 times (16 MB expanded) from a 50 KB file: refused
    // when the expansion passes 10 times the file's size, at the slot where that happens.
    // That is the 32nd slot (line 37): 32 x 16 KiB = 512 KiB > 10 x 51,501 bytes.
    let p = corpus("quadratic_blowup.xml");
    let e = refused(
        &p,
        SkillErrorKind::Limit,
        37,
        Some(column_of(&p, 37, "&big;")),
        &[
            "entity expansion exceeds its budget",
            "51501-byte document",
            "10 times",
        ],
    );
    let n = spent(&e);
    assert!(n > 10 * 51_501 && n < 10 * 51_501 + 17_000, "{e}");
}

#[test]
fn deep_nesting_is_refused_at_the_depth_limit() {
    let p = corpus("deep_nesting.xml");
    // Root at depth 1; the 32nd <slot> would be depth 33: it starts at column 1 + 31 * 16.
    refused(
        &p,
        SkillErrorKind::Limit,
        2,
        Some(1 + 31 * 16),
        &["nested more than 32 deep", "nesting limit"],
    );
}

#[test]
fn recursive_entities_are_refused() {
    let p = corpus("recursive_entity.xml");
    let col = column_of(&p, 6, "&a;");
    refused(
        &p,
        SkillErrorKind::Malformed,
        6,
        Some(col),
        &["expands recursively", "entity nesting limit"],
    );
}

#[test]
fn a_non_utf8_byte_in_a_number_is_named() {
    // Not UTF-8: read as ISO-8859-1 (which the thesis's files declare), so 0xFF is `ÿ`.
    let p = corpus("non_utf8.xml");
    refused(
        &p,
        SkillErrorKind::NotANumber,
        4,
        Some(column_of(&p, 4, "1")),
        &["angle", "expected a number", "1\u{ff}0"],
    );
}

#[test]
fn a_truncated_file_is_refused() {
    let p = corpus("truncated.xml");
    refused(&p, SkillErrorKind::Malformed, 5, None, &["not well-formed"]);
}

#[test]
fn nul_bytes_are_refused_where_they_are() {
    let p = corpus("nul_bytes.xml");
    refused(
        &p,
        SkillErrorKind::Malformed,
        3,
        Some(column_of(&p, 3, "\0")),
        &["U+0000", "control character"],
    );
}

#[test]
fn absurd_numbers_are_refused_and_minus_zero_is_kept() {
    let p = corpus("number_1e400.xml");
    refused(
        &p,
        SkillErrorKind::NotANumber,
        3,
        Some(column_of(&p, 3, "1e400")),
        &["`1e400`", "not finite"],
    );
    let p = corpus("number_nan.xml");
    refused(
        &p,
        SkillErrorKind::NotANumber,
        2,
        Some(column_of(&p, 2, "NaN")),
        &["wait", "`NaN`", "not finite"],
    );
    let p = corpus("joint_id_20_digits.xml");
    refused(
        &p,
        SkillErrorKind::BadJoint,
        3,
        Some(column_of(&p, 3, "1234")),
        &["joint id 12345678901234567890", "joints 0-23"],
    );
    // Beyond u64: not a number (of the kind a joint id is) at all.
    let t = "<behavior name=\"n\" type=\"SlotBehavior\">\n<slot delta=\"0.1\"><move id=\"123456789012345678901234567890\" angle=\"1\"/></slot>\n</behavior>";
    let e = Behavior::from_str(t, "id30.xml").unwrap_err();
    assert_eq!(e.kind(), SkillErrorKind::NotANumber, "{e}");
    assert!(
        e.to_string()
            .starts_with("id30.xml:2:29: joint id: expected a non-negative integer"),
        "{e}"
    );
    let p = corpus("number_too_long.xml");
    refused(
        &p,
        SkillErrorKind::Limit,
        2,
        Some(column_of(&p, 2, "0.0")),
        &["503 characters", "at most 400", "number length limit"],
    );
    // -0 is a number: read, and written back as -0 (bit for bit).
    let b = Behavior::load(corpus("number_negative_zero.xml")).unwrap();
    let BehaviorKind::Slot(s) = &b.kind else {
        panic!()
    };
    assert_eq!(s.slots[0].delta_s.value.to_bits(), (-0.0f64).to_bits());
    assert_eq!(
        s.slots[0].moves[0].angle_deg.value.to_bits(),
        (-0.0f64).to_bits()
    );
    let back = Behavior::from_str(&b.to_xml(), "number_negative_zero.xml").unwrap();
    assert_eq!(format!("{back:?}"), format!("{b:?}"));
}

#[test]
fn too_many_attributes_are_refused() {
    let p = corpus("many_attributes.xml");
    refused(
        &p,
        SkillErrorKind::Limit,
        3,
        Some(column_of(&p, 3, "<move")),
        &["more than 32 attributes", "attribute limit"],
    );
}

#[test]
fn a_param_directory_that_contains_itself_is_refused() {
    let p = corpus("param_loop/loop.xml");
    let t = Instant::now();
    let e = Behavior::load(&p).expect_err("a directory loop must be refused");
    assert!(t.elapsed() < MAX_TIME);
    assert_eq!(e.kind(), SkillErrorKind::Limit, "{e}");
    let msg = e.to_string();
    assert!(
        msg.contains("nested more than 4 deep") && msg.contains(":1:1: "),
        "{msg}"
    );
}

#[test]
fn a_param_directory_is_not_followed_when_the_options_forbid_it() {
    // XML from the network must not make a worker read local files.
    let t = "<behavior name=\"p\" type=\"ParamBehavior\" directory=\"/etc\"/>";
    let opts = LoadOptions {
        param_directories: false,
        ..Default::default()
    };
    let e = Behavior::from_str_with(t, "net.xml", &opts).unwrap_err();
    assert_eq!(e.kind(), SkillErrorKind::Structure, "{e}");
    assert!(
        e.to_string()
            .starts_with("net.xml:1:52: ParamBehavior `directory`: not followed"),
        "{e}"
    );
}

/// Writes `text` to a temporary file named `name` (removed when dropped).
struct TempFile(PathBuf);

impl TempFile {
    fn new(name: &str, text: &[u8]) -> Self {
        let dir = std::env::temp_dir().join(format!("skillopt-hostile-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        TempFile(p)
    }
}

impl Drop for TempFile {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.0);
    }
}

#[test]
fn a_million_slots_are_refused_by_the_file_size_limit() {
    // 17 MB: too large to commit, generated.
    let mut t = String::from("<behavior name=\"m\" type=\"SlotBehavior\">\n");
    for _ in 0..1_000_000 {
        t.push_str("<slot delta=\"1\"/>\n");
    }
    t.push_str("</behavior>\n");
    let f = TempFile::new("million_slots.xml", t.as_bytes());
    drop(t);
    // The limit (4 MiB) is crossed on line 1 + 4 MiB / 18 bytes per line.
    let line = 1 + ((4 << 20) - 41) / 18 + 1;
    refused(
        &f.0,
        SkillErrorKind::Limit,
        line,
        None,
        &["larger than 4 MiB", "file size limit"],
    );
    // In memory (as from a coordinator) too.
}

#[test]
fn more_slots_than_the_slot_limit_are_refused() {
    let mut t = String::from("<behavior name=\"m\" type=\"SlotBehavior\">\n");
    for _ in 0..5_000 {
        t.push_str("<slot delta=\"1\"/>\n");
    }
    t.push_str("</behavior>\n");
    let e = Behavior::from_str(&t, "many.xml").unwrap_err();
    assert_eq!(e.kind(), SkillErrorKind::Limit, "{e}");
    // Slot 4097 is on line 4098.
    assert!(
        e.to_string()
            .starts_with("many.xml:4098:1: <behavior> has more than 4096 slots"),
        "{e}"
    );
    assert!(e.to_string().contains("slots limit"), "{e}");
}

#[test]
fn a_huge_attribute_is_refused_by_the_attribute_limit() {
    let t = format!(
        "<behavior name=\"{}\" type=\"SlotBehavior\">\n<slot delta=\"1\"/>\n</behavior>\n",
        "x".repeat(1 << 20)
    );
    let f = TempFile::new("huge_attribute.xml", t.as_bytes());
    refused(
        &f.0,
        SkillErrorKind::Limit,
        1,
        Some(17),
        &["attribute `name` is 1 MiB long", "at most 16 KiB"],
    );
}

#[test]
fn too_many_elements_and_entities_are_refused() {
    let mut t = String::from("<behavior name=\"m\" type=\"SlotBehavior\">\n<slot delta=\"1\">\n");
    for _ in 0..60_000 {
        t.push_str("<move/>");
    }
    t.push_str("</slot>\n</behavior>\n");
    let e = Behavior::from_str(&t, "elements.xml").unwrap_err();
    assert_eq!(e.kind(), SkillErrorKind::Limit, "{e}");
    // Element 50,001 is the 49,999th <move> on line 3.
    let col = 1 + 49_998 * 7;
    assert!(
        e.to_string()
            .starts_with(&format!("elements.xml:3:{col}: more than 50000 elements")),
        "{e}"
    );
    let mut t = String::from("<!DOCTYPE behavior [\n");
    for i in 0..1_001 {
        t.push_str(&format!("<!ENTITY e{i} \"1\">\n"));
    }
    t.push_str("]>\n<behavior name=\"m\" type=\"SlotBehavior\"/>\n");
    let e = Behavior::from_str(&t, "entities.xml").unwrap_err();
    assert!(
        e.to_string()
            .starts_with("entities.xml:1002:10: more than 1000 entity declarations"),
        "{e}"
    );
}
