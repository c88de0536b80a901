//! CLI of enskog dsmc.
