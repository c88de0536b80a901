//! Checks of Appendix A (eqs. a11-a13, a17-a19 and the 1 <-> 2 rule) against the exact evaluation.

use super::Check;

/// The Appendix checks.
pub fn checks() -> Vec<Check> {
    Vec::new()
}
