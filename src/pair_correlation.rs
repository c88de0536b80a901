//! Contact values g_ij of the pair correlation function.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};
use crate::mixture::Mixture;

/// Which closure gives the contact values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ContactModel {
    /// Boublik-Mansoori-Carnahan-Starling-Leland, d = 3: eq. [gij] of the paper.
    Bmcsl,
    /// Jenkins-Mancini hard-disk mixture, d = 2 (Henderson's g for one species).
    Disks,
    /// g_ij = 1 (Boltzmann limit).
    Dilute,
}

impl ContactModel {
    /// The default closure in d dimensions: BMCSL for spheres, Jenkins-Mancini for disks.
    pub fn default_for(d: usize) -> Option<ContactModel> {
        match d {
            2 => Some(ContactModel::Disks),
            3 => Some(ContactModel::Bmcsl),
            _ => None,
        }
    }

    /// The closure applies to this mixture.
    pub fn check(&self, mixture: &Mixture) -> Result<()> {
        let d = mixture.dimension;
        match (self, d) {
            (ContactModel::Bmcsl, 3) | (ContactModel::Disks, 2) | (ContactModel::Dilute, _) => Ok(()),
            (ContactModel::Bmcsl, _) => {
                Err(Error::field("contact.model", format!("\"bmcsl\" is for d = 3, the scene has d = {d}")))
            }
            (ContactModel::Disks, _) => {
                Err(Error::field("contact.model", format!("\"disks\" is for d = 2, the scene has d = {d}")))
            }
        }
    }

    /// The name used in scenes (`[contact] model = "..."`).
    pub fn name(&self) -> &'static str {
        match self {
            ContactModel::Bmcsl => "bmcsl",
            ContactModel::Disks => "disks",
            ContactModel::Dilute => "dilute",
        }
    }

    /// The range of volume fractions in which the hard-sphere (d = 3) or hard-disk (d = 2) system this closure
    /// describes is a fluid, or `None` where no reference values are recorded here (d >= 4). The closures are fits
    /// to the fluid branch; past freezing they extrapolate (BMCSL stays finite up to phi = 1, e.g. g = 36 at the
    /// densest packing 0.74). The values are those of one-component systems, a guide for mixtures, whose freezing
    /// depends on the size ratio and composition.
    pub fn fluid_range(&self, d: usize) -> Option<FluidRange> {
        match d {
            3 => Some(FluidRange {
                freezing: 0.494,
                random_close_packing: 0.64,
                source: "hard spheres: freezing at phi = 0.494 (Hoover & Ree, J. Chem. Phys. 49, 3609 (1968)); random \
                         close packing phi = 0.64 (Scott & Kilgour, J. Phys. D 2, 863 (1969); Berryman, Phys. Rev. A 27, \
                         1053 (1983))",
            }),
            2 => Some(FluidRange {
                freezing: 0.70,
                random_close_packing: 0.82,
                source: "hard disks: the liquid ends at phi = 0.70 (liquid-hexatic coexistence 0.700-0.716, Bernard & \
                         Krauth, Phys. Rev. Lett. 107, 155704 (2011)); random close packing phi = 0.82 (Berryman, Phys. \
                         Rev. A 27, 1053 (1983))",
            }),
            _ => None,
        }
    }

    /// The matrix g_ij.
    pub fn contact_values(&self, mixture: &Mixture) -> [[f64; 2]; 2] {
        let mut g = [[1.0; 2]; 2];
        for (i, row) in g.iter_mut().enumerate() {
            for (j, gij) in row.iter_mut().enumerate() {
                *gij = match self {
                    ContactModel::Bmcsl => bmcsl(mixture, i, j),
                    ContactModel::Disks => jenkins_mancini(mixture, i, j),
                    ContactModel::Dilute => 1.0,
                };
            }
        }
        g
    }
}

/// The fluid range of hard spheres or disks in which a contact closure applies ([`ContactModel::fluid_range`]).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FluidRange {
    /// Volume fraction at which the one-component fluid freezes (the end of the fluid branch).
    pub freezing: f64,
    /// Random close packing: no disordered state exists beyond it.
    pub random_close_packing: f64,
    /// Where the two numbers come from.
    pub source: &'static str,
}

/// Eq. [gij]: g_ij = 1/(1-phi) + (3/2) eta/(1-phi)^2 s + (1/2) eta^2/(1-phi)^3 s^2, s = sigma_i sigma_j / sigma_ij,
/// eta = (pi/6) sum_k n_k sigma_k^2.
pub fn bmcsl(mixture: &Mixture, i: usize, j: usize) -> f64 {
    let phi = mixture.volume_fraction;
    let eta: f64 =
        (0..2).map(|k| std::f64::consts::PI / 6.0 * mixture.partial_density(k) * mixture.diameter(k).powi(2)).sum();
    let s = mixture.diameter(i) * mixture.diameter(j) / mixture.sigma(i, j);
    let q = 1.0 - phi;
    1.0 / q + 1.5 * eta * s / (q * q) + 0.5 * (eta * s).powi(2) / (q * q * q)
}

/// Jenkins & Mancini (1987) for disks: g_ij = 1/(1-phi) + (9/16) phi/(1-phi)^2 (sigma_i sigma_j / sigma_ij) M1/M2,
/// M_k = sum_l x_l sigma_l^k. One species: Henderson's (1 - 7 phi/16)/(1 - phi)^2.
pub fn jenkins_mancini(mixture: &Mixture, i: usize, j: usize) -> f64 {
    let phi = mixture.volume_fraction;
    let moment = |k: i32| (0..2).map(|l| mixture.mole_fraction[l] * mixture.diameter(l).powi(k)).sum::<f64>();
    let s = mixture.diameter(i) * mixture.diameter(j) / mixture.sigma(i, j) * moment(1) / moment(2);
    let q = 1.0 - phi;
    1.0 / q + 9.0 / 16.0 * phi * s / (q * q)
}

/// Carnahan-Starling contact value of a one-component hard-sphere fluid, (1 - phi/2)/(1 - phi)^3.
pub fn carnahan_starling(phi: f64) -> f64 {
    (1.0 - 0.5 * phi) / (1.0 - phi).powi(3)
}

/// Henderson's contact value of a one-component hard-disk fluid, (1 - 7 phi/16)/(1 - phi)^2.
pub fn henderson(phi: f64) -> f64 {
    (1.0 - 7.0 * phi / 16.0) / (1.0 - phi).powi(2)
}
