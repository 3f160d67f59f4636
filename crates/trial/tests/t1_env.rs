//! The T1 trial flow written once over `skillopt_sim::T1Env` (`trial::t1::run_t1_trial`,
//! also what `skillopt run --protocol rcssservermj` plays on the server): on skillopt's
//! `T1World` it is the runner's trial bit for bit; on a world that fails it stops with the
//! world's error (not a failed report); it beams once per trial with the seed's offsets and
//! steps the phases' cycle counts.

use skillopt_sim::{MotorCommand, SimError, T1Config, T1Env, T1Perception, T1World};
use skillopt_skills::Behavior;
use skillopt_trial::t1::{T1Fixtures, T1Noise, T1TrialError, run_t1_trial};
use skillopt_trial::{Phase, Scenario, T1TrialRunner, TrialInput};

fn repo_behavior(path: &str) -> Behavior {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    Behavior::load(&root.join(path)).unwrap_or_else(|e| panic!("{path}: {e}"))
}

#[test]
fn on_the_t1_world_the_flow_is_the_runners_trial_bit_for_bit() {
    let fixtures = T1Fixtures::builtin().unwrap();
    let stand = repo_behavior("behaviors/t1/stand.xml");
    let getup = repo_behavior("behaviors/t1/getup_back.xml");
    let mut runner = T1TrialRunner::new(true).unwrap();
    let mut world = T1World::new(&T1Config::default()).unwrap();
    for (b, s, seed) in [
        (&stand, Scenario::Stand, 7),
        (&getup, Scenario::GetUpBack, 8),
    ] {
        let input = TrialInput::new(b, s, seed);
        let mut phases = Vec::new();
        let flow = run_t1_trial(
            &mut world,
            &input,
            &fixtures,
            Some(T1Noise::default()),
            &mut |v| phases.push(v.phase),
        )
        .unwrap();
        assert_eq!(flow, runner.run(&input), "{s} seed {seed}");
        assert_eq!(phases[0], Phase::Start);
        assert_eq!(*phases.last().unwrap(), Phase::WaitAfter);
        assert!(phases.contains(&Phase::Skill));
    }
}

/// A world that counts its calls and lies still at the beam, or fails at a given cycle.
struct Probe {
    perception: T1Perception,
    beams: Vec<(f64, f64, f64)>,
    steps: usize,
    fail_at: Option<usize>,
}

impl Probe {
    fn new(fail_at: Option<usize>) -> Probe {
        Probe {
            perception: T1Perception::new(23),
            beams: Vec::new(),
            steps: 0,
            fail_at,
        }
    }
}

impl T1Env for Probe {
    type Error = SimError;
    fn reset_beam(&mut self, x_m: f64, y_m: f64, yaw_deg: f64) -> Result<(), SimError> {
        self.beams.push((x_m, y_m, yaw_deg));
        self.perception = T1Perception::new(23);
        self.perception.torso_pos_m = [x_m, y_m, 0.6735];
        Ok(())
    }
    fn step_cycle(&mut self, commands: &[MotorCommand]) -> Result<&T1Perception, SimError> {
        assert_eq!(commands.len(), 23);
        self.steps += 1;
        if Some(self.steps) == self.fail_at {
            return Err(SimError::Diverged {
                time_s: self.perception.time_s,
                what: "the probe's failure".into(),
            });
        }
        self.perception.time_s = self.steps as f64 * 0.02;
        Ok(&self.perception)
    }
    fn perception(&self) -> &T1Perception {
        &self.perception
    }
}

#[test]
fn the_flow_beams_with_the_seeds_offsets_and_steps_each_phase() {
    let fixtures = T1Fixtures::builtin().unwrap();
    let stand = repo_behavior("behaviors/t1/stand.xml");
    let mut beams = Vec::new();
    for seed in [1, 2] {
        let mut w = Probe::new(None);
        let input = TrialInput::new(&stand, Scenario::Stand, seed);
        let r = run_t1_trial(
            &mut w,
            &input,
            &fixtures,
            Some(T1Noise::default()),
            &mut |_| {},
        )
        .unwrap();
        assert_eq!(w.beams.len(), 1);
        let (x, y, yaw) = w.beams[0];
        assert!(x.abs() <= 0.05 && y.abs() <= 0.05 && yaw.abs() <= 10.0);
        // Still from the start (gyro 0): the settle ends after `still_cycles`; the stand
        // (1 s plus up to 0.3 s), the skill and 2 s of waiting are stepped.
        let spec = Scenario::Stand.spec();
        let skill_cycles = (r.data.time_s / 0.02).round() as usize;
        let wait = (spec.wait_after_s / 0.02).round() as usize;
        let prep = w.steps - skill_cycles - wait;
        assert!((50..=65 + spec.still_cycles).contains(&prep), "{prep}");
        assert!(r.settled);
        beams.push(w.beams[0]);
    }
    assert_ne!(beams[0], beams[1], "different seeds, different beams");
    // Without noise: the beam at the origin.
    let mut w = Probe::new(None);
    run_t1_trial(
        &mut w,
        &TrialInput::new(&stand, Scenario::Stand, 1),
        &fixtures,
        None,
        &mut |_| {},
    )
    .unwrap();
    assert_eq!(w.beams, vec![(0.0, 0.0, 0.0)]);
}

#[test]
fn a_failing_world_stops_the_flow_with_its_error_and_a_bad_skill_with_the_trials() {
    let fixtures = T1Fixtures::builtin().unwrap();
    let stand = repo_behavior("behaviors/t1/stand.xml");
    let mut w = Probe::new(Some(30));
    let e = run_t1_trial(
        &mut w,
        &TrialInput::new(&stand, Scenario::GetUpBack, 1),
        &fixtures,
        None,
        &mut |_| {},
    )
    .unwrap_err();
    assert!(
        matches!(&e, T1TrialError::World(SimError::Diverged { what, .. }) if what.contains("probe")),
        "{e:?}"
    );
    assert_eq!(w.steps, 30, "nothing stepped after the failure");
    // A Nao file is the trial's error, before anything is beamed.
    let nao = repo_behavior("behaviors/thesis/original/GetUpBack.xml");
    let mut w = Probe::new(None);
    let e = run_t1_trial(
        &mut w,
        &TrialInput::new(&nao, Scenario::GetUpBack, 1),
        &fixtures,
        None,
        &mut |_| {},
    )
    .unwrap_err();
    assert!(
        matches!(e, T1TrialError::Trial(_)) && e.to_string().contains("T1"),
        "{e}"
    );
    assert!(w.beams.is_empty());
}
