//! The figures of Sec. IV of Khalil & Garzó (2014) as data: which scenes (case, phi, alpha, abscissa) each
//! figure needs, and every assumption the paper leaves open as a named setting of a [`Preset`].
//!
//! Figs. 1-2: the transient of the Fig. 1 mixture (phi = 0.00785, phi1 = phi2, sigma1 = sigma2 = 0.01 sigma0,
//! m1/m2 = 10, alpha = 0.9, the bath of eq. (35) [eq:35]). Figs. 3-5: the steady state of cases I-III
//! (Sec. IV.C: m1/m2, sigma1/sigma2, phi1/phi2 swept with the other two ratios 1), at phi in
//! {0.00785, 0.1, 0.2} (columns) and alpha in {0.8, 0.9}.

use serde::Serialize;

use crate::error::{Error, Result};
use crate::named::named_enum;
use crate::pair_correlation::ContactModel;
use crate::scene::{BathRecord, ContactRecord, NoiseKind, RestitutionRecord, Scene, SpeciesRecord};
use crate::steady::Approximation;
use crate::sweep::Parameter;

named_enum! {
    /// A figure of the paper. The discriminant is the figure's component of every seed path.
    pub enum Figure as "figure" {
        Fig1 = 1 => "fig1",
        Fig2 = 2 => "fig2",
        Fig3 = 3 => "fig3",
        Fig4 = 4 => "fig4",
        Fig5 = 5 => "fig5",
    }
}

impl Figure {
    /// 1..5, the figure's component of every seed path.
    pub fn seed_component(&self) -> u64 {
        self.discriminant()
    }

    /// `fig1`..`fig5`, or `all`.
    pub fn parse_list(s: &str) -> Result<Vec<Figure>> {
        if s == "all" {
            return Ok(Figure::ALL.to_vec());
        }
        Figure::from_name(s)
            .map(|f| vec![f])
            .ok_or_else(|| Error::field("FIG", format!("unknown figure `{s}` ({} | all)", Figure::NAMES.join(" | "))))
    }

    /// The steady-state case of Figs. 3-5 (`None` for the transient Figs. 1-2).
    pub fn case(&self) -> Option<Case> {
        match self {
            Figure::Fig3 => Some(Case::I),
            Figure::Fig4 => Some(Case::II),
            Figure::Fig5 => Some(Case::III),
            Figure::Fig1 | Figure::Fig2 => None,
        }
    }
}

named_enum! {
    /// The three steady-state cases of Sec. IV.C.
    pub enum Case as "case" {
        /// x = m1/m2 at sigma1/sigma2 = phi1/phi2 = 1 (Fig. 3).
        I = 1 => "I",
        /// x = sigma1/sigma2 at m1/m2 = phi1/phi2 = 1 (Fig. 4).
        II = 2 => "II",
        /// x = phi1/phi2 at m1/m2 = sigma1/sigma2 = 1 (Fig. 5). With both ratios 1 the two species are
        /// mechanically identical: T1/T2 = 1 and lambda1 = lambda2 for every composition (a finding,
        /// docs/reproduction.md).
        III = 3 => "III",
    }
}

impl Case {
    /// The swept parameter of the case.
    pub fn parameter(&self) -> Parameter {
        match self {
            Case::I => Parameter::MassRatio,
            Case::II => Parameter::SizeRatio,
            Case::III => Parameter::Composition,
        }
    }
}

named_enum! {
    /// How a point is computed. The discriminant is the method's component of every seed path; the derived
    /// order (by discriminant) is the order of the jobs of a point and of the rows of a merged figure.
    /// Reading also accepts `dsmcexact` and `soninenonlinear`, the spellings of the job and request in point
    /// files of earlier versions.
    pub enum Method as "method" {
        /// First Sonine approximation (eqs. (31) [eq:31], (31.1) [eq:31.1]); for Figs. 1-2 the transient eqs.
        /// (21) [eq:21], (28) [eq:28].
        Theory = 1 => "theory",
        /// lambda_i = 0 (steady state only).
        Maxwellian = 2 => "maxwellian",
        /// DSMC of the Enskog-Fokker-Planck equation with the MD kick (same Delta t as MD).
        Dsmc = 3 => "dsmc",
        /// Event-driven MD.
        Md = 4 => "md",
        /// DSMC with the exact Ornstein-Uhlenbeck step of eq. (10) [eq:10] (no kick bias): the reference of
        /// the Sonine error. `dsmc` - `dsmc-exact` is the kick-interval effect.
        DsmcExact = 5 => "dsmc-exact" or legacy "dsmcexact",
        /// First Sonine without linearisation in lambda_i (`steady::Approximation::SonineNonlinear`,
        /// docs/beyond-sonine.md, Sec. 1); for Figs. 1-2 the same closure in the transient
        /// (`transient::run_with`).
        SonineNonlinear = 6 => "sonine-nonlinear" or legacy "soninenonlinear",
        /// Second Sonine, unknowns a3_1, a3_2 in addition (`steady::Approximation::Sonine2`,
        /// docs/beyond-sonine.md); for Figs. 1-2 the transient with a3_i(0) = 0.
        Sonine2 = 7 => "sonine2",
        /// The Sonine series to the default order K (`steady::Approximation::SonineN`, `steady::DEFAULT_ORDER`;
        /// docs/beyond-sonine.md, Sec. 11), every bilinear collision term kept; for Figs. 1-2 its transient with
        /// a_3..a_K(0) = 0.
        SonineN = 8 => "sonine-n",
    }
}

impl Method {
    /// The approximation of a theory method (`None` for the simulations).
    pub fn approximation(&self) -> Option<Approximation> {
        match self {
            Method::Theory => Some(Approximation::Sonine),
            Method::Maxwellian => Some(Approximation::Maxwellian),
            Method::SonineNonlinear => Some(Approximation::SonineNonlinear),
            Method::Sonine2 => Some(Approximation::Sonine2),
            Method::SonineN => Some(Approximation::SonineN),
            Method::Dsmc | Method::DsmcExact | Method::Md => None,
        }
    }
    /// The method's component of every seed path (its discriminant).
    pub fn seed_component(&self) -> u64 {
        self.discriminant()
    }
    pub fn is_simulation(&self) -> bool {
        matches!(self, Method::Dsmc | Method::DsmcExact | Method::Md)
    }
    /// The methods of a request: sorted, each once.
    pub fn request(methods: &[Method]) -> Vec<Method> {
        let mut out = methods.to_vec();
        out.sort();
        out.dedup();
        out
    }
}

named_enum! {
    /// The named settings of [`Preset::of`].
    pub enum PresetName as "preset" {
        /// All figures in minutes.
        Quick = 1 => "quick",
        /// The paper's precision: N = 8000, long runs.
        Paper = 2 => "paper",
        /// For the tests: seconds, not minutes; the same code paths.
        Tiny = 3 => "tiny",
    }
}

/// Changes whenever a method computes something else from the same settings, so that `merge` refuses point
/// files of an older computation (part of [`Preset::fingerprint`]).
/// 2: MD in the bath's rest frame, DSMC with the kick at MD's particle number.
/// 3: MD and DSMC measure through `crate::observe` (centre-of-mass frame with its finite-N correction, kick-cycle
/// averages, pooled-mean cumulants).
/// 4: DSMC on the exact-in-time engine (`dsmc`: the kick composed at MD's kick times; `dsmc-exact`: the exact
/// Ornstein-Uhlenbeck transition, no time step); the paper preset's case III simulated at 0.25, 1, 4 only.
/// Engine changes that keep the sampled law (the MD cell size and renumbering schedule of 2026-12-15) change
/// trajectories in rounding only; their points are samples of the same quantity and still merge.
pub const METHODS_REVISION: &str = "4";

/// Size of the runs of one stochastic method (times in t0).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RunSize {
    pub particles: usize,
    pub replicas: usize,
    pub equilibration: f64,
    pub duration: f64,
    pub sample_every: f64,
}

/// The abscissa of one case: the theory line and the simulated values.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Abscissa {
    /// Theory line from..to (both ends included).
    pub from: f64,
    pub to: f64,
    pub line_points: usize,
    /// Where the simulations (and the theory, for the decomposition) are evaluated.
    pub simulated: Vec<f64>,
}

/// Every setting of a reproduction; its fingerprint is stored in every point file.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Preset {
    pub name: PresetName,
    /// Base of every seed: point seed = `run::replica_seed(seed, [figure, point, method])`.
    pub seed: u64,
    /// sigma_i (in sigma0) at phi = 0.00785: the paper's 0.01 (caption of Fig. 1).
    pub sigma_dilute: f64,
    /// sigma_2 (in sigma0) at phi = 0.1, 0.2: not given by the paper; sigma0 = 1 here (scenes/md-dense.toml).
    /// The reduced bath parameters xi*, gamma* depend on it through n sigma^{d-1}.
    pub sigma_dense: f64,
    /// The bath of eq. (35) [eq:35]: gamma_b, xi_b^2, beta, lambda.
    pub bath: [f64; 4],
    /// Kick interval Delta t of eq. (5) [eq:5], in t0, for MD and DSMC alike (the paper does not give it).
    pub kick_dt: f64,
    pub noise: NoiseKind,
    pub volume_fractions: Vec<f64>,
    pub alphas: Vec<f64>,
    /// Cases I, II, III (the paper's abscissa ranges are read off its figures: not stated in the text).
    pub abscissae: [Abscissa; 3],
    pub md: RunSize,
    pub dsmc: RunSize,
    /// Figs. 1-2: simulated time from the Maxwellian start at T0 (equilibration = 0), sample interval.
    pub transient_md: RunSize,
    pub transient_dsmc: RunSize,
}

impl Preset {
    /// The preset of a name (`quick`, `paper`, `tiny`), or an error naming `--preset`.
    pub fn named(name: &str) -> Result<Preset> {
        name.parse().map(Preset::of).map_err(|e: String| Error::field("preset", e))
    }

    /// The settings of a named preset.
    pub fn of(name: PresetName) -> Preset {
        let cases = |sim: [Vec<f64>; 3], line: usize| {
            let [a, b, c] = sim;
            [
                Abscissa { from: 1.0, to: 10.0, line_points: line, simulated: a },
                Abscissa { from: 1.0, to: 2.5, line_points: line, simulated: b },
                Abscissa { from: 0.25, to: 4.0, line_points: line, simulated: c },
            ]
        };
        let base = |name, abscissae, md, dsmc, tmd, tdsmc| Preset {
            name,
            seed: 2014,
            sigma_dilute: 0.01,
            sigma_dense: 1.0,
            bath: [0.1, 0.2, 1.0, 2.0],
            kick_dt: 0.01,
            noise: NoiseKind::Gaussian,
            volume_fractions: vec![0.00785, 0.1, 0.2],
            alphas: vec![0.8, 0.9],
            abscissae,
            md,
            dsmc,
            transient_md: tmd,
            transient_dsmc: tdsmc,
        };
        let size = |particles, replicas, equilibration, duration, sample_every| RunSize {
            particles,
            replicas,
            equilibration,
            duration,
            sample_every,
        };
        match name {
            PresetName::Quick => base(
                name,
                cases([vec![2.0, 5.0, 10.0], vec![1.25, 1.5, 2.0], vec![0.5, 2.0]], 19),
                size(500, 4, 50.0, 100.0, 1.0),
                size(2000, 2, 50.0, 300.0, 1.0),
                size(500, 4, 0.0, 100.0, 1.0),
                size(4000, 4, 0.0, 100.0, 1.0),
            )
            .with_kick_dt(0.05),
            PresetName::Paper => base(
                name,
                cases(
                    [
                        vec![1.5, 2.0, 3.0, 4.0, 6.0, 8.0, 10.0],
                        vec![1.25, 1.5, 1.75, 2.0, 2.25, 2.5],
                        // Case III has m1 = m2, sigma1 = sigma2: one mechanical species at every composition,
                        // so its simulations sample one state; the two ends and the middle test the flat line.
                        vec![0.25, 1.0, 4.0],
                    ],
                    46,
                ),
                // Sized from the quick preset's measured errors (docs/reproduction.md): N R D = 27 x quick's
                // for a 95 % half-width <= 0.002 on T1/T2 (<= 0.003 on lambda_i needs 18 x).
                size(8000, 20, 100.0, 100.0, 1.0),
                size(10000, 8, 100.0, 300.0, 1.0),
                size(8000, 20, 0.0, 100.0, 1.0),
                size(10000, 20, 0.0, 100.0, 1.0),
            )
            // The cycle-averaged kick bias on T1/T2 measured at the Fig. 1 state: -0.0001 +- 0.0006 at 0.02 t0,
            // -0.0002 +- 0.0005 at 0.05 t0 (docs/observables.md); the preset's dense states (sigma = 1) have
            // weaker kicks than Fig. 1 (T closer to T_bath). 0.02 t0 keeps the bound KICK_RATIO_BIAS x epsilon
            // (7e-4) below the preset's error bars at half the kicks of 0.01 t0.
            .with_kick_dt(0.02),
            PresetName::Tiny => {
                let mut p = base(
                    name,
                    cases([vec![4.0], vec![2.0], vec![2.0]], 3),
                    size(100, 2, 5.0, 10.0, 1.0),
                    size(200, 2, 5.0, 10.0, 1.0),
                    size(100, 2, 0.0, 5.0, 1.0),
                    size(200, 2, 0.0, 5.0, 1.0),
                );
                p.volume_fractions = vec![0.00785, 0.2];
                p.alphas = vec![0.9];
                p.kick_dt = 0.05;
                p
            }
        }
    }

    fn with_kick_dt(mut self, dt: f64) -> Preset {
        self.kick_dt = dt;
        self
    }

    /// FNV-1a 64 of the settings' JSON: equal fingerprints = the same reproduction.
    pub fn fingerprint(&self) -> String {
        let json = serde_json::to_string(self).unwrap_or_default();
        let h =
            crate::codec::fnv1a(json.bytes().chain(env!("CARGO_PKG_VERSION").bytes()).chain(METHODS_REVISION.bytes()));
        format!("{h:016x}")
    }

    /// The abscissa of a case.
    pub fn abscissa(&self, case: Case) -> &Abscissa {
        match case {
            Case::I => &self.abscissae[0],
            Case::II => &self.abscissae[1],
            Case::III => &self.abscissae[2],
        }
    }

    /// The theory line of a case joined with its simulated values, sorted.
    pub fn line(&self, case: Case) -> Vec<f64> {
        let a = self.abscissa(case);
        let n = a.line_points.max(2);
        let mut v: Vec<f64> = (0..n)
            .map(|k| a.from + (a.to - a.from) * k as f64 / (n - 1) as f64)
            .chain(a.simulated.iter().copied())
            .collect();
        v.sort_by(f64::total_cmp);
        v.dedup_by(|a, b| (*a - *b).abs() < 1e-12);
        v
    }
}

/// One point of a figure: (figure, case, phi, alpha, parameter, x); `index` is its position in the figure's
/// list (the seed path component), independent of the methods asked for.
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Point {
    pub figure: Figure,
    pub index: usize,
    pub case: Option<Case>,
    pub phi: f64,
    pub alpha: f64,
    /// Parameter label (`m1/m2`, `sigma1/sigma2`, `phi1/phi2`, or `t/t0` for Figs. 1-2).
    pub parameter: String,
    /// The parameter's value (`NaN`-free; 0 for the transient, whose rows carry t/t0).
    pub x: f64,
    /// Simulated (DSMC, MD) as well as theory, or theory line only.
    pub simulated: bool,
}

/// One job: a point and a method.
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Job {
    pub point: Point,
    pub method: Method,
}

impl Job {
    /// Seed of the job: `run::replica_seed(preset.seed, [figure, point, method])`; replica r of the job uses
    /// the engine's own derivation from it (DSMC: `replica_seed(seed, [r])`, MD: its replica key).
    pub fn seed(&self, preset: &Preset) -> u64 {
        crate::run::replica_seed(
            preset.seed,
            &[self.point.figure.seed_component(), self.point.index as u64, self.method.seed_component()],
        )
    }
    /// File stem of the point file.
    pub fn stem(&self) -> String {
        format!("{}-{:04}-{}", self.point.figure.name(), self.point.index, self.method.name())
    }
}

/// The points of a figure.
pub fn points(figure: Figure, preset: &Preset) -> Vec<Point> {
    match figure.case() {
        None => vec![Point {
            figure,
            index: 0,
            case: None,
            phi: 0.00785,
            alpha: 0.9,
            parameter: "t/t0".into(),
            x: 0.0,
            simulated: true,
        }],
        Some(case) => {
            let sim = &preset.abscissa(case).simulated;
            let mut out = Vec::new();
            for &phi in &preset.volume_fractions {
                for &alpha in &preset.alphas {
                    for x in preset.line(case) {
                        out.push(Point {
                            figure,
                            index: out.len(),
                            case: Some(case),
                            phi,
                            alpha,
                            parameter: case.parameter().label().to_string(),
                            x,
                            simulated: sim.iter().any(|s| (s - x).abs() < 1e-12),
                        });
                    }
                }
            }
            out
        }
    }
}

/// The methods that apply to a point (the Maxwellian is a steady-state approximation only; DSMC and MD
/// only at the simulated abscissae).
pub fn applies(point: &Point, method: Method) -> bool {
    match method {
        Method::Theory | Method::SonineNonlinear | Method::Sonine2 | Method::SonineN => true,
        Method::Maxwellian => point.case.is_some(),
        Method::Dsmc | Method::DsmcExact | Method::Md => point.simulated,
    }
}

/// Every job of `figures` for `methods`, in a fixed order (figure, point, method).
pub fn jobs(figures: &[Figure], methods: &[Method], preset: &Preset) -> Vec<Job> {
    let mut out = Vec::new();
    for &f in figures {
        for p in points(f, preset) {
            for &m in methods {
                if applies(&p, m) {
                    out.push(Job { point: p.clone(), method: m });
                }
            }
        }
    }
    out
}

/// The scene of a point (without `[md]`/`[dsmc]` tables): two species of mass 1 and diameter sigma (sigma
/// of the preset's dilute or dense states) with equal volume shares, the preset's bath, the point's phi and
/// alpha; Figs. 1-2 set m1 = 10, Figs. 3-5 set their case's parameter to x with `sweep::Parameter::apply`.
pub fn scene(point: &Point, preset: &Preset) -> Result<Scene> {
    let dilute = point.phi < 0.05;
    let sigma = if dilute { preset.sigma_dilute } else { preset.sigma_dense };
    let [gamma_b, xi_b2, beta, lambda] = preset.bath;
    let species = |mass| SpeciesRecord { mass, diameter: sigma, volume_share: Some(0.5), mole_fraction: None };
    let base = Scene {
        dimension: 3,
        volume_fraction: point.phi,
        species: vec![species(if point.case.is_none() { 10.0 } else { 1.0 }), species(1.0)],
        restitution: RestitutionRecord { alpha: Some(point.alpha), a11: None, a22: None, a12: None },
        bath: Some(BathRecord { gamma_b, xi_b2, beta, lambda }),
        contact: Some(ContactRecord { model: ContactModel::Bmcsl }),
        md: None,
        dsmc: None,
    };
    match point.case {
        None => Ok(base),
        Some(case) => case.parameter().apply(&base, point.x),
    }
}

/// The scene file (TOML) of a point: what `enskog steady FILE` reads to give the theory rows of this point.
pub fn scene_toml(point: &Point, preset: &Preset) -> Result<String> {
    toml::to_string(&scene(point, preset)?).map_err(|e| Error::Unsupported(format!("scene of a point: {e}")))
}

/// `I/N` with 1 <= I <= N.
pub fn parse_shard(s: &str) -> Result<(usize, usize)> {
    let bad = || Error::field("shard", format!("must be I/N with 1 <= I <= N, got `{s}`"));
    let (i, n) = s.split_once('/').ok_or_else(bad)?;
    let i: usize = i.trim().parse().map_err(|_| bad())?;
    let n: usize = n.trim().parse().map_err(|_| bad())?;
    if n == 0 || i == 0 || i > n {
        return Err(bad());
    }
    Ok((i, n))
}
