//! Species and composition of a binary mixture in d dimensions (Sec. II).

use std::f64::consts::PI;

/// Mass and diameter of one species (units m0, sigma0).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Species {
    pub mass: f64,
    pub diameter: f64,
}

/// How the composition was given.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Composition {
    /// phi_i / phi.
    VolumeShare([f64; 2]),
    /// x_i = n_i / n.
    MoleFraction([f64; 2]),
}

/// A binary mixture at a given density: everything that does not depend on the state.
#[derive(Debug, Clone, PartialEq)]
pub struct Mixture {
    /// Spatial dimension d.
    pub dimension: usize,
    pub species: [Species; 2],
    /// Mole fractions x_i.
    pub mole_fraction: [f64; 2],
    /// Total solid volume fraction phi.
    pub volume_fraction: f64,
    /// Total number density n (units sigma0^-d).
    pub number_density: f64,
    /// Coefficients of restitution alpha_ij (symmetric).
    pub alpha: [[f64; 2]; 2],
}

/// Volume of the d-ball of unit radius, pi^{d/2} / Gamma(d/2 + 1).
pub fn unit_ball_volume(d: usize) -> f64 {
    PI.powf(d as f64 / 2.0) / gamma_half(d + 2)
}

/// Gamma(k/2) for a positive integer k, exactly up to rounding (no series).
pub fn gamma_half(k: usize) -> f64 {
    assert!(k > 0, "Gamma(0) is undefined");
    if k.is_multiple_of(2) {
        (1..k / 2).map(|j| j as f64).product()
    } else {
        // Gamma(n + 1/2) = sqrt(pi) * prod_{j=1}^{n} (j - 1/2)
        let n = (k - 1) / 2;
        PI.sqrt() * (1..=n).map(|j| j as f64 - 0.5).product::<f64>()
    }
}

/// The common prefactor of the Appendix, pi^{(d-1)/2} / Gamma(d/2).
pub fn appendix_prefactor(d: usize) -> f64 {
    PI.powf((d as f64 - 1.0) / 2.0) / gamma_half(d)
}

/// Densest known packing fraction in d dimensions (lattice packings for d <= 8;
/// beyond, the Kabatiansky-Levenshtein bound 2^{-0.599 d}). Valid scenes have phi below it.
pub fn packing_limit(d: usize) -> f64 {
    let s3 = 3f64.sqrt();
    let s2 = 2f64.sqrt();
    match d {
        2 => PI / (2.0 * s3),
        3 => PI / (3.0 * s2),
        4 => PI * PI / 16.0,
        5 => PI * PI / (15.0 * s2),
        6 => PI.powi(3) / (48.0 * s3),
        7 => PI.powi(3) / 105.0,
        8 => PI.powi(4) / 384.0,
        _ => 2f64.powf(-0.599 * d as f64),
    }
}

impl Mixture {
    /// Build the mixture from the scene's composition and total volume fraction.
    pub fn new(
        d: usize,
        species: [Species; 2],
        composition: Composition,
        volume_fraction: f64,
        alpha: [[f64; 2]; 2],
    ) -> Self {
        let vol = |s: &Species| unit_ball_volume(d) * (s.diameter / 2.0).powi(d as i32);
        let v = [vol(&species[0]), vol(&species[1])];
        let mole_fraction = match composition {
            Composition::MoleFraction(x) => x,
            Composition::VolumeShare(share) => {
                // n_i = phi_i / v_i, so x_i is proportional to share_i / v_i.
                let w = [share[0] / v[0], share[1] / v[1]];
                let s = w[0] + w[1];
                [w[0] / s, w[1] / s]
            }
        };
        let mean_volume = mole_fraction[0] * v[0] + mole_fraction[1] * v[1];
        Mixture {
            dimension: d,
            species,
            mole_fraction,
            volume_fraction,
            number_density: volume_fraction / mean_volume,
            alpha,
        }
    }

    /// Mass m_i.
    pub fn mass(&self, i: usize) -> f64 {
        self.species[i].mass
    }

    /// Diameter sigma_i.
    pub fn diameter(&self, i: usize) -> f64 {
        self.species[i].diameter
    }

    /// Reduced mass m̄ = m1 m2 / (m1 + m2), below eq. (12) [eq:12].
    pub fn reduced_mass(&self) -> f64 {
        let (a, b) = (self.mass(0), self.mass(1));
        a * b / (a + b)
    }

    /// M_i = m_i / m̄ (below eq. (16) [eq:16]).
    pub fn reduced_mass_ratio(&self, i: usize) -> f64 {
        self.mass(i) / self.reduced_mass()
    }

    /// mu_ij = m_i / (m_i + m_j) (below eq. (3) [eq:3]).
    pub fn mu(&self, i: usize, j: usize) -> f64 {
        self.mass(i) / (self.mass(i) + self.mass(j))
    }

    /// sigma_ij = (sigma_i + sigma_j) / 2.
    pub fn sigma(&self, i: usize, j: usize) -> f64 {
        0.5 * (self.diameter(i) + self.diameter(j))
    }

    /// Number density n_i = x_i n.
    pub fn partial_density(&self, i: usize) -> f64 {
        self.mole_fraction[i] * self.number_density
    }

    /// Species volume fraction phi_i = n_i v_d (sigma_i/2)^d (eq. (36) [eq:36], d-dimensional).
    pub fn partial_volume_fraction(&self, i: usize) -> f64 {
        let d = self.dimension;
        self.partial_density(i) * unit_ball_volume(d) * (self.diameter(i) / 2.0).powi(d as i32)
    }

    /// n sigma_12^{d-1}: the collision-frequency scale of eqs. (15) [eq:15], [zetaired].
    pub fn collision_density(&self) -> f64 {
        self.number_density * self.sigma(0, 1).powi(self.dimension as i32 - 1)
    }

    /// The same mixture with species 1 and 2 exchanged.
    pub fn relabelled(&self) -> Mixture {
        let a = self.alpha;
        Mixture {
            dimension: self.dimension,
            species: [self.species[1], self.species[0]],
            mole_fraction: [self.mole_fraction[1], self.mole_fraction[0]],
            volume_fraction: self.volume_fraction,
            number_density: self.number_density,
            alpha: [[a[1][1], a[0][1]], [a[0][1], a[0][0]]],
        }
    }
}

/// State-independent inputs of the reduced collision integrals J*_ij (eq. (17) [eq:17]), computed once.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CollisionParameters {
    pub dimension: usize,
    /// pi^{(d-1)/2} / Gamma(d/2).
    pub prefactor: f64,
    /// Mole fractions x_i.
    pub x: [f64; 2],
    /// M_i = m_i / m̄.
    pub big_m: [f64; 2],
    /// mu_ij = m_i / (m_i + m_j).
    pub mu: [[f64; 2]; 2],
    /// Contact values g_ij.
    pub g: [[f64; 2]; 2],
    /// (sigma_ij / sigma_12)^{d-1}.
    pub size_factor: [[f64; 2]; 2],
    /// Coefficients of restitution alpha_ij.
    pub alpha: [[f64; 2]; 2],
}

impl CollisionParameters {
    /// From a mixture and its contact values.
    pub fn new(mixture: &Mixture, g: [[f64; 2]; 2]) -> Self {
        let d = mixture.dimension;
        let s12 = mixture.sigma(0, 1);
        let mut mu = [[0.0; 2]; 2];
        let mut size_factor = [[0.0; 2]; 2];
        for i in 0..2 {
            for j in 0..2 {
                mu[i][j] = mixture.mu(i, j);
                size_factor[i][j] = (mixture.sigma(i, j) / s12).powi(d as i32 - 1);
            }
        }
        CollisionParameters {
            dimension: d,
            prefactor: appendix_prefactor(d),
            x: mixture.mole_fraction,
            big_m: [mixture.reduced_mass_ratio(0), mixture.reduced_mass_ratio(1)],
            mu,
            g,
            size_factor,
            alpha: mixture.alpha,
        }
    }

    /// chi_2 = (1 - x1 chi_1) / x2, from x1 chi1 + x2 chi2 = 1 (eq. temp).
    pub fn chi2(&self, chi1: f64) -> f64 {
        (1.0 - self.x[0] * chi1) / self.x[1]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gamma_half_matches_known_values() {
        assert_eq!(gamma_half(2), 1.0);
        assert_eq!(gamma_half(6), 2.0);
        assert!((gamma_half(1) - PI.sqrt()).abs() < 1e-15);
        assert!((gamma_half(3) - PI.sqrt() / 2.0).abs() < 1e-15);
        assert!((gamma_half(7) - 15.0 * PI.sqrt() / 8.0).abs() < 1e-14);
    }

    #[test]
    fn unit_ball_volumes() {
        assert!((unit_ball_volume(2) - PI).abs() < 1e-14);
        assert!((unit_ball_volume(3) - 4.0 * PI / 3.0).abs() < 1e-14);
        assert!((unit_ball_volume(4) - PI * PI / 2.0).abs() < 1e-13);
    }
}
