//! # enskog
//!
//! Enskog kinetic theory of a binary granular mixture driven by a stochastic bath with friction, after
//! N. Khalil and V. Garzó, *J. Chem. Phys.* **140**, 164901 (2014) ("Homogeneous states in driven granular
//! mixtures: Enskog kinetic theory versus molecular dynamics simulations").
//!
//! Data flow one way: **scene → model → method → report**.
//!
//! ```
//! use enskog::{scene::Scene, steady::{self, Approximation}};
//! let model = Scene::default_scene().to_model().unwrap();
//! let state = steady::solve(&model, Approximation::Sonine).unwrap();
//! assert!(state.temperature_ratio < 1.0); // with beta = 1, lambda = 2 the heavy species is colder
//! assert!(state.residual < 1e-12);
//! ```

pub mod audit;
pub mod bath;
pub mod codec;
#[cfg(feature = "dsmc")]
pub mod dsmc;
#[cfg(feature = "md")]
pub mod edmd;
pub mod error;
pub mod kinetics;
pub mod mixture;
pub mod model;
pub mod moments;
mod named;
pub mod newton;
pub mod number;
pub mod observe;
pub mod pair_correlation;
pub mod report;
#[cfg(all(feature = "md", feature = "dsmc", feature = "ode"))]
pub mod reproduce;
#[cfg(feature = "replicas")]
pub mod run;
pub mod scene;
pub mod stability;
pub mod state_point;
pub mod stats;
pub mod steady;
pub mod sweep;
#[cfg(feature = "ode")]
pub mod transient;

pub use error::{Error, Result};
