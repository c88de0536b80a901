//! One DSMC replica: a [`State`], its own ChaCha8 stream (seeded by `run::replica_seed(seed, [r])`), and the
//! segment loop (one segment = one sampling interval) for the shared driver `run::drive`.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use super::bath_step::{Linear, rescale};
use super::collide::{Collider, Tally};
use super::lazy::{Lazy, Transition};
use super::observables::{Histogram, ReplicaOutput, SampleRecord};
use super::spec::{BathStep, Spec};
use super::state::{State, norm2};
use crate::error::{Error, Result};
use crate::observe::{Phases, add_scaled};
use crate::run::{Replica, replica_seed};

/// What one sampling interval hands the sample: its phases, the power sums the speed histogram scales by, and
/// how far before the interval's end its average belongs.
type Interval = (Phases, [[f64; 3]; 2], f64);

/// How the velocities are driven between collision steps.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Driver {
    /// Strang splitting with the exact OU step: half and full step factors.
    Exact { half: Linear, full: Linear },
    /// The MD kick after every collision step.
    Kick(Linear),
    /// No bath: rescale to this temperature after every collision step.
    Rescale(f64),
    /// The exact-in-time engine (`super::lazy`): the bath applied to each particle over its own elapsed
    /// time; `dt` is a bookkeeping window (exact bath) or the kick interval.
    Lazy,
}

/// The state of a running replica besides its output: velocities, speed bounds and its generator.
#[derive(Debug, Clone, PartialEq)]
pub struct Running {
    /// Velocities, species 0 then species 1, d components each.
    pub velocities: Vec<f64>,
    pub vmax2: [f64; 2],
    pub rng: ChaCha8Rng,
}

/// A replica in d = D dimensions.
#[derive(Debug, Clone)]
pub struct Engine<const D: usize> {
    spec: Spec,
    state: State<D>,
    rng: ChaCha8Rng,
    collider: Collider,
    driver: Driver,
    records: Vec<SampleRecord>,
    histogram: Histogram,
    tally: Tally,
    initial: [[f64; 3]; 2],
    /// The per-particle clocks and bounds of the lazy engine.
    lazy: Option<Lazy>,
}

impl<const D: usize> Engine<D> {
    /// Replica `index` of the run: Maxwellian start at `initial_temperature`.
    pub fn new(spec: &Spec, index: u64) -> Engine<D> {
        assert_eq!(spec.dimension, D, "engine dimension");
        let mut rng = ChaCha8Rng::seed_from_u64(replica_seed(spec.seed, &[index]));
        let mut state = State::maxwellian(spec.counts, spec.mass, spec.initial_temperature, &mut rng);
        let initial = state.peculiar_sums(spec.mass);
        let driver = match (spec.bath, spec.bath_step) {
            (None, _) => Driver::Rescale(spec.initial_temperature),
            (Some(b), BathStep::Split) => Driver::Exact {
                half: Linear::ornstein_uhlenbeck(&b, spec.mass, 0.5 * spec.dt),
                full: Linear::ornstein_uhlenbeck(&b, spec.mass, spec.dt),
            },
            (Some(b), BathStep::KickStep(noise)) => Driver::Kick(Linear::kick(&b, spec.mass, spec.dt, noise)),
            (Some(_), BathStep::Exact | BathStep::Kick(_)) => Driver::Lazy,
        };
        let lazy = Transition::of(spec).map(|tr| Lazy::new(spec, tr, &state, 0.0, 0));
        // Strang splitting starts with B(dt/2); every later bath step is a full one (two merged halves).
        if let Driver::Exact { half, .. } = driver {
            half.apply(&mut state, &mut rng);
        }
        Engine {
            spec: spec.clone(),
            state,
            rng,
            collider: Collider::new(spec),
            driver,
            records: Vec::with_capacity(spec.total_samples() as usize),
            histogram: Histogram::new(),
            tally: Tally::default(),
            initial,
            lazy,
        }
    }

    /// The current velocities.
    pub fn state(&self) -> &State<D> {
        &self.state
    }

    /// What the replica has produced so far (its samples, histograms and collision tally).
    fn output(&self) -> ReplicaOutput {
        ReplicaOutput {
            records: self.records.clone(),
            histogram: self.histogram.clone(),
            collisions: self.tally.collisions,
            candidates: self.tally.candidates,
            energy: self.tally.energy,
            initial: self.initial,
            bounds_stated: self.lazy.as_ref().map_or(0, |l| l.statements),
            bound_violations: self.lazy.as_ref().map_or(0, |l| l.violations),
        }
    }

    /// Everything a checkpoint needs to continue this replica bit for bit besides its output (at a sample
    /// boundary the speed classes are rebuilt by the next collision step, so they are not part of it).
    pub fn running(&self) -> Running {
        Running {
            velocities: self.state.v.iter().flatten().flatten().copied().collect(),
            vmax2: self.state.vmax2,
            rng: self.rng.clone(),
        }
    }

    /// What the replica has produced so far.
    pub fn output_so_far(&self) -> ReplicaOutput {
        self.output()
    }

    /// Replica `index` of the run continued from its output so far and its running state.
    pub fn restore(spec: &Spec, index: u64, out: ReplicaOutput, running: Running) -> Result<Engine<D>> {
        let n = spec.particles();
        if running.velocities.len() != n * D || out.records.len() as u64 > spec.total_samples() {
            return Err(Error::Unsupported(format!("the checkpoint of replica {index} does not fit the run")));
        }
        let mut e = Engine::new(spec, index);
        let (first, second) = running.velocities.split_at(spec.counts[0] * D);
        let unpack = |flat: &[f64]| flat.chunks_exact(D).map(|c| c.try_into().expect("D components")).collect();
        e.state = State { v: [unpack(first), unpack(second)], vmax2: running.vmax2 };
        e.rng = running.rng;
        e.tally = Tally { collisions: out.collisions, candidates: out.candidates, energy: out.energy };
        let done = out.records.len() as u64;
        if let Some(tr) = Transition::of(spec) {
            // At a sample boundary every particle is at the sample time with the kicks before it.
            let kicks = (done * spec.steps_per_sample).saturating_sub(1);
            let mut lazy = Lazy::new(spec, tr, &e.state, done as f64 * spec.sample_time(), kicks);
            lazy.statements = out.bounds_stated;
            lazy.violations = out.bound_violations;
            e.lazy = Some(lazy);
        }
        e.records = out.records;
        e.histogram = out.histogram;
        Ok(e)
    }

    /// One sampling interval: `steps_per_sample` steps, then a sample (`crate::observe`: centre-of-mass frame;
    /// with the kick, the cycle average of the interval's last kick interval; with the exact bath, the mean
    /// over the interval's steps at their symmetric points). The sample is labelled with the time its average
    /// belongs to.
    /// The exact bath, Strang-split: the mean over the steps at their symmetric points.
    fn strang_interval(&mut self, half: Linear, full: Linear, seg: &mut Tally) -> Interval {
        let k = self.spec.steps_per_sample;
        let dt = self.spec.dt;
        let mass = self.spec.mass;
        // The state enters after a full bath step (or the initial half step); each step is C(dt)
        // then B(dt) = B(dt/2) B(dt/2), sampled in between (the end of a Strang step). The last step
        // of the interval applies its two halves separately so that the speed histogram sees the
        // symmetric point itself.
        let mut acc = [[0.0; 3]; 2];
        let mut last = [[0.0; 3]; 2];
        for step in 0..k {
            seg.add(&self.collider.advance(&mut self.state, &mut self.rng, dt));
            let p = if step + 1 < k {
                full.apply_sampled(&mut self.state, &mut self.rng, &half, mass)
            } else {
                let p = half.apply_sampled(&mut self.state, &mut self.rng, &half, mass);
                last = p;
                p
            };
            for s in 0..2 {
                add_scaled(&mut acc[s], &p[s], 1.0 / k as f64);
            }
        }
        (Phases::instant(acc.to_vec()), last, 0.5 * (k - 1) as f64 * dt)
    }

    /// The kick after every collision step: the cycle average of the last kick interval.
    fn kick_step_interval(&mut self, kick: Linear, seg: &mut Tally) -> Interval {
        let k = self.spec.steps_per_sample;
        let dt = self.spec.dt;
        let mass = self.spec.mass;
        let mut post = [[0.0; 3]; 2];
        for step in 0..k {
            if step + 1 == k {
                post = self.state.peculiar_sums(mass);
            }
            seg.add(&self.collider.advance(&mut self.state, &mut self.rng, dt));
            if step + 1 < k {
                kick.apply(&mut self.state, &mut self.rng);
            }
        }
        let pre = self.state.peculiar_sums(mass);
        (Phases::trapezoid(post.to_vec(), pre.to_vec()), pre, 0.5 * dt)
    }

    /// The exact-in-time engine: every particle advanced to the sample time (the kick: both ends of the last kick cycle).
    fn lazy_interval(&mut self, seg: &mut Tally) -> Interval {
        let k = self.spec.steps_per_sample;
        let dt = self.spec.dt;
        let mass = self.spec.mass;
        let lazy = self.lazy.as_mut().expect("the lazy engine has its bookkeeping");
        let index = self.records.len() as u64;
        let start = index as f64 * self.spec.sample_time();
        let end = (index + 1) as f64 * self.spec.sample_time();
        let window = |w: u64| if w == k { end } else { start + w as f64 * dt };
        // Kicks are at the times j dt, j >= 1; window w of this interval starts at kick index
        // index k + w (the kick at the interval's start is the one after the last sample).
        let kick0 = index * k;
        match lazy.transition {
            Transition::OrnsteinUhlenbeck { .. } => {
                for w in 0..k {
                    seg.add(&lazy.collide(&self.collider, &mut self.state, &mut self.rng, window(w), window(w + 1), 0));
                }
                lazy.sweep(&mut self.state, end, 0, &mut self.rng);
                let now = self.state.peculiar_sums(mass);
                (Phases::instant(now.to_vec()), now, 0.0)
            }
            Transition::Kick { .. } => {
                for w in 0..k - 1 {
                    seg.add(&lazy.collide(
                        &self.collider,
                        &mut self.state,
                        &mut self.rng,
                        window(w),
                        window(w + 1),
                        kick0 + w,
                    ));
                }
                // Just after the kick that opens the interval's last kick cycle, and just before the
                // one that closes it (that kick is applied lazily after the sample).
                lazy.sweep(&mut self.state, window(k - 1), kick0 + k - 1, &mut self.rng);
                let post = self.state.peculiar_sums(mass);
                seg.add(&lazy.collide(
                    &self.collider,
                    &mut self.state,
                    &mut self.rng,
                    window(k - 1),
                    end,
                    kick0 + k - 1,
                ));
                lazy.sweep(&mut self.state, end, kick0 + k - 1, &mut self.rng);
                let pre = self.state.peculiar_sums(mass);
                (Phases::trapezoid(post.to_vec(), pre.to_vec()), pre, 0.5 * dt)
            }
        }
    }

    /// No bath: rescaled after every step; the steps' zeta_s dt go to `zeta_steps`.
    fn rescale_interval(&mut self, target: f64, zeta_steps: &mut [f64; 2], seg: &mut Tally) -> Interval {
        let k = self.spec.steps_per_sample;
        let dt = self.spec.dt;
        let mass = self.spec.mass;
        for _ in 0..k {
            let before = [sum_v2(&self.state.v[0]), sum_v2(&self.state.v[1])];
            let t = self.collider.advance(&mut self.state, &mut self.rng, dt);
            // T decays inside the step and the collision rate with it (rate ~ T^{1/2}): each step's
            // zeta_s dt = -Delta S_s / S_s (S_s = sum |v|^2 ~ T_s, at the middle of the step) is reduced
            // with v0 at the step's middle temperature, stored as zeta_s dt (T_target / T_mid)^{1/2}.
            let mid = [before[0] + 0.5 * t.energy[0], before[1] + 0.5 * t.energy[1]];
            let e_start = mass[0] * before[0] + mass[1] * before[1];
            let e_mid = mass[0] * mid[0] + mass[1] * mid[1];
            let speed = if e_mid > 0.0 { (e_start / e_mid).sqrt() } else { 0.0 };
            for s in 0..2 {
                if mid[s] > 0.0 {
                    zeta_steps[s] -= t.energy[s] / mid[s] * speed;
                }
            }
            seg.add(&t);
            rescale(&mut self.state, mass, target);
        }
        let now = self.state.peculiar_sums(mass);
        (Phases::instant(now.to_vec()), now, 0.0)
    }

    fn segment(&mut self) -> Result<()> {
        let mut seg = Tally::default();
        let mut zeta_steps = [0.0; 2];
        // (the sample's phases, the power sums of the state the speed histogram sees, label before the end)
        let (phases, scale, offset) = match self.driver {
            Driver::Exact { half, full } => self.strang_interval(half, full, &mut seg),
            Driver::Kick(kick) => self.kick_step_interval(kick, &mut seg),
            Driver::Lazy => self.lazy_interval(&mut seg),
            Driver::Rescale(target) => self.rescale_interval(target, &mut zeta_steps, &mut seg),
        };
        if !self.state.is_finite() {
            return Err(Error::Numerical {
                method: "dsmc",
                reason: format!("a velocity became non-finite at sample {}", self.records.len() + 1),
            });
        }
        let index = self.records.len() as u64 + 1;
        let pair = |v: &[[f64; 3]]| [v[0], v[1]];
        let record = SampleRecord {
            time: index as f64 * self.spec.sample_time() - offset,
            sums: pair(&phases.mean),
            pre_kick: pair(&phases.pre_kick),
            post_kick: pair(&phases.post_kick),
            energy: seg.energy,
            zeta_steps,
            collisions: seg.collisions,
        };
        if index > self.spec.equilibration_samples {
            self.histogram.add(&self.state.v, &scale);
        }
        self.records.push(record);
        self.tally.add(&seg);
        // The kick that closes the kick interval comes after the sample, as in `enskog md`.
        match self.driver {
            Driver::Kick(kick) => kick.apply(&mut self.state, &mut self.rng),
            // The second half of the interval's last bath step.
            Driver::Exact { half, .. } => half.apply(&mut self.state, &mut self.rng),
            Driver::Rescale(_) | Driver::Lazy => {}
        }
        Ok(())
    }
}

fn sum_v2<const D: usize>(v: &[[f64; D]]) -> f64 {
    v.iter().map(norm2).sum()
}

impl<const D: usize> Replica for Engine<D> {
    type Output = ReplicaOutput;

    fn advance(&mut self) -> Result<bool> {
        self.segment()?;
        Ok(self.records.len() as u64 >= self.spec.total_samples())
    }

    fn work_done(&self) -> u64 {
        self.records.len() as u64
    }

    fn complete(&self) -> bool {
        self.records.len() as u64 >= self.spec.total_samples()
    }

    fn finish(self) -> Result<ReplicaOutput> {
        Ok(self.output())
    }
}

/// A replica of any supported dimension (one monomorphised engine per d).
#[derive(Debug, Clone)]
pub enum AnyEngine {
    D2(Engine<2>),
    D3(Engine<3>),
    D4(Engine<4>),
    D5(Engine<5>),
    D6(Engine<6>),
    D7(Engine<7>),
    D8(Engine<8>),
}

macro_rules! each {
    ($self:expr, $e:ident => $body:expr) => {
        match $self {
            AnyEngine::D2($e) => $body,
            AnyEngine::D3($e) => $body,
            AnyEngine::D4($e) => $body,
            AnyEngine::D5($e) => $body,
            AnyEngine::D6($e) => $body,
            AnyEngine::D7($e) => $body,
            AnyEngine::D8($e) => $body,
        }
    };
}

impl AnyEngine {
    /// Replica `index` of the run described by `spec`.
    pub fn new(spec: &Spec, index: u64) -> Result<AnyEngine> {
        Ok(match spec.dimension {
            2 => AnyEngine::D2(Engine::new(spec, index)),
            3 => AnyEngine::D3(Engine::new(spec, index)),
            4 => AnyEngine::D4(Engine::new(spec, index)),
            5 => AnyEngine::D5(Engine::new(spec, index)),
            6 => AnyEngine::D6(Engine::new(spec, index)),
            7 => AnyEngine::D7(Engine::new(spec, index)),
            8 => AnyEngine::D8(Engine::new(spec, index)),
            d => return Err(Error::field("dimension", format!("DSMC supports 2 <= d <= 8, got {d}"))),
        })
    }
}

impl AnyEngine {
    /// See [`Engine::running`].
    pub fn running(&self) -> Running {
        each!(self, e => e.running())
    }

    /// See [`Engine::output_so_far`].
    pub fn output_so_far(&self) -> ReplicaOutput {
        each!(self, e => e.output_so_far())
    }

    /// See [`Engine::restore`].
    pub fn restore(spec: &Spec, index: u64, out: ReplicaOutput, running: Running) -> Result<AnyEngine> {
        Ok(match spec.dimension {
            2 => AnyEngine::D2(Engine::restore(spec, index, out, running)?),
            3 => AnyEngine::D3(Engine::restore(spec, index, out, running)?),
            4 => AnyEngine::D4(Engine::restore(spec, index, out, running)?),
            5 => AnyEngine::D5(Engine::restore(spec, index, out, running)?),
            6 => AnyEngine::D6(Engine::restore(spec, index, out, running)?),
            7 => AnyEngine::D7(Engine::restore(spec, index, out, running)?),
            8 => AnyEngine::D8(Engine::restore(spec, index, out, running)?),
            d => return Err(Error::field("dimension", format!("DSMC supports 2 <= d <= 8, got {d}"))),
        })
    }
}

impl Replica for AnyEngine {
    type Output = ReplicaOutput;

    fn advance(&mut self) -> Result<bool> {
        each!(self, e => e.advance())
    }

    fn work_done(&self) -> u64 {
        each!(self, e => e.work_done())
    }

    fn complete(&self) -> bool {
        each!(self, e => e.complete())
    }

    fn finish(self) -> Result<ReplicaOutput> {
        each!(self, e => e.finish())
    }
}
