//! CMA-ES, written after Hansen's tutorial ("The CMA Evolution Strategy: A Tutorial",
//! arXiv:1604.00772, table 1 and eq. 40-53) with pycma's defaults, implemented by hand so that it
//! is an ask/tell state machine with serde state (the `cmaes` crate is neither, and pins another
//! nalgebra).
//!
//! * population `lambda = 4 + floor(3 ln n)`, `mu = lambda / 2`, log-linear weights
//!   `w'_i = ln((lambda + 1) / 2) - ln i` for all `lambda` samples: the positive ones sum to 1,
//!   the negative ones (active CMA, pycma's default) are scaled as in eq. 53;
//! * `c_sigma = (mu_eff + 2) / (n + mu_eff + 5)`, `d_sigma = 1 + 2 max(0, sqrt((mu_eff - 1) / (n + 1)) - 1) + c_sigma`,
//!   `c_c = (4 + mu_eff / n) / (n + 4 + 2 mu_eff / n)`, `c_1 = 2 / ((n + 1.3)^2 + mu_eff)`,
//!   `c_mu = min(1 - c_1, 2 (1/4 + mu_eff + 1/mu_eff - 2) / ((n + 2)^2 + mu_eff))`;
//! * the eigendecomposition of C (nalgebra `SymmetricEigen`) is refreshed every
//!   `max(1, floor(1 / (10 n (c_1 + c_mu))))` generations;
//! * termination of one run as pycma: `tolfun` (range of this generation's and the recent best
//!   values), `tolx`, condition number of C > 1e14, no effect of an axis or a coordinate on the
//!   mean, stagnation; a flat fitness increases sigma instead;
//! * IPOP restarts: a terminated run restarts from x0 with sigma0 and `incpopsize` times the
//!   population, up to `restarts` times;
//! * bounds by repair (Hansen 2011, "Injecting external solutions"): a sample outside the box
//!   is clamped into it, and the update uses the repaired step, shortened to Mahalanobis length
//!   `sqrt(n) + 2n / (n + 2)` when longer;
//! * per-variable scaling (pycma's `CMA_stds`): the strategy works on `x_i / scale_i` with
//!   `scale_i` = variable i's change width over the mean change width, so a skill's slot
//!   durations (width 0.8 s) and joint angles (width 10 deg) start with steps in proportion
//!   to their change ranges instead of one sigma in mixed units. With equal widths (the test
//!   functions) every scale is exactly 1 and nothing changes. `sigma0` stays in the units of
//!   a variable of mean width.

use nalgebra::{DMatrix, DVector, SymmetricEigen};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use serde::{Deserialize, Serialize};

use crate::algorithm::{Algorithm, AlgorithmState, RunParams, check_tell, new_rng, sanitize};
use crate::space::SearchSpace;

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CmaesParams {
    /// Population of the first run; None = 4 + floor(3 ln n).
    #[serde(default)]
    pub popsize: Option<usize>,
    /// IPOP restarts after the first run.
    #[serde(default = "default_restarts")]
    pub restarts: u32,
    /// Population factor per restart.
    #[serde(default = "default_incpopsize")]
    pub incpopsize: f64,
    /// Negative weights (active CMA), pycma's default.
    #[serde(default = "default_true")]
    pub active: bool,
    #[serde(default = "default_tolfun")]
    pub tolfun: f64,
    #[serde(default = "default_tolx")]
    pub tolx: f64,
}

fn default_restarts() -> u32 {
    9
}
fn default_incpopsize() -> f64 {
    2.0
}
fn default_true() -> bool {
    true
}
fn default_tolfun() -> f64 {
    1e-11
}
fn default_tolx() -> f64 {
    1e-11
}

impl Default for CmaesParams {
    fn default() -> Self {
        Self {
            popsize: None,
            restarts: default_restarts(),
            incpopsize: default_incpopsize(),
            active: true,
            tolfun: default_tolfun(),
            tolx: default_tolx(),
        }
    }
}

/// The default population for `n` variables: 4 + floor(3 ln n).
pub fn default_popsize(n: usize) -> usize {
    4 + (3.0 * (n.max(1) as f64).ln()).floor() as usize
}

/// Why a run ended (and a restart began).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Termination {
    TolFun,
    TolX,
    ConditionCov,
    NoEffectAxis,
    NoEffectCoord,
    Stagnation,
}

/// One CMA-ES run (between restarts).
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Strategy {
    pub lambda: usize,
    pub mu: usize,
    pub weights: Vec<f64>,
    pub mueff: f64,
    pub cc: f64,
    pub cs: f64,
    pub c1: f64,
    pub cmu: f64,
    pub damps: f64,
    pub chi_n: f64,
    pub mean: Vec<f64>,
    pub sigma: f64,
    pub pc: Vec<f64>,
    pub ps: Vec<f64>,
    /// Covariance matrix, column-major n x n.
    pub c: Vec<f64>,
    /// Eigenvectors of C (columns), column-major.
    pub b: Vec<f64>,
    /// Square roots of C's eigenvalues.
    pub d: Vec<f64>,
    pub eigen_generation: u64,
    pub eigen_interval: u64,
    pub generation: u64,
    /// Best and median value of recent generations (oldest first, bounded).
    pub best_history: Vec<f64>,
    pub median_history: Vec<f64>,
}

const HISTORY: usize = 4000;

impl Strategy {
    fn new(mean: Vec<f64>, sigma: f64, lambda: usize, active: bool) -> Self {
        let n = mean.len();
        let nf = n as f64;
        let lambda = lambda.max(2);
        let mu = lambda / 2;
        let raw: Vec<f64> = (1..=lambda)
            .map(|i| ((lambda as f64 + 1.0) / 2.0).ln() - (i as f64).ln())
            .collect();
        let pos_sum: f64 = raw[..mu].iter().sum();
        let pos_sq: f64 = raw[..mu].iter().map(|w| w * w).sum();
        let mueff = pos_sum * pos_sum / pos_sq;
        let neg: Vec<f64> = raw[mu..].iter().copied().filter(|w| *w < 0.0).collect();
        let neg_sum: f64 = neg.iter().map(|w| w.abs()).sum();
        let neg_sq: f64 = neg.iter().map(|w| w * w).sum();
        let mueff_neg = if neg_sq > 0.0 {
            neg_sum * neg_sum / neg_sq
        } else {
            0.0
        };

        let alpha_cov = 2.0;
        let cc = (4.0 + mueff / nf) / (nf + 4.0 + 2.0 * mueff / nf);
        let cs = (mueff + 2.0) / (nf + mueff + 5.0);
        let c1 = alpha_cov / ((nf + 1.3).powi(2) + mueff);
        let cmu = (1.0 - c1).min(
            alpha_cov * (0.25 + mueff + 1.0 / mueff - 2.0)
                / ((nf + 2.0).powi(2) + alpha_cov * mueff / 2.0),
        );
        let damps = 1.0 + 2.0 * (((mueff - 1.0) / (nf + 1.0)).sqrt() - 1.0).max(0.0) + cs;

        let alpha_mu_neg = 1.0 + c1 / cmu;
        let alpha_mueff_neg = 1.0 + 2.0 * mueff_neg / (mueff + 2.0);
        let alpha_posdef_neg = (1.0 - c1 - cmu) / (nf * cmu);
        let neg_scale = alpha_mu_neg.min(alpha_mueff_neg).min(alpha_posdef_neg);
        let weights = raw
            .iter()
            .enumerate()
            .map(|(i, w)| {
                if i < mu {
                    w / pos_sum
                } else if active && *w < 0.0 && neg_sum > 0.0 {
                    neg_scale * w / neg_sum
                } else {
                    0.0
                }
            })
            .collect();
        let chi_n = nf.sqrt() * (1.0 - 1.0 / (4.0 * nf) + 1.0 / (21.0 * nf * nf));
        let eigen_interval = ((1.0 / (10.0 * nf * (c1 + cmu))).floor() as u64).max(1);
        let mut eye = vec![0.0; n * n];
        for i in 0..n {
            eye[i * n + i] = 1.0;
        }
        Self {
            lambda,
            mu,
            weights,
            mueff,
            cc,
            cs,
            c1,
            cmu,
            damps,
            chi_n,
            mean,
            sigma,
            pc: vec![0.0; n],
            ps: vec![0.0; n],
            c: eye.clone(),
            b: eye,
            d: vec![1.0; n],
            eigen_generation: 0,
            eigen_interval,
            generation: 0,
            best_history: Vec::new(),
            median_history: Vec::new(),
        }
    }

    fn n(&self) -> usize {
        self.mean.len()
    }

    fn b_matrix(&self) -> DMatrix<f64> {
        DMatrix::from_column_slice(self.n(), self.n(), &self.b)
    }

    /// `C^{-1/2} y = B D^{-1} B^T y`.
    fn inv_sqrt_c(&self, b: &DMatrix<f64>, y: &[f64]) -> DVector<f64> {
        let y = DVector::from_column_slice(y);
        let mut t = b.transpose() * y;
        for (i, v) in t.iter_mut().enumerate() {
            *v /= self.d[i];
        }
        b * t
    }

    fn update_eigen(&mut self) {
        let n = self.n();
        let mut c = DMatrix::from_column_slice(n, n, &self.c);
        // Keep C exactly symmetric (rounding in the rank updates drifts it apart).
        for i in 0..n {
            for j in 0..i {
                let v = 0.5 * (c[(i, j)] + c[(j, i)]);
                c[(i, j)] = v;
                c[(j, i)] = v;
            }
        }
        self.c = c.as_slice().to_vec();
        let eig = SymmetricEigen::new(c);
        self.d = eig
            .eigenvalues
            .iter()
            .map(|e| e.max(1e-300).sqrt())
            .collect();
        self.b = eig.eigenvectors.as_slice().to_vec();
        self.eigen_generation = self.generation;
    }

    fn condition(&self) -> f64 {
        let max = self.d.iter().cloned().fold(f64::MIN, f64::max);
        let min = self.d.iter().cloned().fold(f64::MAX, f64::min);
        (max / min).powi(2)
    }

    /// One generation's update from the steps `ys` sorted best first.
    // Index loops: they follow the paper's equations term by term.
    #[allow(clippy::needless_range_loop)]
    fn update(&mut self, ys_sorted: &[Vec<f64>]) {
        let n = self.n();
        let b = self.b_matrix();
        let mut yw = vec![0.0; n];
        for (k, y) in ys_sorted.iter().take(self.mu).enumerate() {
            for i in 0..n {
                yw[i] += self.weights[k] * y[i];
            }
        }
        for i in 0..n {
            self.mean[i] += self.sigma * yw[i];
        }
        let z = self.inv_sqrt_c(&b, &yw);
        let a = (self.cs * (2.0 - self.cs) * self.mueff).sqrt();
        for i in 0..n {
            self.ps[i] = (1.0 - self.cs) * self.ps[i] + a * z[i];
        }
        self.generation += 1;
        let ps_norm = self.ps.iter().map(|v| v * v).sum::<f64>().sqrt();
        let hsig = ps_norm
            / (1.0 - (1.0 - self.cs).powf(2.0 * self.generation as f64)).sqrt()
            / self.chi_n
            < 1.4 + 2.0 / (n as f64 + 1.0);
        let ac = (self.cc * (2.0 - self.cc) * self.mueff).sqrt();
        for i in 0..n {
            self.pc[i] = (1.0 - self.cc) * self.pc[i] + if hsig { ac * yw[i] } else { 0.0 };
        }
        // Weights of the rank-mu update; negative ones rescaled by n / |C^{-1/2} y|^2 (eq. 46).
        let wsum: f64 = self.weights.iter().sum();
        let delta_h = if hsig { 0.0 } else { self.cc * (2.0 - self.cc) };
        let decay = 1.0 + self.c1 * delta_h - self.c1 - self.cmu * wsum;
        let mut c = DMatrix::from_column_slice(n, n, &self.c) * decay;
        let pc = DVector::from_column_slice(&self.pc);
        c += (&pc * pc.transpose()) * self.c1;
        for (k, y) in ys_sorted.iter().enumerate() {
            let mut w = self.weights[k];
            if w == 0.0 {
                continue;
            }
            if w < 0.0 {
                let m2 = self.inv_sqrt_c(&b, y).norm_squared();
                w *= n as f64 / m2.max(1e-300);
            }
            let yv = DVector::from_column_slice(y);
            c += (&yv * yv.transpose()) * (self.cmu * w);
        }
        self.c = c.as_slice().to_vec();
        self.sigma *= ((self.cs / self.damps) * (ps_norm / self.chi_n - 1.0))
            .min(1.0)
            .exp();
        if self.generation - self.eigen_generation >= self.eigen_interval {
            self.update_eigen();
        }
    }

    fn termination(&self, params: &CmaesParams, sorted_f: &[f64]) -> Option<Termination> {
        let n = self.n();
        let nf = n as f64;
        let lambda = self.lambda as f64;
        let g = self.generation as usize;
        let hist_len = 10 + (30.0 * nf / lambda).ceil() as usize;
        if g >= hist_len {
            let recent = &self.best_history[self.best_history.len().saturating_sub(hist_len)..];
            let all = recent.iter().chain(sorted_f);
            let hi = all.clone().cloned().fold(f64::MIN, f64::max);
            let lo = all.cloned().fold(f64::MAX, f64::min);
            if hi - lo < params.tolfun {
                return Some(Termination::TolFun);
            }
        }
        if (0..n).all(|i| self.sigma * self.pc[i].abs().max(self.c[i * n + i].sqrt()) < params.tolx)
        {
            return Some(Termination::TolX);
        }
        if self.condition() > 1e14 {
            return Some(Termination::ConditionCov);
        }
        let axis = g % n;
        if (0..n).all(|i| {
            let step = 0.1 * self.sigma * self.d[axis] * self.b[axis * n + i];
            self.mean[i] == self.mean[i] + step
        }) {
            return Some(Termination::NoEffectAxis);
        }
        if (0..n)
            .any(|i| self.mean[i] == self.mean[i] + 0.2 * self.sigma * self.c[i * n + i].sqrt())
        {
            return Some(Termination::NoEffectCoord);
        }
        let stagnation = (100.0 + 100.0 * nf.powf(1.5) / lambda) as usize;
        let h = self.best_history.len();
        if g > stagnation && h >= 40 {
            let k = (h as f64 * 0.3).max(20.0) as usize;
            let median = |v: &[f64]| {
                let mut v = v.to_vec();
                v.sort_by(f64::total_cmp);
                v[v.len() / 2]
            };
            let window = &self.best_history[h.saturating_sub(k)..];
            let mwin = &self.median_history[h.saturating_sub(k)..];
            if median(&window[window.len() - 20..]) >= median(&window[..20])
                && median(&mwin[mwin.len() - 20..]) >= median(&mwin[..20])
            {
                return Some(Termination::Stagnation);
            }
        }
        None
    }
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Cmaes {
    pub params: CmaesParams,
    space: SearchSpace,
    run: RunParams,
    rng: ChaCha8Rng,
    x0: Vec<f64>,
    sigma0: f64,
    /// Per-variable scale (see the module docs); empty in checkpoints from before it
    /// existed, which means 1 everywhere.
    #[serde(default)]
    scale: Vec<f64>,
    /// The strategy's coordinates are `x / scale`.
    pub strategy: Strategy,
    pub restarts_done: u32,
    /// Why each finished run ended.
    pub terminations: Vec<Termination>,
    pending_x: Vec<Vec<f64>>,
    pending_y: Vec<Vec<f64>>,
    best: Option<(Vec<f64>, f64)>,
    evaluations: u64,
    generations: u64,
    stopped: bool,
}

impl Cmaes {
    pub fn new(params: CmaesParams, space: SearchSpace, x0: Vec<f64>, run: RunParams) -> Self {
        let n = space.dim();
        let sigma0 = run.sigma0.unwrap_or_else(|| {
            (0..n).map(|i| space.change_width(i)).sum::<f64>() / (4.0 * n.max(1) as f64)
        });
        let lambda = params.popsize.unwrap_or_else(|| default_popsize(n));
        let mean_width = (0..n).map(|i| space.change_width(i)).sum::<f64>() / n.max(1) as f64;
        let scale: Vec<f64> = (0..n)
            .map(|i| {
                let w = space.change_width(i);
                if w > 0.0 && mean_width > 0.0 && w.is_finite() && mean_width.is_finite() {
                    w / mean_width
                } else {
                    1.0
                }
            })
            .collect();
        let u0: Vec<f64> = x0.iter().zip(&scale).map(|(x, s)| x / s).collect();
        Self {
            strategy: Strategy::new(u0, sigma0, lambda, params.active),
            scale,
            params,
            space,
            run,
            rng: new_rng(run.seed),
            x0,
            sigma0,
            restarts_done: 0,
            terminations: Vec::new(),
            pending_x: Vec::new(),
            pending_y: Vec::new(),
            best: None,
            evaluations: 0,
            generations: 0,
            stopped: false,
        }
    }

    pub fn sigma(&self) -> f64 {
        self.strategy.sigma
    }

    /// The distribution's mean, in the variables' units.
    pub fn mean(&self) -> Vec<f64> {
        (0..self.strategy.mean.len())
            .map(|i| self.strategy.mean[i] * self.scale_of(i))
            .collect()
    }

    fn scale_of(&self, i: usize) -> f64 {
        self.scale.get(i).copied().unwrap_or(1.0)
    }
}

impl Algorithm for Cmaes {
    fn name(&self) -> &'static str {
        "cmaes"
    }

    fn ask(&mut self, _n: usize) -> Vec<Vec<f64>> {
        let s = &self.strategy;
        let n = s.n();
        let b = s.b_matrix();
        let max_len = (n as f64).sqrt() + 2.0 * n as f64 / (n as f64 + 2.0);
        self.pending_x.clear();
        self.pending_y.clear();
        for _ in 0..s.lambda {
            let z: Vec<f64> = (0..n)
                .map(|i| s.d[i] * Distribution::<f64>::sample(&StandardNormal, &mut self.rng))
                .collect();
            let y = &b * DVector::from_vec(z);
            let scale = |i: usize| self.scale.get(i).copied().unwrap_or(1.0);
            let mut x: Vec<f64> = (0..n)
                .map(|i| (s.mean[i] + s.sigma * y[i]) * scale(i))
                .collect();
            let mut y: Vec<f64> = y.iter().copied().collect();
            let raw = x.clone();
            self.space.clamp(&mut x);
            if x != raw {
                y = (0..n)
                    .map(|i| (x[i] / scale(i) - s.mean[i]) / s.sigma)
                    .collect();
                let len = s.inv_sqrt_c(&b, &y).norm();
                if len > max_len {
                    y.iter_mut().for_each(|v| *v *= max_len / len);
                }
            }
            self.pending_x.push(x);
            self.pending_y.push(y);
        }
        self.pending_x.clone()
    }

    fn tell(&mut self, scores: &[f64]) {
        check_tell("cmaes", self.pending_x.len(), scores.len());
        let scores: Vec<f64> = scores.iter().map(|s| sanitize(*s)).collect();
        let mut order: Vec<usize> = (0..scores.len()).collect();
        order.sort_by(|a, b| scores[*a].total_cmp(&scores[*b]));
        let best = order[0];
        if self.best.as_ref().is_none_or(|(_, f)| scores[best] < *f) {
            self.best = Some((self.pending_x[best].clone(), scores[best]));
        }
        let sorted_f: Vec<f64> = order.iter().map(|i| scores[*i]).collect();
        let ys: Vec<Vec<f64>> = order
            .iter()
            .map(|i| std::mem::take(&mut self.pending_y[*i]))
            .collect();
        self.pending_x.clear();
        self.pending_y.clear();
        self.evaluations += scores.len() as u64;
        self.generations += 1;

        let s = &mut self.strategy;
        s.update(&ys);
        // Flat fitness: the best quarter share one value, so the step is too small to see.
        let k = ((0.1 + s.lambda as f64 / 4.0).ceil() as usize).min(sorted_f.len() - 1);
        if sorted_f[0] == sorted_f[k] {
            s.sigma *= (0.2 + s.cs / s.damps).exp();
        }
        s.best_history.push(sorted_f[0]);
        s.median_history.push(sorted_f[sorted_f.len() / 2]);
        if s.best_history.len() > HISTORY {
            s.best_history.remove(0);
            s.median_history.remove(0);
        }
        if let Some(t) = s.termination(&self.params, &sorted_f) {
            self.terminations.push(t);
            if self.restarts_done >= self.params.restarts {
                self.stopped = true;
            } else {
                self.restarts_done += 1;
                // Capped: repeated restarts must not grow the population past what fits in memory.
                let lambda = ((s.lambda as f64 * self.params.incpopsize).floor() as usize)
                    .min(crate::config::MAX_POPULATION);
                let u0: Vec<f64> = (0..self.x0.len())
                    .map(|i| self.x0[i] / self.scale_of(i))
                    .collect();
                self.strategy = Strategy::new(u0, self.sigma0, lambda, self.params.active);
            }
        }
    }

    fn best(&self) -> Option<(&[f64], f64)> {
        self.best.as_ref().map(|(x, s)| (x.as_slice(), *s))
    }

    fn should_stop(&self) -> bool {
        self.stopped || self.run.n_max.is_some_and(|n| self.generations >= n)
    }

    fn evaluations(&self) -> u64 {
        self.evaluations
    }

    fn iteration(&self) -> u64 {
        self.generations
    }

    fn save(&self) -> AlgorithmState {
        AlgorithmState::Cmaes(self.clone())
    }
}
