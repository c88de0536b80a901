//! `enskog audit`: run every check of the paper's algebra and print the verdict table.

use clap::Args;
use enskog::{audit, report};

use super::print;

#[derive(Debug, Args)]
pub struct AuditArgs {
    /// Print a JSON list of {id, equation, verdict, detail, claim, proof}.
    #[arg(long)]
    pub json: bool,
    /// Run only the checks whose id or equation label contains this text.
    #[arg(long)]
    pub only: Option<String>,
}

pub fn run(args: &AuditArgs) -> enskog::Result<()> {
    let selected: Vec<_> = audit::registry()
        .into_iter()
        .filter(|c| args.only.as_ref().is_none_or(|s| c.id.contains(s.as_str()) || c.equation.contains(s.as_str())))
        .collect();
    let outcomes: Vec<_> = selected.iter().map(|c| c.outcome()).collect();
    if args.json {
        print(&report::json(&outcomes)?);
    } else {
        print(&report::audit::text(&outcomes));
    }
    Ok(())
}
