//! Physics variants: a trial played on perturbed physics (robust scoring over physics, a.k.a.
//! domain randomization; issue 14, docs/optimizers.md "Physics-robust scoring").
//!
//! skillopt's physics is not SimSpark's yet, and a skill optimized on one physics exploits it
//! (docs/experiments.md: the optimized GetUpFront gets up on skillopt and never on SimSpark).
//! Scoring a candidate over several physics variants keeps only skills that hold up across
//! them. A variant is named by text, so that it travels in a job (`JobSpec::extension`) and a
//! config (`[robust] physics`) unchanged:
//!
//! `term(+term)*`, each term `default` (skillopt's physics, SimSpark-like), `rapier`
//! (rapier's own settings, the default up to session 11: [`PhysicsSettings::rapier`]),
//! `simspark` (what the default adds to those, [`PhysicsSettings::with_simspark`]),
//! `simspark_slip` (ODE's force-dependent slip,
//! [`PhysicsSettings::with_simspark_slip`]), `simspark_drag` (SimSpark's per-body drag,
//! [`PhysicsSettings::with_simspark_drag`]), `ode_joint_give` (ODE's joint give at SimSpark's
//! world ERP, [`PhysicsSettings::with_ode_joint_give`]), `exact_motors` (the motor rows solved
//! exactly, [`PhysicsSettings::exact_motors`]), `no_contact_recycling` (contacts recomputed
//! every step, [`PhysicsSettings::contact_recycling`]), `no_speculative_contacts` (contacts only
//! within the prediction distance, [`PhysicsSettings::speculative_contacts`]),
//! `condensed_motor_contacts` (the contacts condensed against the exact motor block,
//! [`PhysicsSettings::condensed_motor_contacts`]), `ode_contacts` (ODE's soft contact at
//! SimSpark's robot-ground ERP and CFM, [`PhysicsSettings::ode_contacts`]) or `KNOB_VALUE`
//! with KNOB one of
//! [`KNOBS`], e.g.
//! `simspark_slip+armature_0.003`. Terms apply left to right on [`PhysicsSettings::default`].
//!
//! Experiment `e` of a candidate plays variant `e mod n` of the job's `n` variants
//! ([`variant_of_experiment`]), so a trial stays a pure function of (skill, robot, scenario,
//! seed, physics variant) and a resumed run meets the same physics as an uninterrupted one.

use skillopt_net::JobSpec;
use skillopt_sim::{PhysicsSettings, T1Physics};

/// `JobSpec::extension` key: the job's physics variants, a JSON array of variant texts
/// (absent or empty: every trial on the default physics).
pub const EXT_PHYSICS: &str = "physics";

/// The variant whose experiments play on the robot's official server instead of skillopt's
/// simulator (session 14; the T1's: RCSSServerMJ). A whole variant, not a term: it takes no
/// `+`. [`SimExecutor`](crate::SimExecutor) fails such a trial with a message saying how to
/// get one; `skillopt optimize --servers N` routes them to local servers (docs/t1.md,
/// "Optimizing with the server in the loop"). Such a trial is deterministic only as far as the
/// server is (rcsssmj: the same outcome per seed, not always the same bits).
pub const SERVER_VARIANT: &str = "server";

/// Presets: whole-settings terms.
pub const PRESETS: [&str; 11] = [
    "default",
    "rapier",
    "simspark",
    "simspark_slip",
    "simspark_drag",
    "ode_joint_give",
    "exact_motors",
    "no_contact_recycling",
    "no_speculative_contacts",
    "condensed_motor_contacts",
    "ode_contacts",
];

/// The numeric knobs of a variant: (name, allowed range, what it sets). The ranges are
/// sanity bounds (far outside them rapier's solver is not the question any more).
pub const KNOBS: [(&str, f64, f64, &str); 10] = [
    (
        "friction",
        0.05,
        100.0,
        "Coulomb friction mu of robot contacts",
    ),
    ("slip", 0.0, 0.1, "ODE force-dependent slip, m/s per N"),
    ("armature", 0.0, 0.1, "rotor inertia per hinge, kg m^2"),
    (
        "contact_hz",
        5.0,
        1000.0,
        "contact softness: natural frequency, Hz",
    ),
    (
        "damping_ratio",
        0.1,
        100.0,
        "contact softness: damping ratio",
    ),
    (
        "joint_damping",
        0.0,
        10.0,
        "damping per hinge, N m per rad/s",
    ),
    (
        "motor_gain",
        1e2,
        1e9,
        "velocity-motor gain (stiffness of the motor row)",
    ),
    (
        "prediction",
        0.0,
        0.05,
        "contact prediction distance, m (rapier's 0.02; ODE's contacts start on overlap)",
    ),
    (
        "surface_layer",
        0.0,
        0.01,
        "contact surface layer, m: penetration left uncorrected (ODE's; SimSpark's 0.001)",
    ),
    (
        "pgs",
        1.0,
        1024.0,
        "PGS iterations per sub-step, an integer (the default 32; 128 converges the solve)",
    ),
];

/// The knobs of [`KNOBS`] that count something (the value must be a whole number).
pub const INTEGER_KNOBS: [&str; 1] = ["pgs"];

/// The settings of variant `text`, or what is wrong with it.
pub fn parse_variant(text: &str) -> Result<PhysicsSettings, String> {
    let mut p = PhysicsSettings::default();
    if text.trim().is_empty() {
        return Err("empty physics variant".into());
    }
    for term in text.split('+') {
        let term = term.trim();
        p = match term {
            "default" => PhysicsSettings::default(),
            // rapier's own settings, the default up to session 11 (`PhysicsSettings::rapier`).
            "rapier" => PhysicsSettings::rapier(),
            "simspark" => p.with_simspark(),
            "simspark_slip" => p.with_simspark_slip(),
            "simspark_drag" => p.with_simspark_drag(),
            "ode_joint_give" => p.with_ode_joint_give(),
            // The motor rows solved exactly in the multibody (`PhysicsSettings::exact_motors`).
            "exact_motors" => PhysicsSettings {
                exact_motors: true,
                ..p
            },
            // Contacts recomputed every step, as ODE does (`PhysicsSettings::contact_recycling`).
            "no_contact_recycling" => PhysicsSettings {
                contact_recycling: false,
                ..p
            },
            // Contacts only within the prediction distance (`PhysicsSettings::speculative_contacts`).
            "no_speculative_contacts" => PhysicsSettings {
                speculative_contacts: false,
                ..p
            },
            // The contacts condensed against the exact motor block (vendored patch 32).
            "condensed_motor_contacts" => PhysicsSettings {
                condensed_motor_contacts: true,
                ..p
            },
            // ODE's soft contact at SimSpark's robot-ground ERP / CFM (vendored patch 33).
            "ode_contacts" => PhysicsSettings {
                ode_contacts: Some(skillopt_sim::SIMSPARK_CONTACT_ERP_CFM),
                ..p
            },
            _ => {
                let (knob, v) = knob_term(term, |_| true, || bad_term(term))?;
                match knob {
                    "friction" => PhysicsSettings { friction: v, ..p },
                    "slip" => PhysicsSettings {
                        contact_slip_m_s_per_n: v,
                        // Slip converges only with friction solved in every iteration
                        // (with_simspark_slip's reason).
                        friction_every_iteration: p.friction_every_iteration || v > 0.0,
                        ..p
                    },
                    "armature" => PhysicsSettings {
                        joint_armature: v,
                        ..p
                    },
                    "contact_hz" => PhysicsSettings { contact_hz: v, ..p },
                    "damping_ratio" => PhysicsSettings {
                        contact_damping_ratio: v,
                        ..p
                    },
                    "joint_damping" => PhysicsSettings {
                        joint_damping: v,
                        ..p
                    },
                    "motor_gain" => PhysicsSettings { motor_gain: v, ..p },
                    "prediction" => PhysicsSettings {
                        prediction_distance_m: v,
                        ..p
                    },
                    "surface_layer" => PhysicsSettings {
                        contact_surface_layer_m: v,
                        ..p
                    },
                    "pgs" => PhysicsSettings {
                        pgs_iterations: v as usize,
                        ..p
                    },
                    _ => unreachable!("every KNOBS name has an arm"),
                }
            }
        };
    }
    Ok(p)
}

/// The T1's named terms (session 12): `T1Physics::contact_diag_approx` on, off. The optimizer's
/// `config::T1_PHYSICS_TERMS` lists the same (the driver's tests check they agree).
pub const T1_TERMS: [&str; 2] = [T1_DIAG_APPROX, T1_EXACT_DIAG];
const T1_DIAG_APPROX: &str = "diag_approx";
const T1_EXACT_DIAG: &str = "exact_diag";

/// The T1 world's settings of variant `text` (session 7): `default` and the knobs the T1's
/// contacts have, `friction` (the ground's), `slip` (`T1Physics::contact_slip_m_s_per_n`),
/// `contact_hz` and `damping_ratio`, applied left to right on `T1Physics::default()`, with
/// the ranges of the Nao's knobs, and (session 11) `substeps_N` (`T1Physics::substeps`, the
/// rapier steps per 20 ms cycle, 1..=16; the server's 4 by default), (session 12)
/// `diag_approx` / `exact_diag` (`T1Physics::contact_diag_approx` on / off: the pyramid's
/// regularisation from MuJoCo's `body_invweight0` or from the points' exact `A_n`); any other
/// term is an error naming it.
pub fn parse_t1_variant(text: &str) -> Result<T1Physics, String> {
    const T1_KNOBS: [&str; 4] = ["friction", "slip", "contact_hz", "damping_ratio"];
    let mut p = T1Physics::default();
    if text.trim().is_empty() {
        return Err("empty physics variant".into());
    }
    for term in text.split('+') {
        let term = term.trim();
        if term == "default" {
            p = T1Physics::default();
            continue;
        }
        let not_t1 = || {
            format!(
                "physics variant term `{term}`: the T1's world takes `default`, `diag_approx`, `exact_diag`, `substeps_N` (N in 1..=16) or KNOB_VALUE with KNOB one of {T1_KNOBS:?} (e.g. `slip_0.003`)"
            )
        };
        match term {
            T1_DIAG_APPROX => {
                p.contact_diag_approx = true;
                continue;
            }
            T1_EXACT_DIAG => {
                p.contact_diag_approx = false;
                continue;
            }
            _ => {}
        }
        if let Some(n) = term.strip_prefix("substeps_") {
            match n.parse::<usize>() {
                Ok(n) if (1..=16).contains(&n) => p.substeps = n,
                _ => return Err(not_t1()),
            }
            continue;
        }
        let (knob, v) = knob_term(term, |k| T1_KNOBS.contains(&k), not_t1)?;
        match knob {
            "friction" => p.ground_friction = v,
            "slip" => p.contact_slip_m_s_per_n = v,
            "contact_hz" => p.contact_hz = v,
            "damping_ratio" => p.contact_damping_ratio = v,
            _ => unreachable!("every T1_KNOBS name has an arm"),
        }
    }
    Ok(p)
}

/// A `KNOB_VALUE` term: the knob (one of [`KNOBS`] that `allowed` takes) and its value,
/// checked against the knob's range; `bad` says what is wrong with any other term.
fn knob_term(
    term: &str,
    allowed: impl Fn(&str) -> bool,
    bad: impl Fn() -> String,
) -> Result<(&str, f32), String> {
    let (knob, value) = term.rsplit_once('_').ok_or_else(&bad)?;
    let &(_, lo, hi, _) = KNOBS
        .iter()
        .find(|k| k.0 == knob && allowed(knob))
        .ok_or_else(&bad)?;
    let v: f64 = value.parse().map_err(|_| bad())?;
    if !(lo..=hi).contains(&v) {
        return Err(format!(
            "physics variant term `{term}`: {knob} must be in {lo}..={hi}, found {v}"
        ));
    }
    if INTEGER_KNOBS.contains(&knob) && v.fract() != 0.0 {
        return Err(format!(
            "physics variant term `{term}`: {knob} must be a whole number, found {v}"
        ));
    }
    Ok((knob, v as f32))
}

fn bad_term(term: &str) -> String {
    let knobs: Vec<&str> = KNOBS.iter().map(|k| k.0).collect();
    format!(
        "physics variant term `{term}`: expected one of {PRESETS:?} or KNOB_VALUE with KNOB one of {knobs:?} (e.g. `armature_0.003`)"
    )
}

/// The job's physics variants ([`EXT_PHYSICS`]; empty when absent), each checked to be a
/// variant of the Nao's ([`parse_variant`]) or of the T1's world ([`parse_t1_variant`]).
pub fn job_physics(job: &JobSpec) -> Result<Vec<String>, String> {
    let Some(v) = job.extension.get(EXT_PHYSICS) else {
        return Ok(Vec::new());
    };
    let list = v.as_array().ok_or_else(|| {
        format!("job extension `{EXT_PHYSICS}`: expected an array of strings, found {v}")
    })?;
    list.iter()
        .map(|s| {
            let s = s.as_str().ok_or_else(|| {
                format!("job extension `{EXT_PHYSICS}`: expected strings, found {s}")
            })?;
            if s == SERVER_VARIANT {
                return Ok(s.to_string());
            }
            // A variant of either robot's world (the executor parses it again for the job's
            // robot, and fails the trial on the other's terms).
            parse_variant(s)
                .map(|_| ())
                .or_else(|e| parse_t1_variant(s).map(|_| ()).map_err(|_| e))?;
            Ok(s.to_string())
        })
        .collect()
}

/// The variant experiment `experiment` plays: `variants[experiment mod n]` (None: the
/// default physics, when there are no variants).
pub fn variant_of_experiment(variants: &[String], experiment: u32) -> Option<&str> {
    if variants.is_empty() {
        None
    } else {
        Some(&variants[experiment as usize % variants.len()])
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn t1_variants_set_the_t1_contact_knobs_and_refuse_the_naos() {
        let p = super::parse_t1_variant("slip_0.003+friction_0.7").unwrap();
        assert_eq!(p.contact_slip_m_s_per_n, 0.003);
        assert_eq!(p.ground_friction, 0.7);
        assert_eq!(p.contact_hz, T1Physics::default().contact_hz);
        assert_eq!(
            super::parse_t1_variant("default").unwrap(),
            T1Physics::default()
        );
        let e = super::parse_t1_variant("armature_0.01").unwrap_err();
        assert!(e.contains("armature_0.01") && e.contains("slip"), "{e}");
        let e = super::parse_t1_variant("simspark_slip").unwrap_err();
        assert!(e.contains("T1"), "{e}");
        let e = super::parse_t1_variant("slip_5").unwrap_err();
        assert!(e.contains("0..=0.1"), "{e}");
        // Session 11: the rapier steps per cycle.
        let p = super::parse_t1_variant("substeps_8+friction_1.2").unwrap();
        assert_eq!((p.substeps, p.ground_friction), (8, 1.2));
        assert_eq!(T1Physics::default().substeps, 4);
        for bad in ["substeps_0", "substeps_17", "substeps_2.5"] {
            let e = super::parse_t1_variant(bad).unwrap_err();
            assert!(e.contains(bad) && e.contains("1..=16"), "{e}");
        }
        // Session 12: the pyramid's diagApprox, left to right.
        let p = super::parse_t1_variant("diag_approx+substeps_8").unwrap();
        assert!(p.contact_diag_approx && p.substeps == 8);
        let p = super::parse_t1_variant("diag_approx+exact_diag").unwrap();
        assert!(!p.contact_diag_approx);
        let e = super::parse_t1_variant("diag_approximate").unwrap_err();
        assert!(
            e.contains("diag_approximate") && e.contains("exact_diag"),
            "{e}"
        );
    }

    use super::*;

    #[test]
    fn the_pgs_knob_sets_the_solver_passes_and_takes_integers_only() {
        let p = parse_variant("pgs_128").unwrap();
        assert_eq!(p.pgs_iterations, 128);
        assert_eq!(PhysicsSettings::default().pgs_iterations, 32);
        // everything else is the default's
        assert_eq!(
            PhysicsSettings {
                pgs_iterations: 32,
                ..p
            },
            PhysicsSettings::default()
        );
        for bad in ["pgs_32.5", "pgs_0", "pgs_2000"] {
            let e = parse_variant(bad).unwrap_err();
            assert!(e.contains(bad), "{e}");
        }
    }

    #[test]
    fn presets_and_knobs_apply_left_to_right() {
        assert_eq!(
            parse_variant("default").unwrap(),
            PhysicsSettings::default()
        );
        assert_eq!(
            parse_variant("simspark_slip").unwrap(),
            PhysicsSettings::default().with_simspark_slip()
        );
        // Session 9's most SimSpark-like physics (docs/fidelity.md, "The drag"), on rapier's.
        let s = parse_variant("rapier+simspark_slip+simspark_drag+prediction_0.001").unwrap();
        assert_eq!(
            s,
            PhysicsSettings {
                prediction_distance_m: 0.001,
                ..PhysicsSettings::rapier()
                    .with_simspark_slip()
                    .with_simspark_drag()
            }
        );
        assert_eq!(
            (s.body_drag, s.root_damping, s.joint_damping),
            (0.01, 0.0, 0.0)
        );
        // Session 11's best variant spelled out on rapier's settings is the default since
        // session 12, and `simspark` on rapier's is the same.
        let best = "rapier+simspark_slip+simspark_drag+prediction_0.001+exact_motors\
                    +armature_0.0005+no_speculative_contacts";
        assert_eq!(parse_variant(best).unwrap(), PhysicsSettings::default());
        assert_eq!(
            parse_variant("rapier+simspark").unwrap(),
            PhysicsSettings::default()
        );
        let r = parse_variant("rapier").unwrap();
        assert!(!r.exact_motors && r.speculative_contacts && r.friction == 1.0);
        assert_ne!(r, PhysicsSettings::default());
        // Session 10's joint give, at SimSpark's world ERP.
        let g = parse_variant("rapier+simspark_slip+ode_joint_give").unwrap();
        assert_eq!(g.ode_joint_erp, 0.2);
        assert_eq!(
            g,
            PhysicsSettings::rapier()
                .with_simspark_slip()
                .with_ode_joint_give()
        );
        let x = parse_variant("rapier+simspark_slip+exact_motors+armature_0.0005").unwrap();
        assert!(x.exact_motors && !PhysicsSettings::rapier().exact_motors);
        assert_eq!((x.joint_armature, x.contact_slip_m_s_per_n), (0.0005, 5e-3));
        let p = parse_variant("simspark_slip+armature_0.003").unwrap();
        assert_eq!(p.joint_armature, 0.003);
        assert_eq!(p.contact_slip_m_s_per_n, 5e-3);
        assert!(p.friction.is_infinite());
        let q = parse_variant("friction_0.7+contact_hz_30+damping_ratio_2").unwrap();
        assert_eq!(
            (q.friction, q.contact_hz, q.contact_damping_ratio),
            (0.7, 30.0, 2.0)
        );
        // A later `default` resets what came before.
        assert_eq!(
            parse_variant("armature_0.01+default").unwrap(),
            PhysicsSettings::default()
        );
        assert!(
            parse_variant("slip_0.002")
                .unwrap()
                .friction_every_iteration
        );
    }

    #[test]
    fn bad_variants_say_what_was_expected() {
        for (text, needle) in [
            ("", "empty"),
            ("armature", "expected one of"),
            ("gravity_3", "expected one of"),
            ("armature_x", "expected one of"),
            ("armature_5", "armature must be in 0..=0.1, found 5"),
            ("friction_NaN", "friction must be in"),
            ("default+", "expected one of"),
        ] {
            let e = parse_variant(text).unwrap_err();
            assert!(e.contains(needle), "{text:?}: {e}");
        }
    }

    #[test]
    fn experiments_cycle_through_the_variants() {
        let v: Vec<String> = ["default", "simspark_slip", "armature_0.003"]
            .map(String::from)
            .into();
        let got: Vec<_> = (0..7)
            .map(|e| variant_of_experiment(&v, e).unwrap())
            .collect();
        assert_eq!(
            got,
            [
                "default",
                "simspark_slip",
                "armature_0.003",
                "default",
                "simspark_slip",
                "armature_0.003",
                "default"
            ]
        );
        assert_eq!(variant_of_experiment(&[], 3), None);
    }
}
