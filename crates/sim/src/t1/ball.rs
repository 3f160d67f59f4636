//! RCSSServerMJ's soccer ball in the T1 world ([`T1World::add_ball`]).
//!
//! Facts from rcsssmj 0.2.1's `resources/environments/soccer/world.xml` (read, not copied): a
//! free sphere of radius 0.11 m and 0.41 kg (MuJoCo's solid-sphere inertia), friction 0.4
//! sliding, 0.01 torsional and 0.01 m rolling (`condim 6`, `priority 1`: the ball's values win
//! in every contact), contact `solref -5000 -20` (5000 N/m, 20 N s/m: a bouncy contact), the
//! world's air (`density 1.2`) through MuJoCo's inertia-box drag. Measured on that model with
//! MuJoCo 3.5.0 (`mujoco.MjModel.from_xml_path(world.xml)`, 5 ms steps): dropped from 1 m the
//! centre bounces back to 0.478 m; rolled at 2 m/s it stops after 2.06 m (about 3 s).
//!
//! Here: a rapier ball with that radius and mass; friction 0.4 against the ground (rapier
//! combines coefficients, MuJoCo takes the ball's: the geometric mean with the ball's
//! `0.4^2 / ground_friction` gives 0.4 against the ground and against robot parts of the same
//! friction as the ground); restitution [`T1_BALL_RESTITUTION`] for the bounce; the rolling and
//! torsional friction as a dry torque against the ball's spin, `0.72 x 0.01 m x` the normal
//! force of its ground contact (the share calibrated on MuJoCo's stop distance), applied at each
//! 5 ms step; the air's quadratic drag on the centre.

use super::*;

/// Radius, m (`size="0.11"`).
pub const T1_BALL_RADIUS_M: f64 = 0.11;
/// Mass, kg (`mass="0.41"`).
pub const T1_BALL_MASS_KG: f64 = 0.41;
/// Sliding friction (`friction="0.4 0.01 0.01"`, first).
pub const T1_BALL_FRICTION: f64 = 0.4;
/// Rolling and torsional friction, m (`friction`, second and third).
pub const T1_BALL_ROLLING_FRICTION_M: f64 = 0.01;
/// Restitution: MuJoCo's drop from 1 m returns to 0.478 m (the centre; 0.368 of the 0.89 m
/// fall, a coefficient of 0.64); with rapier's soft contact 0.64 bounces back to about the same
/// height (test `ball_bounces_and_rolls_as_rcsssmjs`).
pub const T1_BALL_RESTITUTION: f64 = 0.64;
/// The rolling friction torque as a share of `0.01 m x N`: MuJoCo's soft rolling constraint
/// resists less than its nominal coefficient (measured: 2.06 m from 2 m/s, where the full
/// `0.01 N` torque stops the ball after 1.57 m here); calibrated on that stop distance.
const ROLLING_SHARE: f64 = 0.72;
/// Air density, kg/m^3 (`<option density="1.2">`).
const AIR_DENSITY: f64 = 1.2;

/// The ball's full state: centre (m), orientation (w x y z), velocity (m/s), spin (rad/s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct T1BallState {
    pub pos_m: [f64; 3],
    pub quat_wxyz: [f64; 4],
    pub vel_m_s: [f64; 3],
    pub spin_rad_s: [f64; 3],
}

#[derive(Debug, Clone, Copy)]
pub(super) struct Ball {
    body: RigidBodyHandle,
    collider: ColliderHandle,
    /// Centre and orientation at the start of the cycle's last step (when the perception is
    /// taken).
    sensed_pos_m: [f64; 3],
    sensed_quat_wxyz: [f64; 4],
}

fn insert(phys: &mut Physics, ground_friction: f32) -> (RigidBodyHandle, ColliderHandle) {
    let r = T1_BALL_RADIUS_M;
    let body = phys.bodies.insert(
        RigidBodyBuilder::dynamic()
            .translation(Vector::new(0.0, 0.0, r as f32))
            .can_sleep(false),
    );
    let f = (T1_BALL_FRICTION * T1_BALL_FRICTION / ground_friction.max(1e-3) as f64) as f32;
    let col = ColliderBuilder::ball(r as f32)
        .mass(T1_BALL_MASS_KG as f32)
        .friction(f)
        .friction_combine_rule(CoefficientCombineRule::GeometricMean)
        .restitution(T1_BALL_RESTITUTION as f32)
        .restitution_combine_rule(CoefficientCombineRule::Max);
    let collider = phys
        .colliders
        .insert_with_parent(col, body, &mut phys.bodies);
    (body, collider)
}

impl Ball {
    pub(super) fn collider_handle(&self) -> ColliderHandle {
        self.collider
    }

    pub(super) fn reset_sensed(&mut self) {
        self.sensed_pos_m = [0.0, 0.0, T1_BALL_RADIUS_M];
        self.sensed_quat_wxyz = [1.0, 0.0, 0.0, 0.0];
    }
}

impl T1World {
    /// Adds the ball at the centre spot, at rest (also to the state [`T1World::reset`] returns
    /// to). A second call does nothing.
    pub fn add_ball(&mut self) {
        if self.ball.is_some() {
            return;
        }
        let gf = self.cfg.physics.ground_friction;
        let fresh = insert(&mut self.fresh, gf);
        let now = insert(&mut self.phys, gf);
        // Both sets had the same insertions and no removals, so the arenas hand out the same
        // handles; if not, the live one is the one used (reset then rebuilds it below).
        debug_assert_eq!(fresh, now);
        self.ball = Some(Ball {
            body: now.0,
            collider: now.1,
            sensed_pos_m: [0.0, 0.0, T1_BALL_RADIUS_M],
            sensed_quat_wxyz: [1.0, 0.0, 0.0, 0.0],
        });
    }

    pub fn has_ball(&self) -> bool {
        self.ball.is_some()
    }

    /// The ball now (ground truth), if the world has one.
    pub fn ball(&self) -> Option<T1BallState> {
        let b = self.ball?;
        let rb = &self.phys.bodies[b.body];
        let q = rb.rotation();
        Some(T1BallState {
            pos_m: to_f64(rb.translation()),
            quat_wxyz: [q.w as f64, q.x as f64, q.y as f64, q.z as f64],
            vel_m_s: to_f64(rb.linvel()),
            spin_rad_s: to_f64(rb.angvel()),
        })
    }

    /// The ball's centre at the start of the cycle's last step, as the server's vision and
    /// monitor see it (MuJoCo's `site_xpos` / `xpos` after `mj_step`).
    pub fn ball_sensed_pos_m(&self) -> Option<[f64; 3]> {
        self.ball.map(|b| b.sensed_pos_m)
    }

    /// The ball's orientation at that instant (w x y z).
    pub fn ball_sensed_quat_wxyz(&self) -> Option<[f64; 4]> {
        self.ball.map(|b| b.sensed_quat_wxyz)
    }

    /// Puts the ball in `s` (rcsssmj's `place_at`); nothing if the world has no ball or a
    /// number is not finite.
    pub fn set_ball(&mut self, s: &T1BallState) {
        let Some(b) = self.ball.as_mut() else { return };
        let all = s
            .pos_m
            .iter()
            .chain(&s.quat_wxyz)
            .chain(&s.vel_m_s)
            .chain(&s.spin_rad_s);
        if !all.clone().all(|v| v.is_finite()) {
            return;
        }
        let q = unit_quat(s.quat_wxyz).unwrap_or([1.0, 0.0, 0.0, 0.0]);
        let rb = &mut self.phys.bodies[b.body];
        rb.set_position(Pose::from_parts(v3(s.pos_m), rot(q)), true);
        rb.set_linvel(v3(s.vel_m_s), true);
        rb.set_angvel(v3(s.spin_rad_s), true);
        rb.reset_forces(true);
        rb.reset_torques(true);
        b.sensed_pos_m = s.pos_m;
        b.sensed_quat_wxyz = q;
    }

    /// The monitor's `(ball (pos x y z) [(vel vx vy vz)])`: there, identity orientation, that
    /// velocity (or none), no spin.
    pub fn place_ball(&mut self, pos_m: [f64; 3], vel_m_s: [f64; 3]) {
        self.set_ball(&T1BallState {
            pos_m,
            quat_wxyz: [1.0, 0.0, 0.0, 0.0],
            vel_m_s,
            spin_rad_s: [0.0; 3],
        });
    }

    /// Before each 5 ms step: the rolling/torsional friction torque and the air's drag on the
    /// ball; at the last step of the cycle the sensed position.
    pub(super) fn ball_substep(&mut self, last: bool) {
        let Some(b) = self.ball.as_mut() else { return };
        let dt = self.params.dt as f64;
        // Normal force of the ground contact in the previous step (the ground is the only
        // fixed body).
        let mut impulse = 0.0f64;
        for pair in self.phys.narrow_phase.contact_pairs_with(b.collider) {
            let other = if pair.collider1 == b.collider {
                pair.collider2
            } else {
                pair.collider1
            };
            let fixed = self.phys.colliders[other]
                .parent()
                .is_some_and(|h| self.phys.bodies[h].is_fixed());
            if fixed {
                impulse += pair.total_impulse().length() as f64;
            }
        }
        let normal_n = impulse / dt.max(1e-9);
        let rb = &mut self.phys.bodies[b.body];
        if last {
            b.sensed_pos_m = to_f64(rb.translation());
            let q = rb.rotation();
            b.sensed_quat_wxyz = [q.w as f64, q.x as f64, q.y as f64, q.z as f64];
        }
        rb.reset_forces(false);
        rb.reset_torques(false);
        let w = to_f64(rb.angvel());
        let wn = (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt();
        if normal_n > 0.0 && wn > 1e-9 {
            // Dry friction: at most mu N, never more than stops the spin in this step.
            let inertia = 0.4 * T1_BALL_MASS_KG * T1_BALL_RADIUS_M * T1_BALL_RADIUS_M;
            let t = (ROLLING_SHARE * T1_BALL_ROLLING_FRICTION_M * normal_n).min(inertia * wn / dt);
            rb.add_torque(v3([-w[0] / wn * t, -w[1] / wn * t, -w[2] / wn * t]), false);
        }
        // MuJoCo's inertia-box drag: per axis 2 rho r_j r_k |v_i| v_i with the half-sizes r of
        // the box of the ball's inertia (all sqrt(6 I / m) / 2).
        let half = (6.0 * 0.4 * T1_BALL_RADIUS_M * T1_BALL_RADIUS_M).sqrt() / 2.0;
        let c = 2.0 * AIR_DENSITY * half * half;
        let v = to_f64(rb.linvel());
        rb.add_force(
            v3([
                -c * v[0].abs() * v[0],
                -c * v[1].abs() * v[1],
                -c * v[2].abs() * v[2],
            ]),
            false,
        );
    }
}
