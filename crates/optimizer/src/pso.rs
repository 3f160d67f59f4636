//! Particle swarm optimization (thesis 4.6, eq. 4.3-4.4; the thesis's suggested future work),
//! in the usual inertia-weight form: eq. 4.3 with the previous velocity scaled by `inertia`
//! (`inertia = 1`, `c1 = c2 = 2` is the thesis's literal form, which needs `v_max` to stay
//! bounded), random factors drawn per coordinate:
//!
//! `V_j(i) = w V_j(i-1) + c1 r1 (Pbest_j - P_j(i-1)) + c2 r2 (Gbest - P_j(i-1))`   (4.3)
//! `P_j(i) = P_j(i-1) + V_j(i)`                                                    (4.4)
//!
//! Defaults are Clerc's constriction values (w = 0.7298, c1 = c2 = 1.49618). Particle 0 starts
//! at x0, the others uniformly within x0 +- spread (spread = `sigma0`, else half the change
//! width); velocities are clamped to `v_max_factor * spread` per coordinate; a particle that
//! leaves the bounds is put back on them with that velocity component zeroed.

use rand::RngExt;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

use crate::algorithm::{Algorithm, AlgorithmState, RunParams, check_tell, new_rng, sanitize};
use crate::neighbour::uniform;
use crate::space::SearchSpace;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PsoParams {
    /// Particles; None = 10 + floor(2 sqrt(n)) (SPSO 2011).
    #[serde(default)]
    pub swarm_size: Option<usize>,
    #[serde(default = "default_inertia")]
    pub inertia: f64,
    /// Cognitive learning rate c1.
    #[serde(default = "default_c")]
    pub c1: f64,
    /// Social learning rate c2.
    #[serde(default = "default_c")]
    pub c2: f64,
    /// Velocity limit per coordinate, in units of the initial spread.
    #[serde(default = "default_vmax")]
    pub v_max_factor: f64,
}

fn default_inertia() -> f64 {
    0.7298
}
fn default_c() -> f64 {
    1.49618
}
fn default_vmax() -> f64 {
    2.0
}

impl Default for PsoParams {
    fn default() -> Self {
        Self {
            swarm_size: None,
            inertia: default_inertia(),
            c1: default_c(),
            c2: default_c(),
            v_max_factor: default_vmax(),
        }
    }
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ParticleSwarm {
    pub params: PsoParams,
    space: SearchSpace,
    run: RunParams,
    rng: ChaCha8Rng,
    position: Vec<Vec<f64>>,
    velocity: Vec<Vec<f64>>,
    personal_best: Vec<Vec<f64>>,
    personal_score: Vec<Option<f64>>,
    global: Option<(Vec<f64>, f64)>,
    v_max: Vec<f64>,
    outstanding: bool,
    generation: u64,
    evaluations: u64,
}

impl ParticleSwarm {
    pub fn new(params: PsoParams, space: SearchSpace, x0: Vec<f64>, run: RunParams) -> Self {
        let n = space.dim();
        let mut rng = new_rng(run.seed);
        let size = params
            .swarm_size
            .unwrap_or(10 + (2.0 * (n as f64).sqrt()) as usize)
            .max(1);
        let spread: Vec<f64> = (0..n)
            .map(|i| run.sigma0.unwrap_or(space.change_width(i) / 4.0))
            .collect();
        let mut position = vec![x0.clone()];
        for _ in 1..size {
            let mut p: Vec<f64> = (0..n)
                .map(|i| uniform(&mut rng, x0[i] - spread[i], x0[i] + spread[i]))
                .collect();
            space.clamp(&mut p);
            position.push(p);
        }
        // SPSO 2007: v = (U(box around x0) - p) / 2.
        let velocity = position
            .iter()
            .map(|p| {
                (0..n)
                    .map(|i| (uniform(&mut rng, x0[i] - spread[i], x0[i] + spread[i]) - p[i]) / 2.0)
                    .collect()
            })
            .collect();
        let v_max = spread.iter().map(|s| s * params.v_max_factor).collect();
        Self {
            params,
            personal_best: position.clone(),
            personal_score: vec![None; size],
            position,
            velocity,
            space,
            run,
            rng,
            global: None,
            v_max,
            outstanding: false,
            generation: 0,
            evaluations: 0,
        }
    }
}

impl Algorithm for ParticleSwarm {
    fn name(&self) -> &'static str {
        "pso"
    }

    fn ask(&mut self, _n: usize) -> Vec<Vec<f64>> {
        self.outstanding = true;
        self.position.clone()
    }

    // Index loops: position, velocity and bests are indexed together.
    #[allow(clippy::needless_range_loop)]
    fn tell(&mut self, scores: &[f64]) {
        check_tell(
            "pso",
            if self.outstanding {
                self.position.len()
            } else {
                0
            },
            scores.len(),
        );
        self.outstanding = false;
        for (j, s) in scores.iter().enumerate() {
            let s = sanitize(*s);
            if self.personal_score[j].is_none_or(|b| s < b) {
                self.personal_score[j] = Some(s);
                self.personal_best[j] = self.position[j].clone();
            }
            if self.global.as_ref().is_none_or(|(_, g)| s < *g) {
                self.global = Some((self.position[j].clone(), s));
            }
        }
        let g = self.global.as_ref().expect("scored").0.clone();
        let p = &self.params;
        for j in 0..self.position.len() {
            for i in 0..self.space.dim() {
                let r1 = self.rng.random::<f64>();
                let r2 = self.rng.random::<f64>();
                let x = self.position[j][i];
                let mut v = p.inertia * self.velocity[j][i]
                    + p.c1 * r1 * (self.personal_best[j][i] - x)
                    + p.c2 * r2 * (g[i] - x);
                v = v.clamp(-self.v_max[i], self.v_max[i]);
                let mut nx = x + v;
                if nx < self.space.lower[i] || nx > self.space.upper[i] {
                    nx = nx.clamp(self.space.lower[i], self.space.upper[i]);
                    v = 0.0;
                }
                self.position[j][i] = nx;
                self.velocity[j][i] = v;
            }
        }
        self.evaluations += scores.len() as u64;
        self.generation += 1;
    }

    fn best(&self) -> Option<(&[f64], f64)> {
        self.global.as_ref().map(|(x, s)| (x.as_slice(), *s))
    }

    fn should_stop(&self) -> bool {
        self.run.n_max.is_some_and(|n| self.generation >= n)
    }

    fn evaluations(&self) -> u64 {
        self.evaluations
    }

    fn iteration(&self) -> u64 {
        self.generation
    }

    fn save(&self) -> AlgorithmState {
        AlgorithmState::Pso(self.clone())
    }
}
