//! The random streams of one MD replica: one ChaCha8 key per (seed, replica) from [`run::replica_seed`] (the
//! seeding every stochastic method of the crate shares), stream 0 for the initial condition and stream k + 1
//! for kick chunk k.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

use crate::run;

/// The ChaCha8 generator of (seed, replica, stream).
pub fn replica_rng(seed: u64, replica: u64, stream: u64) -> ChaCha8Rng {
    let mut r = ChaCha8Rng::seed_from_u64(run::replica_seed(seed, &[replica]));
    r.set_stream(stream);
    r
}
