//! The physical model built from a validated scene: mixture, contact values, bath.

use crate::bath::Bath;
use crate::error::{Error, Result};
use crate::kinetics::{Closure, Kinetics};
use crate::mixture::{CollisionParameters, Mixture};
use serde::Serialize;

use crate::pair_correlation::{ContactModel, FluidRange};

/// Everything the methods need, and nothing of the scene file.
#[derive(Debug, Clone, PartialEq)]
pub struct Model {
    pub mixture: Mixture,
    pub contact_model: ContactModel,
    /// Contact values g_ij.
    pub contact: [[f64; 2]; 2],
    /// The bath; `None` for the undriven (homogeneous cooling) state.
    pub bath: Option<Bath>,
}

impl Model {
    /// Assemble and check a model.
    pub fn new(mixture: Mixture, contact_model: ContactModel, bath: Option<Bath>) -> Result<Model> {
        let contact = contact_model.contact_values(&mixture);
        for (i, row) in contact.iter().enumerate() {
            for (j, g) in row.iter().enumerate() {
                if !(g.is_finite() && *g > 0.0) {
                    return Err(Error::field(
                        "volume_fraction",
                        format!("gives a non-physical contact value g_{}{} = {g}", i + 1, j + 1),
                    ));
                }
            }
        }
        Ok(Model { mixture, contact_model, contact, bath })
    }

    /// What the model can compute but should not be trusted for: today, a volume fraction past the fluid range
    /// of the contact closure ([`Warning::BeyondFluidRange`]). Bad values are errors of [`Model::new`] or the
    /// scene, not warnings.
    pub fn warnings(&self) -> Vec<Warning> {
        let d = self.mixture.dimension;
        let phi = self.mixture.volume_fraction;
        let mut warnings = Vec::new();
        if let Some(range) = self.contact_model.fluid_range(d)
            && phi > range.freezing
        {
            warnings.push(Warning::BeyondFluidRange {
                closure: self.contact_model,
                dimension: d,
                volume_fraction: phi,
                range,
                contact: self.contact,
            });
        }
        warnings
    }

    /// The same model with species 1 and 2 exchanged.
    pub fn relabelled(&self) -> Model {
        let mixture = self.mixture.relabelled();
        let g = self.contact;
        Model {
            mixture,
            contact_model: self.contact_model,
            contact: [[g[1][1], g[0][1]], [g[1][0], g[0][0]]],
            bath: self.bath,
        }
    }

    /// The reduced kinetics of this model (eqs. (18) [eq:18], (28) [eq:28]) with a collision-moment closure.
    pub fn kinetics<C: Closure>(&self, closure: C) -> Kinetics<C> {
        Kinetics::new(self.collision_parameters(), self.bath.as_ref().map(|b| (b, &self.mixture)), closure)
    }

    /// The state-independent inputs of the collision moments.
    pub fn collision_parameters(&self) -> CollisionParameters {
        CollisionParameters::new(&self.mixture, self.contact)
    }
}

/// A typed warning about a model (printed by the CLI, kept in reports).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum Warning {
    /// The volume fraction is past the freezing point of the hard-sphere (disk) fluid that the contact closure
    /// describes: the contact values are extrapolated, and past random close packing no fluid exists at all.
    BeyondFluidRange {
        closure: ContactModel,
        dimension: usize,
        volume_fraction: f64,
        range: FluidRange,
        /// The extrapolated contact values g_ij.
        contact: [[f64; 2]; 2],
    },
}

impl std::fmt::Display for Warning {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Warning::BeyondFluidRange { closure, dimension, volume_fraction, range, contact } => {
                let beyond = if *volume_fraction > range.random_close_packing {
                    format!(
                        "also past random close packing ({}), where no disordered state exists",
                        range.random_close_packing
                    )
                } else {
                    format!("below random close packing ({})", range.random_close_packing)
                };
                write!(
                    f,
                    "volume_fraction = {volume_fraction} is past the fluid range of the contact closure \"{}\" in d = \
                     {dimension} (fluid up to phi = {}; {beyond}): the contact values g_11 = {:.4}, g_12 = {:.4}, g_22 = \
                     {:.4} are extrapolated [{}]",
                    closure.name(),
                    range.freezing,
                    contact[0][0],
                    contact[0][1],
                    contact[1][1],
                    range.source
                )
            }
        }
    }
}
