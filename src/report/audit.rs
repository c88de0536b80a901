//! Report of `enskog audit`: the verdict table of the checks. The JSON report is the list of
//! [`Outcome`]s itself.

use super::{Align, Table};
use crate::audit::Outcome;

/// The verdict as printed: its JSON name, in capitals unless `verified`.
fn verdict_name(o: &Outcome) -> String {
    let name = serde_json::to_value(o.verdict).ok().and_then(|v| v.as_str().map(str::to_string));
    let name = name.unwrap_or_else(|| format!("{:?}", o.verdict).to_lowercase());
    if name == "verified" { name } else { name.to_uppercase() }
}

/// The verdict table and the count of each verdict.
pub fn text(outcomes: &[Outcome]) -> String {
    let mut out = format!("Audit of Khalil & Garzo (2014): {} checks (write-ups in proofs/)\n\n", outcomes.len());
    let mut table = Table::new()
        .column("id", 42, Align::Left)
        .column("equation", 12, Align::Left)
        .column("verdict", 12, Align::Left)
        .column("detail", 0, Align::Left);
    for o in outcomes {
        table.row([o.id.to_string(), o.equation.to_string(), verdict_name(o), o.detail.clone()]);
    }
    out.push_str(&table.render());
    // The three verdicts always, then any other that occurs, in order of appearance.
    let mut names: Vec<String> = ["verified", "corrected", "inconsistent"].map(String::from).to_vec();
    for o in outcomes {
        let n = verdict_name(o).to_lowercase();
        if !names.contains(&n) {
            names.push(n);
        }
    }
    let counts: Vec<String> = names
        .iter()
        .map(|n| format!("{} {n}", outcomes.iter().filter(|o| verdict_name(o).to_lowercase() == *n).count()))
        .collect();
    out.push_str(&format!("\n{}\n", counts.join(", ")));
    out
}
