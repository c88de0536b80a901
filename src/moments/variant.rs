//! The sampling variants of the Monte Carlo and quasi-Monte Carlo quadratures (`moments::sampling`), named
//! here without the `quadrature` feature so the command line and reports know them in every build.

crate::named::named_enum! {
    /// How a collision sample is drawn and the σ̂-integral treated.
    pub enum Variant as "variant" {
        /// c1, c2 Maxwellian, σ̂ uniform on the hemisphere σ̂·g > 0 (3d normal deviates per sample).
        Plain = 0 => "plain",
        /// c1, c2 Maxwellian, the σ̂-integral done analytically (2d deviates per sample).
        Hemisphere = 1 => "hemisphere",
        /// σ̂ analytic, and the relative velocity drawn with density ∝ g³ × Maxwellian (importance sampling
        /// of the collision rate), c1 | g from its conditional Gaussian (2d+3 deviates).
        Importance = 2 => "importance",
        /// As [`Variant::Importance`] with the antithetic pair (g, z) and (g, −z) of the centre-of-mass deviate.
        Antithetic = 3 => "antithetic",
        /// As [`Variant::Antithetic`] with control variates of known mean zero: w·S_i, w·S_j, w·S_iS_j,
        /// w·[(1+λ_iS_i)(1+λ_jS_j) − 1] and w − 1 (w the importance weight; E_M[S_i] = 0 by eq. 23), one fixed
        /// regression coefficient per tallied quantity fitted on an independent pilot run.
        Control = 4 => "control",
        /// As [`Variant::Antithetic`] with a widened proposal: the (d+3)-dimensional deviate of the relative
        /// velocity scaled by `sampling::WIDEN_G`, the centre-of-mass deviate by `sampling::WIDEN_Z`, and the Gaussian likelihood
        /// ratios in the weight, so the tails that the degree-8 Sonine weights of the λ-coefficients reach are
        /// sampled more often. (ζ_i0 is then not a zero-variance estimate.)
        Widened = 5 => "widened",
    }
}
