//! The readers of reproduce point files under seeded random and mutated input: `store::parse` with
//! `PointFile::check` (one file), and `store::merge` (a directory). Every input must give a typed error
//! (`Error::Parse` or `Error::InvalidField`, exit 2) or a result whose settings-determined content (job,
//! preset, fingerprint, every row's figure, case, phi, alpha, parameter, method, seed, replicas, a steady
//! row's x, the row count, the failure flag) equals the original's; never a panic. Measured values carry no
//! checksum, so a mutation there may be read as written: the test counts those cases, it cannot refuse them.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use enskog::Error;
use enskog::reproduce::compute::{Row, case_or_dash, compute, cpu_seconds_of};
use enskog::reproduce::figure::{Figure, Job, Method, Preset, PresetName, points};
use enskog::reproduce::store::{self, Merged, PointFile, Request};

/// The settings-determined columns of a row (floats as bits).
type RowKey = (Figure, &'static str, u64, u64, String, Method, u64, usize, Option<u64>);

fn row_key(r: &Row) -> RowKey {
    let x = r.case.map(|_| r.x.to_bits());
    (
        r.figure,
        case_or_dash::name(r.case),
        r.phi.to_bits(),
        r.alpha.to_bits(),
        r.parameter.clone(),
        r.method,
        r.seed,
        r.replicas,
        x,
    )
}

/// What a point file's settings determine: the reader must never change it silently.
#[derive(Debug, PartialEq)]
struct Determined {
    fingerprint: String,
    preset: PresetName,
    job: String,
    point: String,
    failure: bool,
    rows: Vec<RowKey>,
}

fn determined(f: &PointFile) -> Determined {
    Determined {
        fingerprint: f.fingerprint.clone(),
        preset: f.preset,
        job: f.job.stem(),
        point: format!("{:?}", f.job.point),
        failure: f.failure.is_some(),
        rows: f.rows.iter().map(row_key).collect(),
    }
}

/// What a merged figure's settings determine: figure, methods, row keys, stems of the failed jobs.
type FigureKey = (Figure, Vec<Method>, Vec<RowKey>, Vec<String>);

fn merged_view(m: &Merged) -> Vec<FigureKey> {
    m.figures
        .iter()
        .map(|f| {
            (
                f.figure,
                f.methods.clone(),
                f.rows.iter().map(row_key).collect(),
                f.failures.iter().map(|x| x.0.clone()).collect(),
            )
        })
        .collect()
}

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("enskog-fuzz-points-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn job(figure: Figure, index: usize, method: Method, preset: &Preset) -> Job {
    Job { point: points(figure, preset)[index].clone(), method }
}

/// The point file of a job as `enskog reproduce` writes it (`failure`: a job that could not deliver).
fn point_file(job: &Job, preset: &Preset, request: &Request, failure: bool) -> PointFile {
    let rows = if failure { Vec::new() } else { compute(job, preset, &|| false).unwrap().unwrap() };
    PointFile {
        fingerprint: preset.fingerprint(),
        preset: preset.name,
        job: job.clone(),
        request: request.clone(),
        rows,
        failure: failure.then(|| "no convergence (synthetic)".to_string()),
    }
}

/// Words a mutation puts in place of a JSON string: valid names of other fields and junk.
const WORDS: [&str; 24] = [
    "fig1",
    "fig2",
    "fig3",
    "fig4",
    "fig5",
    "fig6",
    "I",
    "II",
    "III",
    "-",
    "theory",
    "maxwellian",
    "dsmc",
    "md",
    "dsmc-exact",
    "dsmcexact",
    "sonine-nonlinear",
    "sonine2",
    "quick",
    "paper",
    "tiny",
    "m1/m2",
    "t/t0",
    "",
];
/// Numbers a mutation puts in place of a JSON number.
const NUMBERS: [&str; 14] = [
    "0",
    "1",
    "-1",
    "2",
    "4.0",
    "0.9",
    "0.2",
    "1e308",
    "-0.0",
    "18446744073709551615",
    "18446744073709551616",
    "1.7976931348623157e309",
    "0.00785",
    "3",
];

struct Mutator(ChaCha8Rng);

impl Mutator {
    fn below(&mut self, n: usize) -> usize {
        (self.0.next_u64() % n.max(1) as u64) as usize
    }
    fn byte(&mut self) -> u8 {
        self.0.next_u64() as u8
    }
    /// Spans (start, end) of the tokens of `text` matching `is_token`, maximal runs.
    fn spans(text: &[u8], is_token: impl Fn(u8) -> bool) -> Vec<(usize, usize)> {
        let mut out = Vec::new();
        let mut k = 0;
        while k < text.len() {
            if is_token(text[k]) {
                let s = k;
                while k < text.len() && is_token(text[k]) {
                    k += 1;
                }
                out.push((s, k));
            } else {
                k += 1;
            }
        }
        out
    }
    fn splice(b: &mut Vec<u8>, (s, e): (usize, usize), with: &[u8]) {
        b.splice(s..e, with.iter().copied());
    }
    /// One mutation of `b`, named.
    fn once(&mut self, b: &mut Vec<u8>) -> &'static str {
        let n = b.len();
        match self.below(10) {
            0 if n > 0 => {
                let k = self.below(n);
                b[k] ^= 1 << self.below(8);
                "bit flip"
            }
            1 if n > 0 => {
                let k = self.below(n);
                b[k] = self.byte();
                "byte"
            }
            2 if n > 0 => {
                let s = self.below(n);
                let e = (s + 1 + self.below(16)).min(n);
                b.drain(s..e);
                "delete"
            }
            3 => {
                const ALPHABET: &[u8] = b"{}[]\",:0123456789.-+eE truenalfsI\\\n";
                let at = self.below(n + 1);
                let len = 1 + self.below(8);
                let ins: Vec<u8> = (0..len).map(|_| ALPHABET[self.below(ALPHABET.len())]).collect();
                Self::splice(b, (at, at), &ins);
                "insert"
            }
            4 if n > 0 => {
                let s = self.below(n);
                let e = (s + 1 + self.below(64)).min(n);
                let copy = b[s..e].to_vec();
                let at = self.below(n + 1);
                Self::splice(b, (at, at), &copy);
                "duplicate"
            }
            5 => {
                b.truncate(self.below(n + 1));
                "truncate"
            }
            6 => {
                let digits = Self::spans(b, |c| c.is_ascii_digit());
                if digits.is_empty() {
                    return "no digit";
                }
                let (s, e) = digits[self.below(digits.len())];
                let k = s + self.below(e - s);
                b[k] = b'0' + ((b[k] - b'0') as usize + 1 + self.below(9)) as u8 % 10;
                "digit"
            }
            7 => {
                // The contents of a quoted string (keys included) replaced by a word.
                let quotes: Vec<usize> = b.iter().enumerate().filter(|(_, c)| **c == b'"').map(|(k, _)| k).collect();
                if quotes.len() < 2 {
                    return "no string";
                }
                let q = 2 * self.below(quotes.len() / 2);
                let word = WORDS[self.below(WORDS.len())];
                Self::splice(b, (quotes[q] + 1, quotes[q + 1]), word.as_bytes());
                "word"
            }
            8 => {
                let numbers = Self::spans(b, |c| c.is_ascii_digit() || b".-+eE".contains(&c));
                if numbers.is_empty() {
                    return "no number";
                }
                let span = numbers[self.below(numbers.len())];
                let with = NUMBERS[self.below(NUMBERS.len())];
                Self::splice(b, span, with.as_bytes());
                "number"
            }
            _ => {
                // Two lines swapped (fields of one object reordered or moved to another).
                let lines = Self::spans(b, |c| c != b'\n');
                if lines.len() < 2 {
                    return "no lines";
                }
                let (i, j) = (self.below(lines.len()), self.below(lines.len()));
                let (a, c) = (lines[i.min(j)], lines[i.max(j)]);
                let (la, lc) = (b[a.0..a.1].to_vec(), b[c.0..c.1].to_vec());
                Self::splice(b, c, &la);
                Self::splice(b, a, &lc);
                "swap lines"
            }
        }
    }
}

/// Counts of the outcomes of one reader.
#[derive(Debug, Default)]
struct Tally {
    cases: usize,
    refused: usize,
    same: usize,
    /// Accepted with other measured values (no checksum covers them).
    measured_changed: usize,
}

/// Read `bytes` as the point file at `path` and check it against `preset`.
fn read_checked(bytes: &[u8], path: &Path, preset: &Preset) -> enskog::Result<PointFile> {
    let f = store::parse(bytes, path)?;
    f.check(preset, path)?;
    Ok(f)
}

fn assert_typed(e: &Error, what: &str) {
    assert!(matches!(e, Error::Parse(_) | Error::InvalidField { .. }), "{what}: untyped error {e:?}");
}

/// The corpus: point files of the tiny preset covering transient and steady, theory, DSMC and MD, and a
/// failure (no rows).
fn corpus(preset: &Preset) -> Vec<PointFile> {
    let request = Request { figures: Figure::ALL.to_vec(), methods: Method::ALL.to_vec() };
    let request = Request { methods: Method::request(&request.methods), ..request };
    [
        (Figure::Fig1, 0, Method::Theory, false),
        (Figure::Fig1, 0, Method::Dsmc, false),
        (Figure::Fig3, 1, Method::Md, false),
        (Figure::Fig3, 1, Method::DsmcExact, false),
        (Figure::Fig3, 0, Method::Maxwellian, false),
        (Figure::Fig5, 2, Method::Sonine2, false),
        (Figure::Fig4, 3, Method::SonineNonlinear, true),
    ]
    .into_iter()
    .map(|(f, i, m, failure)| point_file(&job(f, i, m, preset), preset, &request, failure))
    .collect()
}

const MUTATED_PER_FILE: usize = 1500;
const RANDOM_INPUTS: usize = 2000;

#[test]
fn point_file_reader_refuses_or_reads_the_same_settings() {
    let preset = Preset::of(PresetName::Tiny);
    let dir = scratch("one");
    let files = corpus(&preset);
    let mut tally = Tally::default();
    let mut rng = Mutator(ChaCha8Rng::seed_from_u64(2014));
    let started = std::time::Instant::now();
    for original in &files {
        let path = store::write(&dir, original).unwrap();
        let bytes = std::fs::read(&path).unwrap();
        let read = read_checked(&bytes, &path, &preset).expect("the written file reads");
        assert_eq!(determined(&read), determined(original), "written and read back");
        let want = determined(&read);
        let text = serde_json::to_string(&read.rows).unwrap();
        for case in 0..MUTATED_PER_FILE {
            let mut b = bytes.clone();
            let names: Vec<&str> = (0..1 + rng.below(3)).map(|_| rng.once(&mut b)).collect();
            let what = format!("{} case {case} ({names:?})", path.display());
            let got = catch_unwind(AssertUnwindSafe(|| read_checked(&b, &path, &preset)))
                .unwrap_or_else(|_| panic!("{what}: panicked\n{}", String::from_utf8_lossy(&b)));
            tally.cases += 1;
            match got {
                Err(e) => {
                    assert_typed(&e, &what);
                    tally.refused += 1;
                }
                Ok(f) => {
                    assert_eq!(
                        determined(&f),
                        want,
                        "{what}: silently read other settings\n{}",
                        String::from_utf8_lossy(&b)
                    );
                    if serde_json::to_string(&f.rows).unwrap() == text && f.failure == read.failure {
                        tally.same += 1;
                    } else {
                        tally.measured_changed += 1;
                    }
                }
            }
        }
    }
    // Random inputs: bytes, and text of JSON's alphabet.
    let path = dir.join("fig3-0001-md.json");
    for case in 0..RANDOM_INPUTS {
        let len = rng.below(600);
        let b: Vec<u8> = if case % 2 == 0 {
            (0..len).map(|_| rng.byte()).collect()
        } else {
            let alphabet = b"{}[]\",:0123456789.- truenalfsjobpintfigrowsmethod";
            (0..len).map(|_| alphabet[rng.below(alphabet.len())]).collect()
        };
        let got = catch_unwind(AssertUnwindSafe(|| read_checked(&b, &path, &preset)))
            .unwrap_or_else(|_| panic!("random case {case}: panicked"));
        tally.cases += 1;
        let e = got.err().unwrap_or_else(|| panic!("random case {case} read as a point file"));
        assert_typed(&e, "random input");
        tally.refused += 1;
    }
    eprintln!("{tally:?} in {:.2} s", started.elapsed().as_secs_f64());
    assert_eq!(tally.cases, files.len() * MUTATED_PER_FILE + RANDOM_INPUTS);
    // The mutations reach past the JSON syntax: some are refused by the checks, some change only measured
    // values (read as written), some are harmless (whitespace, an equal number).
    assert!(tally.measured_changed > 100 && tally.same > 30 && tally.refused > 5000, "{tally:?}");
    let _ = std::fs::remove_dir_all(dir);
}

/// A complete directory of a small request (Fig. 1 and Fig. 3, theory and MD) and directory-level damage:
/// one file mutated, removed, copied over another job's name, an extra file of random bytes, an empty file, a
/// directory in a file's place. `merge` gives a typed error or the rows of the undamaged directory.
const MERGE_CASES: usize = 400;

#[test]
fn merge_refuses_or_merges_the_same_rows() {
    let preset = Preset::of(PresetName::Tiny);
    let request = Request { figures: vec![Figure::Fig1, Figure::Fig3], methods: vec![Method::Theory, Method::Md] };
    let good = scratch("good");
    let jobs = enskog::reproduce::figure::jobs(&request.figures, &request.methods, &preset);
    for j in &jobs {
        store::write(&good, &point_file(j, &preset, &request, false)).unwrap();
    }
    let want = merged_view(&store::merge(std::slice::from_ref(&good)).unwrap());
    let names: Vec<PathBuf> = {
        let mut v: Vec<PathBuf> = std::fs::read_dir(&good).unwrap().map(|e| e.unwrap().path()).collect();
        v.sort();
        v
    };
    assert_eq!(names.len(), jobs.len());
    let mut rng = Mutator(ChaCha8Rng::seed_from_u64(35));
    let mut tally = Tally::default();
    let dir = scratch("damaged");
    for case in 0..MERGE_CASES {
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        for p in &names {
            std::fs::copy(p, dir.join(p.file_name().unwrap())).unwrap();
        }
        let victim = dir.join(names[rng.below(names.len())].file_name().unwrap());
        let other = dir.join(names[rng.below(names.len())].file_name().unwrap());
        let damage = match rng.below(6) {
            0 | 1 => {
                let mut b = std::fs::read(&victim).unwrap();
                rng.once(&mut b);
                std::fs::write(&victim, b).unwrap();
                "mutated file"
            }
            2 => {
                std::fs::remove_file(&victim).unwrap();
                "removed file"
            }
            3 => {
                std::fs::copy(&victim, &other).unwrap();
                "copied over another"
            }
            4 => {
                let b: Vec<u8> = (0..rng.below(200)).map(|_| rng.byte()).collect();
                std::fs::write(dir.join("fig3-0099-md.json"), b).unwrap();
                "extra random file"
            }
            _ => {
                std::fs::remove_file(&victim).unwrap();
                if case % 2 == 0 {
                    std::fs::write(&victim, b"").unwrap();
                    "empty file"
                } else {
                    std::fs::create_dir(&victim).unwrap();
                    "directory"
                }
            }
        };
        let what = format!("case {case}: {damage} {}", victim.display());
        let got = catch_unwind(AssertUnwindSafe(|| store::merge(std::slice::from_ref(&dir))))
            .unwrap_or_else(|_| panic!("{what}: merge panicked"));
        tally.cases += 1;
        match got {
            Err(e) => {
                assert!(
                    matches!(e, Error::Parse(_) | Error::InvalidField { .. } | Error::Read { .. }),
                    "{what}: untyped error {e:?}"
                );
                tally.refused += 1;
            }
            Ok(m) => {
                assert_eq!(merged_view(&m), want, "{what}: merged other settings");
                tally.same += 1;
            }
        }
    }
    eprintln!("merge: {tally:?}");
    assert!(tally.refused > MERGE_CASES / 2 && tally.same > 0, "{tally:?}");
    for d in [good, dir] {
        let _ = std::fs::remove_dir_all(d);
    }
}

/// The reader of /proc/self/stat (the rows' `cpu_seconds`): a real line gives its value; mutated lines and
/// random text give `None` or a finite, non-negative number, never a panic.
#[test]
fn cpu_seconds_reader_never_panics() {
    let line = "4242 (enskog (test) x) R 1 4242 1 0 -1 4194304 2375 0 0 0 1234 56 0 0 20 0 3 0 9101 0 0";
    assert_eq!(cpu_seconds_of(line), Some(12.9));
    assert_eq!(cpu_seconds_of("4242 enskog R 1"), None);
    let mut rng = Mutator(ChaCha8Rng::seed_from_u64(100));
    let mut some = 0;
    for case in 0..4000 {
        let b: Vec<u8> = if case % 4 == 0 {
            (0..rng.below(200)).map(|_| rng.byte()).collect()
        } else {
            let mut b = line.as_bytes().to_vec();
            for _ in 0..1 + rng.below(3) {
                rng.once(&mut b);
            }
            b
        };
        let text = String::from_utf8_lossy(&b);
        let got =
            catch_unwind(|| cpu_seconds_of(&text)).unwrap_or_else(|_| panic!("case {case}: panicked on {text:?}"));
        if let Some(v) = got {
            assert!(v.is_finite() && v >= 0.0, "case {case}: {v} from {text:?}");
            some += 1;
        }
    }
    assert!(some > 100, "{some}");
}
