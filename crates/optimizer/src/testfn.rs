//! Standard test functions for `bench-opt` and the algorithms' tests (all minimum 0).

use std::f64::consts::PI;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TestFunction {
    Sphere,
    Rosenbrock,
    Rastrigin,
    /// `sum 10^(6 i / (n - 1)) x_i^2`, condition number 1e6.
    Ellipsoid,
}

impl TestFunction {
    pub const NAMES: [&'static str; 4] = ["sphere", "rosenbrock", "rastrigin", "ellipsoid"];

    pub fn from_name(name: &str) -> Option<Self> {
        Some(match name {
            "sphere" => Self::Sphere,
            "rosenbrock" => Self::Rosenbrock,
            "rastrigin" => Self::Rastrigin,
            "ellipsoid" => Self::Ellipsoid,
            _ => return None,
        })
    }

    pub fn eval(self, x: &[f64]) -> f64 {
        match self {
            Self::Sphere => x.iter().map(|v| v * v).sum(),
            Self::Rosenbrock => x
                .windows(2)
                .map(|w| 100.0 * (w[1] - w[0] * w[0]).powi(2) + (1.0 - w[0]).powi(2))
                .sum(),
            Self::Rastrigin => {
                10.0 * x.len() as f64
                    + x.iter()
                        .map(|v| v * v - 10.0 * (2.0 * PI * v).cos())
                        .sum::<f64>()
            }
            Self::Ellipsoid => {
                let n = x.len();
                x.iter()
                    .enumerate()
                    .map(|(i, v)| {
                        let e = if n > 1 {
                            6.0 * i as f64 / (n - 1) as f64
                        } else {
                            0.0
                        };
                        10f64.powf(e) * v * v
                    })
                    .sum()
            }
        }
    }
}
