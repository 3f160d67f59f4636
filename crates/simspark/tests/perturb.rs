//! Perturbing the oracle (docs/fidelity.md): `ServerOptions::world_erp` and `rsg_edits` change
//! the configuration a real SimSpark runs with. Skipped with a message when rcssserver3d is not
//! on PATH.

use skillopt_simspark::server::{ServerError, find_rcssserver3d};
use skillopt_simspark::{LocalServer, RsgEdit, ServerOptions};

fn have_server() -> bool {
    let ok = find_rcssserver3d().is_some();
    if !ok {
        eprintln!(
            "SKIPPED: rcssserver3d is not on PATH (build ../shared/simspark, then `. ../shared/simspark/env.sh`)"
        );
    }
    ok
}

#[test]
fn an_edit_whose_text_is_not_in_the_file_names_the_file_and_the_text() {
    if !have_server() {
        return;
    }
    let opts = ServerOptions {
        rsg_edits: vec![RsgEdit {
            file: "hingejoint.rsg".into(),
            save_as: None,
            from: "(def $Bounce 7)".into(),
            to: "(def $Bounce 0)".into(),
        }],
        ..ServerOptions::default()
    };
    let Err(e) = LocalServer::start(&opts) else {
        panic!("started with an impossible edit")
    };
    assert!(matches!(e, ServerError::Install { .. }), "{e}");
    let msg = e.to_string();
    assert!(
        msg.contains("hingejoint.rsg")
            && msg.contains("(def $Bounce 7)")
            && msg.contains("found it 0 times"),
        "{msg}"
    );
}

/// The edits land in the run directory, in order (a variant file saved under a new name, an
/// edit of the server's own naoneckhead.rsg copy), and the world ERP in the main script; the
/// server runs with them.
#[test]
fn edits_and_the_world_erp_are_written_where_simspark_reads_them() {
    if !have_server() {
        return;
    }
    let opts = ServerOptions {
        world_erp: Some(0.9),
        keep_run_dir: true,
        tag: "perturb-test".into(),
        rsg_edits: vec![
            RsgEdit {
                file: "hingejoint.rsg".into(),
                save_as: Some("hingejoint_bounce.rsg".into()),
                from: "(def $Bounce        1)".into(),
                to: "(def $Bounce        0.5)".into(),
            },
            // naoneckhead.rsg is already the server's own copy (mypos on): the edit applies
            // on top of it.
            RsgEdit {
                file: "naoneckhead.rsg".into(),
                save_as: None,
                from: "(setSenseMyPos true)".into(),
                to: "(setSenseMyPos true) ; edited".into(),
            },
        ],
        ..ServerOptions::default()
    };
    let mut srv = LocalServer::start(&opts).expect("server starts");
    let dir = srv.run_dir().to_path_buf();
    srv.stop();
    let read = |p: &str| std::fs::read_to_string(dir.join(p)).expect(p);
    assert!(read("rsg/agent/nao/hingejoint_bounce.rsg").contains("(def $Bounce        0.5)"));
    assert!(
        !dir.join("rsg/agent/nao/hingejoint.rsg").exists(),
        "the original is not shadowed"
    );
    assert!(read("rsg/agent/nao/naoneckhead.rsg").contains("(setSenseMyPos true) ; edited"));
    assert!(read("anchor.rb").contains("setERP(0.9)"));
    let log = read("server.log");
    assert!(!log.contains("undefined method"), "{log}");
    let _ = std::fs::remove_dir_all(&dir);
}
