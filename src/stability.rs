//! The grid of extreme scenes of the stability study (`docs/stability.md`): every point either converges to a
//! residual below 1e-12 or returns a typed error, never a NaN.

use crate::bath::Bath;
use crate::error::Error;
use crate::mixture::{Composition, Mixture, Species};
use crate::model::Model;
use crate::pair_correlation::ContactModel;
use crate::steady::{self, Approximation};

/// One grid point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GridPoint {
    pub dimension: usize,
    pub mass_ratio: f64,
    pub size_ratio: f64,
    pub alpha: f64,
    pub x1: f64,
    pub volume_fraction: f64,
    pub driven: bool,
}

/// What the steady solver did at a point.
#[derive(Debug)]
pub enum PointOutcome {
    Converged { temperature_ratio: f64, lambda: [f64; 2], residual: f64, iterations: usize },
    Failed(Error),
}

/// The grid: m1/m2 in 1e-3..1e3, sigma1/sigma2 in 0.1..10, alpha in 0.05..1, x1 in 1e-6..1-1e-6,
/// phi in 0..0.45, d = 2, 3, driven by the paper's MD bath (eq. (35) [eq:35]) and undriven.
pub fn extreme_grid() -> Vec<GridPoint> {
    let mut points = Vec::new();
    for dimension in [2, 3] {
        for mass_ratio in [1e-3, 1e-2, 0.1, 1.0, 10.0, 100.0, 1e3] {
            for size_ratio in [0.1, 1.0, 10.0] {
                for alpha in [0.05, 0.5, 0.9, 1.0] {
                    for x1 in [1e-6, 0.5, 1.0 - 1e-6] {
                        for volume_fraction in [0.0, 0.1, 0.45] {
                            for driven in [true, false] {
                                points.push(GridPoint {
                                    dimension,
                                    mass_ratio,
                                    size_ratio,
                                    alpha,
                                    x1,
                                    volume_fraction,
                                    driven,
                                });
                            }
                        }
                    }
                }
            }
        }
    }
    points
}

impl GridPoint {
    /// The model of the point (sigma2 = m2 = 1, default contact model of d).
    pub fn model(&self) -> crate::Result<Model> {
        let species =
            [Species { mass: self.mass_ratio, diameter: self.size_ratio }, Species { mass: 1.0, diameter: 1.0 }];
        let mixture = Mixture::new(
            self.dimension,
            species,
            Composition::MoleFraction([self.x1, 1.0 - self.x1]),
            self.volume_fraction,
            [[self.alpha; 2]; 2],
        );
        let contact = ContactModel::default_for(self.dimension).expect("d = 2, 3 have defaults");
        Model::new(mixture, contact, self.driven.then_some(Bath::PAPER_MD))
    }

    /// Solve the Sonine steady state at the point.
    pub fn solve(&self) -> PointOutcome {
        match self.model().and_then(|m| steady::solve(&m, Approximation::Sonine)) {
            Ok(s) => PointOutcome::Converged {
                temperature_ratio: s.temperature_ratio,
                lambda: s.lambda,
                residual: s.residual,
                iterations: s.iterations,
            },
            Err(e) => PointOutcome::Failed(e),
        }
    }
}
