//! Bit-exact checkpoints: positions, velocities, per-particle times and counters, integer cell coordinates,
//! the word position of every kick stream, the run counters and the samples so far. Floats are stored as
//! their IEEE-754 bits (little-endian), so a resumed run continues the same trajectory bit for bit.
