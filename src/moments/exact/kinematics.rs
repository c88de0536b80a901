//! The kinematics of one binary collision as polynomials in the invariants (R1, g1, u = |R_perp|^2,
//! v = |g_perp|^2, w = R_perp.g_perp) of the centre-of-mass variables R (scaled so that the two Maxwellians
//! diagonalise) and the relative velocity g, with g1, R1 the components along the apse line sigma-hat:
//! c1 = R + a g, c2 = R - b g (a = theta_j/(theta_i+theta_j), b = theta_i/(theta_i+theta_j)), and the
//! direct collision rule c1'' = c1 - kappa g1 sigma-hat (kappa = mu_ji (1 + alpha_ij)), the inverse of the restituting
//! rule eq. (3) [eq:3], with which the weak form of the collision integral is written.

use super::field::Field;
use super::poly::Poly;

/// c1^2, c2^2 and Delta = c1''^2 - c1^2 of a pair.
pub struct Kinematics<T> {
    pub c1sq: Poly<T>,
    pub c2sq: Poly<T>,
    pub delta: Poly<T>,
}

/// [`Kinematics`] at (a, b, kappa):
/// c1^2 = R^2 + 2a R.g + a^2 g^2, c2^2 = R^2 - 2b R.g + b^2 g^2, Delta = -2 kappa g1 (R1 + a g1) + kappa^2 g1^2.
pub fn kinematics<T: Field>(a: &T, b: &T, kappa: &T) -> Kinematics<T> {
    let m = |e: [u8; 5], c: T| Poly::monomial(e, c);
    let r2 = m([2, 0, 0, 0, 0], T::one()).add(&m([0, 0, 1, 0, 0], T::one()));
    let rg = m([1, 1, 0, 0, 0], T::one()).add(&m([0, 0, 0, 0, 1], T::one()));
    let g2 = m([0, 2, 0, 0, 0], T::one()).add(&m([0, 0, 0, 1, 0], T::one()));
    let two = T::int(2);
    let c1sq = r2.add(&rg.scale(&two.mul(a))).add(&g2.scale(&a.mul(a)));
    let c2sq = r2.add(&rg.scale(&two.mul(b).neg())).add(&g2.scale(&b.mul(b)));
    let delta =
        m([1, 1, 0, 0, 0], two.mul(kappa).neg()).add(&m([0, 2, 0, 0, 0], kappa.mul(kappa).sub(&two.mul(kappa).mul(a))));
    Kinematics { c1sq, c2sq, delta }
}
