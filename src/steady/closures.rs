//! The closure chosen at run time ([`super::Approximation::closure`]): one enum over every closure type, each
//! method dispatched by an exhaustive match, so a new closure does not compile until it is handled here.

use crate::kinetics::{
    Closure, ClosureMoments, FirstSonineLinear, FirstSonineNonlinear, Frame, Maxwellian, Number, Product, SecondSonine,
    SonineSeries,
};
use crate::mixture::CollisionParameters;

use super::printed::Printed;

/// One of the closures, chosen at run time (`steady::Approximation::closure`). Every method dispatches by an
/// exhaustive match, so a new closure does not compile until it is handled here.
#[derive(Debug, Clone, PartialEq)]
pub enum AnyClosure {
    Maxwellian(Maxwellian),
    FirstSonineLinear(FirstSonineLinear),
    FirstSonineNonlinear(FirstSonineNonlinear),
    SecondSonine(SecondSonine),
    SonineSeries(SonineSeries),
    /// The first-Sonine closure with the paper's printed steady equations (`steady::printed`).
    Printed(Printed),
}

/// `$body` with `$c` bound to the closure inside an [`AnyClosure`].
macro_rules! each {
    ($any:expr, $c:ident => $body:expr) => {
        match $any {
            AnyClosure::Maxwellian($c) => $body,
            AnyClosure::FirstSonineLinear($c) => $body,
            AnyClosure::FirstSonineNonlinear($c) => $body,
            AnyClosure::SecondSonine($c) => $body,
            AnyClosure::SonineSeries($c) => $body,
            AnyClosure::Printed($c) => $body,
        }
    };
}

impl Closure for AnyClosure {
    fn sonine_unknowns(&self) -> usize {
        each!(self, c => c.sonine_unknowns())
    }

    fn steady_sonine(&self) -> bool {
        each!(self, c => c.steady_sonine())
    }

    fn hcs_product(&self) -> Product {
        each!(self, c => c.hcs_product())
    }

    fn moments<D: Number>(&self, p: &CollisionParameters, theta: [D; 2], sonine: &[D]) -> ClosureMoments<D> {
        each!(self, c => c.moments(p, theta, sonine))
    }

    fn time_map<D: Number>(&self, k: &Frame, y: &[D], dy: &mut [D]) {
        each!(self, c => c.time_map(k, y, dy))
    }

    fn steady_residuals<D: Number>(&self, k: &Frame, ln_tau: D, sonine: &[D], ln_xi: D, f: &mut [D]) {
        each!(self, c => c.steady_residuals(k, ln_tau, sonine, ln_xi, f))
    }
}
