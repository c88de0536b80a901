//! The audit of the paper's algebra: every check runs, and its verdict is the one recorded in its write-up.

use enskog::audit::{self, Verdict};

#[test]
fn every_check_matches_its_proof_file() {
    let root = env!("CARGO_MANIFEST_DIR");
    let outcomes = audit::run_all();
    assert!(outcomes.len() >= 52, "the registry lost checks: {}", outcomes.len());
    let mut ids = std::collections::HashSet::new();
    for o in &outcomes {
        assert!(ids.insert(o.id), "duplicate check id {}", o.id);
        let path = format!("{root}/{}", o.proof);
        let text = std::fs::read_to_string(&path).unwrap_or_else(|_| panic!("{}: missing write-up {path}", o.id));
        let expected = format!("Verdict: **{}**", o.verdict.word());
        assert!(
            text.contains(&expected),
            "{}: the check says {:?} but {} does not record it ({})",
            o.id,
            o.verdict,
            o.proof,
            o.detail
        );
        assert!(text.contains(&format!("\\label{{{}}}", o.equation)), "{}: write-up does not name the label", o.id);
    }
}

/// Every `\label` of the paper's LaTeX source (sections excepted), in order.
const PAPER_LABELS: [&str; 50] = [
    "eq:1",
    "eq:2",
    "eq:3",
    "eq:4",
    "v1",
    "eq:5",
    "v2",
    "v3",
    "v3bis",
    "eq:7",
    "eq:9",
    "eq:10",
    "eq:11",
    "eq:13",
    "temp",
    "tempi",
    "balance",
    "zeta",
    "zetai",
    "balancei",
    "eq:12",
    "eq:15",
    "gamma",
    "omega",
    "eq:16",
    "eq:18",
    "zetaired",
    "eq:17",
    "eq:21",
    "eq:23",
    "eq:24",
    "eq:26",
    "eq:27",
    "eq:28",
    "eq:29",
    "eq:29.1",
    "eq:29.2",
    "eq:31",
    "eq:31.1",
    "lambda1",
    "lambda2",
    "Lambda1=0",
    "gij",
    "eq:36",
    "fig1",
    "eq:35",
    "fig3",
    "a11",
    "a12",
    "a13",
];

/// Every numbered equation of Secs. II-III, the Sec. IV set-up statements and Appendix A (a11-a13 here; a17-a19
/// below) have at least one check.
#[test]
fn every_numbered_equation_is_audited() {
    let covered: std::collections::HashSet<&str> = audit::registry().iter().map(|c| c.equation).collect();
    let mut labels: Vec<&str> = PAPER_LABELS.to_vec();
    labels.extend(["a17", "a18", "a19"]);
    let missing: Vec<&&str> = labels.iter().filter(|l| !covered.contains(**l)).collect();
    assert!(missing.is_empty(), "equations without a check: {missing:?}");
}

/// The label list above is the paper's (read from ../shared/paper when it is there, as in this project's CI).
#[test]
fn label_list_matches_the_paper_source() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../shared/paper/khalil-garzo-2014.tex");
    let Ok(tex) = std::fs::read_to_string(path) else {
        eprintln!("paper source not found at {path}: label list not re-read");
        return;
    };
    let labels: Vec<&str> = tex
        .match_indices("\\label{")
        .map(|(i, _)| {
            let rest = &tex[i + 7..];
            &rest[..rest.find('}').unwrap()]
        })
        .filter(|l| !l.starts_with("sec") && !l.starts_with("appen") && !["fig2", "fig4", "fig5"].contains(l))
        .collect();
    let mut expected: Vec<&str> = PAPER_LABELS.to_vec();
    expected.extend(["a17", "a18", "a19"]);
    assert_eq!(labels, expected);
}

/// The known findings stay findings: a change that makes a corrected statement "verified" must be deliberate.
#[test]
fn findings_are_stable() {
    let outcomes = audit::run_all();
    let verdict = |id: &str| outcomes.iter().find(|o| o.id == id).map(|o| o.verdict);
    for id in [
        "eq-5-drag-factor",
        "eq-9-small-step-expansion",
        "eq-v3-transition-probability",
        "eq-gamma-drag-strength",
        "eq-zetaired-reduced-cooling-rate",
        "eq-lambda1-steady-cumulant-1",
        "eq-lambda2-steady-cumulant-2",
        "eq-Lambda1-0-steady-condition",
        "eq-36-species-volume-fraction",
        "sec4-parameter-space",
    ] {
        assert_eq!(verdict(id), Some(Verdict::Corrected), "{id}");
    }
    for id in ["sec4-noise-distribution", "sec4-initial-state", "sec4-fig5-case-iii"] {
        assert_eq!(verdict(id), Some(Verdict::Inconsistent), "{id}");
    }
    // Statements the paper gives no means to check (a definition, a value it never states).
    for id in ["sec4-time-unit", "sec4-time-step", "sec4-simulation-box"] {
        assert_eq!(verdict(id), Some(Verdict::Unverifiable), "{id}");
    }
}

/// Every write-up that code, tests or docs cite as `proofs/<name>.md` exists.
#[test]
fn every_cited_proof_file_exists() {
    fn walk(dir: &std::path::Path, files: &mut Vec<std::path::PathBuf>) {
        for entry in std::fs::read_dir(dir).into_iter().flatten().flatten() {
            let path = entry.path();
            if path.is_dir() {
                walk(&path, files);
            } else if path.extension().is_some_and(|e| e == "rs" || e == "md") {
                files.push(path);
            }
        }
    }
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let mut files = Vec::new();
    for dir in ["src", "tests", "benches", "examples", "docs", "proofs"] {
        walk(&root.join(dir), &mut files);
    }
    let mut missing = Vec::new();
    for file in &files {
        let text = std::fs::read_to_string(file).unwrap_or_default();
        for (at, _) in text.match_indices("proofs/") {
            let rest = &text[at + 7..];
            let name: String = rest.chars().take_while(|c| c.is_ascii_alphanumeric() || "-_.".contains(*c)).collect();
            if let Some(stem) =
                name.strip_suffix(".md").or_else(|| name.split(".md").next().filter(|_| name.contains(".md")))
                && !root.join("proofs").join(format!("{stem}.md")).exists()
            {
                missing.push(format!("{} cites proofs/{stem}.md", file.display()));
            }
        }
    }
    assert!(missing.is_empty(), "missing write-ups: {missing:#?}");
}
