//! `enskog audit`: run every check of the paper's algebra and print the verdict table.

use clap::Args;
use enskog::audit::{self, Verdict};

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
        println!("{}", serde_json::to_string_pretty(&outcomes).expect("plain JSON"));
        return Ok(());
    }
    println!("Audit of Khalil & Garzo (2014): {} checks (write-ups in proofs/)\n", outcomes.len());
    println!("{:<42} {:<12} {:<12} detail", "id", "equation", "verdict");
    for o in &outcomes {
        let verdict = match o.verdict {
            Verdict::Verified => "verified",
            Verdict::Corrected => "CORRECTED",
            Verdict::Inconsistent => "INCONSISTENT",
            Verdict::Unverifiable => "unverifiable",
        };
        println!("{:<42} {:<12} {:<12} {}", o.id, o.equation, verdict, o.detail);
    }
    let count = |v: Verdict| outcomes.iter().filter(|o| o.verdict == v).count();
    println!(
        "\n{} verified, {} corrected, {} inconsistent, {} unverifiable",
        count(Verdict::Verified),
        count(Verdict::Corrected),
        count(Verdict::Inconsistent),
        count(Verdict::Unverifiable)
    );
    Ok(())
}
