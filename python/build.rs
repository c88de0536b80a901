//! Reads the version of the enskog crate (the repository root's Cargo.toml) so that `enskog.__version__` is the
//! crate's, and refuses to build when this package's version (the wheel's) has drifted from it. Also records a
//! hash of the crate's sources (`enskog._source_hash`), so the tests can tell a module built from other sources
//! than the checkout's (reinstall with `pip install ./python`) from a real difference with the CLI.

use std::path::{Path, PathBuf};

fn main() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let manifest = root.join("Cargo.toml");
    println!("cargo:rerun-if-changed={}", manifest.display());
    println!("cargo:rerun-if-changed={}", root.join("src").display());
    let own = env!("CARGO_PKG_VERSION");
    // Outside the repository (e.g. an unpacked source distribution) the root manifest may be elsewhere: then the
    // package's own version, which the repository keeps equal, is the crate's.
    let version = std::fs::read_to_string(&manifest).ok().and_then(|text| package_version(&text)).unwrap_or(own.into());
    if version != own {
        panic!("python/Cargo.toml has version {own} but the enskog crate has {version}: keep them equal");
    }
    println!("cargo:rustc-env=ENSKOG_VERSION={version}");
    let hash = source_hash(&root).map_or("unknown".to_string(), |h| format!("{h:016x}"));
    println!("cargo:rustc-env=ENSKOG_SOURCE_HASH={hash}");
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

/// FNV-1a (64 bit) over `Cargo.toml` and every file under `src/`, in sorted order of their '/'-separated paths
/// relative to `root`: for each, the path, a NUL, the contents, a NUL (python/tests/conftest.py computes the same).
fn source_hash(root: &Path) -> Option<u64> {
    let mut files = vec![("Cargo.toml".to_string(), root.join("Cargo.toml"))];
    walk(root, Path::new("src"), &mut files).ok()?;
    files.sort();
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |bytes: &[u8]| {
        for &b in bytes.iter().chain(&[0u8]) {
            h = (h ^ b as u64).wrapping_mul(0x0100_0000_01b3);
        }
    };
    for (name, path) in files {
        eat(name.as_bytes());
        eat(&std::fs::read(path).ok()?);
    }
    Some(h)
}

fn walk(root: &Path, dir: &Path, out: &mut Vec<(String, PathBuf)>) -> std::io::Result<()> {
    for entry in std::fs::read_dir(root.join(dir))? {
        let entry = entry?;
        let rel = dir.join(entry.file_name());
        if entry.file_type()?.is_dir() {
            walk(root, &rel, out)?;
        } else {
            let name = rel.components().map(|c| c.as_os_str().to_string_lossy()).collect::<Vec<_>>().join("/");
            out.push((name, root.join(&rel)));
        }
    }
    Ok(())
}
