//! The audit of the paper's algebra: one check per printed statement, in a registry that both the CLI
//! (`enskog audit`) and the tests iterate. Each check has a Markdown write-up in `proofs/`.

pub mod appendix;
mod bath_checks;
mod kinetic_checks;
pub mod sections;
mod simulation_checks;
pub mod toolkit;

use serde::Serialize;

/// Outcome of checking one printed statement.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Verdict {
    /// The statement holds as printed.
    Verified,
    /// The statement is wrong as printed; the write-up gives the corrected form, which the check verifies.
    Corrected,
    /// The statement contradicts another statement of the paper (or a known limit) and no single
    /// correction is implied by the paper itself.
    Inconsistent,
    /// The statement cannot be checked from the paper (a definition, or a value the paper does not give); the
    /// detail says why and reports what can be computed.
    Unverifiable,
}

impl Verdict {
    /// The word used in reports and in the write-ups ("Verdict: **...**").
    pub fn word(self) -> &'static str {
        match self {
            Verdict::Verified => "verified",
            Verdict::Corrected => "corrected",
            Verdict::Inconsistent => "inconsistent",
            Verdict::Unverifiable => "unverifiable",
        }
    }
}

/// What a check found.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Finding {
    pub verdict: Verdict,
    /// Measured evidence (residuals, counter-examples, compared values).
    pub detail: String,
}

/// One audited statement.
#[derive(Debug, Clone, Copy)]
pub struct Check {
    /// Stable identifier, e.g. "eq-18-lambda-i" (also the stem of the proofs/ file).
    pub id: &'static str,
    /// The equation's `\label` in the paper's LaTeX source (e.g. "a13", "eq:28", "zetai"); for a statement
    /// in the text, the nearest label or figure label.
    pub equation: &'static str,
    /// The claim as printed, in words or LaTeX.
    pub claim: &'static str,
    /// Path of the write-up, relative to the repository root.
    pub proof: &'static str,
    /// Runs the independent check. Must be deterministic.
    pub run: fn() -> Finding,
}

/// A check with its finding, for reports.
#[derive(Debug, Clone, Serialize)]
pub struct Outcome {
    pub id: &'static str,
    pub equation: &'static str,
    pub claim: &'static str,
    pub proof: &'static str,
    pub verdict: Verdict,
    pub detail: String,
}

/// Every check, in paper order: Secs. II-IV first, then Appendix A.
pub fn registry() -> Vec<Check> {
    let mut checks = sections::checks();
    checks.extend(appendix::checks());
    checks
}

impl Check {
    /// Run the check and pair its finding with the statement.
    pub fn outcome(&self) -> Outcome {
        let f = (self.run)();
        Outcome {
            id: self.id,
            equation: self.equation,
            claim: self.claim,
            proof: self.proof,
            verdict: f.verdict,
            detail: f.detail,
        }
    }
}

/// Run every check.
pub fn run_all() -> Vec<Outcome> {
    registry().iter().map(Check::outcome).collect()
}
