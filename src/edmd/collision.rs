//! Pair prediction and the collision rule of smooth inelastic hard spheres (the inverse of eq. eq:3).

/// Time until two spheres at separation `r` = x_j - x_i with relative velocity `w` = v_j - v_i reach contact
/// distance `sigma`, or `None` if they never do. Only approaching pairs (r·w < 0) can collide, so a pair that
/// just collided (and recedes) is never predicted again unless it approaches again. An approaching pair that
/// already overlaps collides at once (returns 0).
#[inline]
pub fn contact_time(r: [f64; 3], w: [f64; 3], sigma: f64) -> Option<f64> {
    let b = r[0] * w[0] + r[1] * w[1] + r[2] * w[2];
    if b >= 0.0 {
        return None;
    }
    let r2 = r[0] * r[0] + r[1] * r[1] + r[2] * r[2];
    let c = r2 - sigma * sigma;
    if c <= 0.0 {
        return Some(0.0);
    }
    let w2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
    let disc = b * b - w2 * c;
    if disc <= 0.0 {
        return None;
    }
    // The smaller root of w² t² + 2 b t + c = 0 in the cancellation-free form c / (-b + sqrt(disc)).
    Some(c / (disc.sqrt() - b))
}

/// The pair-prediction kernel shared by every scan (in-window re-prediction, bulk re-prediction, neighbour
/// list): the contact time of [`contact_time`] if it can lie within `horizon` of now, else `None`. Cheap
/// filters first: a receding pair (b = r·w >= 0) never collides, and since |w|² t² + 2 b t + c > c + 2 b t, a
/// contact within the horizon needs c <= -2 b horizon (c = r² - σ²).
#[inline(always)]
pub fn pair_time(r: [f64; 3], w: [f64; 3], sigma: f64, horizon: f64) -> Option<f64> {
    let b = r[0] * w[0] + r[1] * w[1] + r[2] * w[2];
    if b >= 0.0 {
        return None;
    }
    let c = r[0] * r[0] + r[1] * r[1] + r[2] * r[2] - sigma * sigma;
    if c > -2.0 * b * horizon {
        return None;
    }
    contact_time(r, w, sigma)
}

/// The outcome of one binary collision.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outcome {
    /// Momentum transferred to j along σ̂ (m̄_ij (1 + α) σ̂·g): v_i -= J/m_i σ̂, v_j += J/m_j σ̂.
    pub impulse: f64,
    /// σ̂·g_ij before the collision (> 0 for an approaching pair), g_ij = v_i - v_j.
    pub normal_speed: f64,
    /// |r_ij| at contact.
    pub distance: f64,
    /// Kinetic energy lost, (m_i m_j / (2 (m_i + m_j))) (1 - α²) (σ̂·g)².
    pub energy_loss: f64,
}

/// Apply the collision rule to velocities `vi`, `vj` (masses `mi`, `mj`) at separation `r` = x_j - x_i:
/// v_i' = v_i - μ_ji (1 + α)(σ̂·g) σ̂, v_j' = v_j + μ_ij (1 + α)(σ̂·g) σ̂ (eq. eq:3 solved for the
/// post-collisional velocities), with σ̂ = r/|r| and g = v_i - v_j. Momentum is conserved exactly up to
/// rounding; the energy lost is [`Outcome::energy_loss`].
#[inline]
pub fn resolve(vi: &mut [f64; 3], vj: &mut [f64; 3], mi: f64, mj: f64, r: [f64; 3], alpha: f64) -> Outcome {
    let dist = (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt();
    let inv = 1.0 / dist;
    let n = [r[0] * inv, r[1] * inv, r[2] * inv];
    let gn = (vi[0] - vj[0]) * n[0] + (vi[1] - vj[1]) * n[1] + (vi[2] - vj[2]) * n[2];
    let mbar = mi * mj / (mi + mj);
    let impulse = mbar * (1.0 + alpha) * gn;
    let (ai, aj) = (impulse / mi, impulse / mj);
    for a in 0..3 {
        vi[a] -= ai * n[a];
        vj[a] += aj * n[a];
    }
    Outcome { impulse, normal_speed: gn, distance: dist, energy_loss: 0.5 * mbar * (1.0 - alpha * alpha) * gn * gn }
}
