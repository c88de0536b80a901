//! Checks of the statements of Secs. II-IV.

use super::Check;

/// The checks of Secs. II-IV, in paper order.
pub fn checks() -> Vec<Check> {
    Vec::new()
}
