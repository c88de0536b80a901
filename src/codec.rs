//! The binary encoding of checkpoints and the fingerprints of settings: little-endian 64-bit words (floats as
//! their bit patterns, so a resumed run continues bit for bit), the FNV-1a hash, the one checkpoint frame
//! ([`seal`] / [`open`]: magic, run fingerprint, length-prefixed parts, checksum) and the one atomic file write
//! ([`write_atomic`]). Shared by the MD and DSMC checkpoints and the figure pipeline; each owner writes its own
//! layout inside the parts.

use std::path::Path;

use crate::error::{Error, Result};

/// FNV-1a (64-bit) of a byte stream: a cheap, stable fingerprint of a settings text (not cryptographic).
pub fn fnv1a(bytes: impl IntoIterator<Item = u8>) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    h
}

/// Appends little-endian words.
#[derive(Debug, Default)]
pub struct Writer(pub Vec<u8>);

impl Writer {
    pub fn u64(&mut self, v: u64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    pub fn f64(&mut self, v: f64) {
        self.u64(v.to_bits());
    }
    /// Length, then the values.
    pub fn f64s(&mut self, v: &[f64]) {
        self.u64(v.len() as u64);
        v.iter().for_each(|x| self.f64(*x));
    }
}

/// Reads what [`Writer`] wrote; every failure is an error naming the file (`path`).
#[derive(Debug)]
pub struct Reader<'a> {
    pub bytes: &'a [u8],
    /// Byte offset of the next word.
    pub at: usize,
    pub path: String,
}

impl<'a> Reader<'a> {
    pub fn new(bytes: &'a [u8], path: impl Into<String>) -> Reader<'a> {
        Reader { bytes, at: 0, path: path.into() }
    }
    /// The error for a corrupt or truncated file.
    pub fn bad(&self, what: &str) -> Error {
        Error::Corrupt { path: self.path.clone(), reason: format!("corrupt or truncated ({what})") }
    }
    /// The next `n` raw bytes.
    pub fn take(&mut self, n: usize) -> Result<&'a [u8]> {
        let s = self.bytes.get(self.at..self.at + n).ok_or_else(|| self.bad("unexpected end"))?;
        self.at += n;
        Ok(s)
    }
    pub fn u64(&mut self) -> Result<u64> {
        Ok(u64::from_le_bytes(self.take(8)?.try_into().expect("eight bytes")))
    }
    pub fn f64(&mut self) -> Result<f64> {
        self.u64().map(f64::from_bits)
    }
    /// A length word (a count of items of at least one byte each), refused above `max` or above the bytes
    /// left (a corrupt length must not allocate).
    pub fn len(&mut self, max: u64) -> Result<usize> {
        let n = self.u64()?;
        if n > max || n > (self.bytes.len() - self.at) as u64 {
            Err(self.bad("implausible length"))
        } else {
            Ok(n as usize)
        }
    }
    /// What [`Writer::f64s`] wrote (at most 2^32 values).
    pub fn f64s(&mut self) -> Result<Vec<f64>> {
        let n = self.len(1 << 32)?;
        (0..n).map(|_| self.f64()).collect()
    }
    /// Whether every byte was read.
    pub fn done(&self) -> bool {
        self.at == self.bytes.len()
    }
}

/// A checkpoint file: `magic`, the run's `fingerprint`, the number of parts, each part length-prefixed, and
/// the FNV-1a checksum of every byte before it (so a flipped or lost byte is an error, never a wrong state).
pub fn seal(magic: &[u8; 8], fingerprint: u64, parts: &[Vec<u8>]) -> Vec<u8> {
    let mut w = Writer::default();
    w.0.extend_from_slice(magic);
    w.u64(fingerprint);
    w.u64(parts.len() as u64);
    for p in parts {
        w.u64(p.len() as u64);
        w.0.extend_from_slice(p);
    }
    let sum = fnv1a(w.0.iter().copied());
    w.u64(sum);
    w.0
}

/// The parts of a file written by [`seal`], each as a reader of its own bytes, after checking the magic
/// (`kind` names the expected file in the error), the checksum and the fingerprint of the run to continue.
pub fn open<'a>(bytes: &'a [u8], magic: &[u8; 8], kind: &str, fingerprint: u64, path: &str) -> Result<Vec<Reader<'a>>> {
    let corrupt = |reason: String| Error::Corrupt { path: path.to_string(), reason };
    if bytes.len() < 8 || &bytes[..8] != magic {
        return Err(corrupt(format!("not an enskog {kind} (or one of another version)")));
    }
    if bytes.len() < 32 {
        return Err(corrupt("truncated".into()));
    }
    let (body, tail) = bytes.split_at(bytes.len() - 8);
    if fnv1a(body.iter().copied()) != u64::from_le_bytes(tail.try_into().expect("eight bytes")) {
        return Err(corrupt("checksum mismatch: the file is corrupt or truncated".into()));
    }
    let mut r = Reader::new(body, path);
    r.at = 8;
    if r.u64()? != fingerprint {
        return Err(corrupt(format!(
            "written by a run with another scene or {kind} settings; resume with the original scene"
        )));
    }
    let n = r.len(1 << 24)?;
    let mut parts = Vec::with_capacity(n);
    for _ in 0..n {
        let len = r.len(body.len() as u64)?;
        parts.push(Reader::new(r.take(len)?, path));
    }
    if !r.done() {
        return Err(r.bad("trailing bytes"));
    }
    Ok(parts)
}

/// Write `bytes` to `path` atomically: a temporary file next to it, flushed, then renamed into place, so an
/// interrupted write leaves the previous file whole.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    use std::io::Write;
    let write = |p: &Path, source| Error::Write { path: p.display().to_string(), source };
    let mut name = path.file_name().map(|n| n.to_os_string()).unwrap_or_default();
    name.push(".partial");
    let tmp = path.with_file_name(name);
    let mut f = std::fs::File::create(&tmp).map_err(|e| write(&tmp, e))?;
    f.write_all(bytes).and_then(|_| f.sync_all()).map_err(|e| write(&tmp, e))?;
    std::fs::rename(&tmp, path).map_err(|e| write(path, e))
}

/// Read a whole file; the error names the path.
pub fn read(path: &Path) -> Result<Vec<u8>> {
    std::fs::read(path).map_err(|source| Error::Read { path: path.display().to_string(), source })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn words_round_trip_bit_for_bit_and_truncation_is_an_error() {
        let mut w = Writer::default();
        w.u64(u64::MAX - 3);
        w.f64s(&[-0.0, f64::MIN_POSITIVE, 1.0 / 3.0]);
        let mut r = Reader::new(&w.0, "x");
        assert_eq!(r.u64().unwrap(), u64::MAX - 3);
        let v = r.f64s().unwrap();
        assert_eq!(
            v.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
            [(-0.0f64).to_bits(), f64::MIN_POSITIVE.to_bits(), (1.0f64 / 3.0).to_bits()]
        );
        assert!(r.done());
        assert!(Reader::new(&w.0[..12], "x").f64s().is_err());
        let mut huge = Writer::default();
        huge.u64(1 << 40);
        assert!(Reader::new(&huge.0, "x").f64s().is_err());
    }

    #[test]
    fn a_sealed_file_opens_and_any_flipped_byte_or_cut_is_an_error() {
        let parts = vec![vec![1u8, 2, 3], vec![], vec![9; 17]];
        let bytes = seal(b"TESTFMT1", 42, &parts);
        let open_ok = |b: &[u8]| {
            open(b, b"TESTFMT1", "test file", 42, "x").map(|v| v.iter().map(|r| r.bytes.to_vec()).collect::<Vec<_>>())
        };
        assert_eq!(open_ok(&bytes).unwrap(), parts);
        for k in 0..bytes.len() {
            let mut b = bytes.clone();
            b[k] ^= 0x10;
            assert!(open_ok(&b).is_err(), "flipped byte {k}");
            assert!(open_ok(&bytes[..k]).is_err(), "cut at {k}");
        }
        assert!(open(&bytes, b"TESTFMT1", "test file", 43, "x").is_err(), "another run");
    }

    #[test]
    fn fnv1a_of_the_empty_input_and_of_a_reference_string() {
        assert_eq!(fnv1a([]), 0xcbf2_9ce4_8422_2325);
        // Published FNV-1a 64-bit test vector: "a" -> af63dc4c8601ec8c.
        assert_eq!(fnv1a(*b"a"), 0xaf63_dc4c_8601_ec8c);
    }
}
