//! `enskog reproduce`: Figs. 1-5 of Khalil & Garzó (2014) end to end, Sonine theory, Maxwellian, DSMC and MD
//! side by side, as independent jobs that scale out.
//!
//! Data flow: [`figure`] (figure definitions and the named settings of a [`Preset`]) -> [`figure::points`]
//! -> [`figure::jobs`] (point x method; seed `run::replica_seed(seed, [figure, point, method])`) -> shard
//! (job k of the list goes to shard k mod N) -> [`compute::compute`] (one job, one or more [`Row`]s) ->
//! [`store::write`] (one point file per job, atomic) -> [`store::merge`] (completeness, one fingerprint) ->
//! `report::reproduce` (CSV, JSON, figures, tables, decomposition). docs/reproduction.md.

pub mod compute;
pub mod figure;
pub mod store;

pub use compute::Row;
pub use figure::{Case, Figure, Job, Method, Point, Preset};

/// The jobs of shard `(i, n)` (1-based `i`): those at positions k with k mod n == i - 1.
pub fn shard(jobs: Vec<Job>, (i, n): (usize, usize)) -> Vec<Job> {
    jobs.into_iter().enumerate().filter(|(k, _)| k % n == i - 1).map(|(_, j)| j).collect()
}

/// xi* of eq. (15) [eq:15] of the transient mixture of Figs. 1-2 at temperature T (the abscissa of Fig. 1).
pub fn transient_xi_star(preset: &Preset, temperature: f64) -> crate::Result<f64> {
    let point = figure::points(Figure::Fig1, preset).remove(0);
    let model = figure::scene(&point, preset)?.to_model()?;
    let bath = model.bath.ok_or_else(|| crate::Error::Unsupported("the Fig. 1 scene has a bath".into()))?;
    Ok(bath.xi_star(&model.mixture, temperature))
}
