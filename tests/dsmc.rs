//! DSMC validation (filled below).
