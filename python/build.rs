//! Reads the version of the enskog crate (the repository root's Cargo.toml) so that `enskog.__version__` is the
//! crate's, and refuses to build when this package's version (the wheel's) has drifted from it.

use std::path::Path;

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join("Cargo.toml");
    println!("cargo:rerun-if-changed={}", root.display());
    let own = env!("CARGO_PKG_VERSION");
    // Outside the repository (e.g. an unpacked source distribution) the root manifest may be elsewhere: then the
    // package's own version, which the repository keeps equal, is the crate's.
    let version = std::fs::read_to_string(&root).ok().and_then(|text| package_version(&text)).unwrap_or(own.into());
    if version != own {
        panic!("python/Cargo.toml has version {own} but the enskog crate has {version}: keep them equal");
    }
    println!("cargo:rustc-env=ENSKOG_VERSION={version}");
}

/// `version = "..."` of the `[package]` table.
fn package_version(text: &str) -> Option<String> {
    let mut in_package = false;
    for line in text.lines() {
        let line = line.trim();
        if line.starts_with('[') {
            in_package = line == "[package]";
        } else if in_package && let Some(rest) = line.strip_prefix("version") {
            let value = rest.trim_start().strip_prefix('=')?.trim();
            return Some(value.trim_matches('"').to_string());
        }
    }
    None
}
