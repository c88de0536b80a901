//! The caption of a reproduced figure: what each line and symbol is, and the run sizes behind the symbols.
//! The same text goes under the figure in its PNG/SVG and above its tables in the Markdown.

use crate::reproduce::{Figure, Method, Preset};

/// Whether the lines of a coefficient of restitution are dashed (blue; α = 0.9 in the paper) or solid (orange).
pub fn dashed(alpha: f64) -> bool {
    alpha > 0.85
}

/// The smallest x gap between two symbols of one transient layer, as a fraction of the x range.
pub const TRANSIENT_SYMBOL_GAP: f64 = 0.03;

/// The symbol of a simulation method in the figures.
pub fn symbol(method: Method) -> &'static str {
    match method {
        Method::DsmcExact => "filled circles",
        Method::Dsmc => "open triangles",
        Method::Md => "open squares",
        _ => "lines",
    }
}

/// An axis label in symbols: `sigma1/sigma2` -> σ₁/σ₂, `lambda1` -> λ₁, `T1/T2` -> T₁/T₂, `t/t0` -> t/t₀.
pub fn symbolic(label: &str) -> String {
    let words = [("sigma", "σ"), ("lambda", "λ"), ("phi", "φ"), ("xi*", "ξ*"), ("alpha", "α")];
    let mut s = label.to_string();
    for (w, g) in words {
        s = s.replace(w, g);
    }
    s.chars()
        .map(|c| match c {
            '0' => '₀',
            '1' => '₁',
            '2' => '₂',
            c => c,
        })
        .collect()
}

/// One caption per figure; `methods` are the methods present in its rows.
pub fn caption(figure: Figure, preset: &Preset, methods: &[Method]) -> String {
    let has = |m: Method| methods.contains(&m);
    let (md, dsmc) = if figure.case().is_none() {
        (&preset.transient_md, &preset.transient_dsmc)
    } else {
        (&preset.md, &preset.dsmc)
    };
    let mut s = match figure.case() {
        Some(case) => format!(
            "Case {case} of Khalil & Garzó (2014), Sec. IV.C: T1/T2 (top row), λ1 (middle) and λ2 (bottom) \
             against {} at φ = {} (columns), {}. Lines: the Enskog theory in the first Sonine approximation \
             (the paper's, eqs. (31)–(31.1))",
            symbolic(case.parameter().label()),
            preset.volume_fractions.iter().map(|p| p.to_string()).collect::<Vec<_>>().join(", "),
            preset
                .alphas
                .iter()
                .map(|&a| format!("α = {a} ({})", if dashed(a) { "blue, dashed" } else { "orange, solid" }))
                .collect::<Vec<_>>()
                .join(" and "),
        ),
        None if figure == Figure::Fig1 => {
            "The transient of the Fig. 1 mixture (m1/m2 = 10, φ = 0.00785, α = 0.9) from a \
             Maxwellian at T0: T1/T2, λ1, λ2 against the reduced noise strength ξ* (which grows as T falls). \
             Lines: the Enskog theory in the first Sonine approximation (blue)"
                .to_string()
        }
        None => "The transient of the Fig. 1 mixture (m1/m2 = 10, φ = 0.00785, α = 0.9) from a Maxwellian at T0: \
                 T/T0 against t/t0. Lines: the Enskog theory in the first Sonine approximation (blue)"
            .to_string(),
    };
    if has(Method::Sonine2) {
        s.push_str(", the second Sonine approximation (green; docs/beyond-sonine.md)");
    }
    if has(Method::SonineN) {
        s.push_str(&format!(
            ", the Sonine series to order K = {} with every bilinear term (black, thin; docs/beyond-sonine.md, Sec. 11)",
            crate::steady::DEFAULT_ORDER
        ));
    }
    if figure.case().is_none() && has(Method::SonineNonlinear) {
        s.push_str(", the non-linear first Sonine (purple)");
    }
    if figure.case().is_some() && has(Method::Maxwellian) {
        s.push_str(", and on T1/T2 the Maxwellian approximation λi = 0 (grey dotted)");
    }
    s.push_str(". ");
    let steady = figure.case().is_some();
    let mut sims = Vec::new();
    let size = |n: usize, r: usize, d: f64| format!("N = {n}, {r} replicas × {d} t0");
    if has(Method::DsmcExact) {
        sims.push(format!(
            "DSMC of the Enskog–Fokker–Planck equation with the exact bath, eq. (10) ({}; {})",
            if steady { symbol(Method::DsmcExact) } else { "filled orange circles" },
            size(dsmc.particles, dsmc.replicas, dsmc.duration)
        ));
    }
    if has(Method::Dsmc) {
        sims.push(format!(
            "DSMC with the MD kick of interval Δt = {} t0 ({}; MD's N)",
            preset.kick_dt,
            if steady { symbol(Method::Dsmc) } else { "open orange triangles" }
        ));
    }
    if has(Method::Md) {
        sims.push(format!(
            "event-driven MD with the same kick ({}; {})",
            if steady { symbol(Method::Md) } else { "open grey squares" },
            size(md.particles, md.replicas, md.duration)
        ));
    }
    if !sims.is_empty() {
        s.push_str("Simulations: ");
        s.push_str(&sims.join("; "));
        s.push_str(". Error bars: one standard error");
        if steady {
            s.push_str(" (symbols of one abscissa are set slightly apart so that their bars do not overlap)");
        } else {
            s.push_str(&format!(
                " (symbols at most one per {} % of the axis, the methods set slightly apart)",
                100.0 * TRANSIENT_SYMBOL_GAP
            ));
        }
        s.push('.');
    }
    s
}
