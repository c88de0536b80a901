//! A criterion measurement of process CPU time (user + system, all threads, `CLOCK_PROCESS_CPUTIME_ID`)
//! instead of wall time: on the shared two-core machine the wall time of a one-thread benchmark includes the
//! time spent waiting for a core, the CPU time does not. On an idle machine the two agree for single-threaded
//! work. Values are nanoseconds; throughput is reported per CPU second.
#![allow(dead_code)] // each bench uses the part it needs

use criterion::Throughput;
use criterion::measurement::{Measurement, ValueFormatter};

/// Process CPU time.
pub struct CpuTime;

/// Process CPU time since an arbitrary origin (for `iter_custom` benches that time a run themselves).
pub fn process_cpu() -> std::time::Duration {
    let mut ts = libc::timespec { tv_sec: 0, tv_nsec: 0 };
    // SAFETY: `ts` is a valid, writable timespec; the clock id is a constant the kernel knows.
    let rc = unsafe { libc::clock_gettime(libc::CLOCK_PROCESS_CPUTIME_ID, &mut ts) };
    assert_eq!(rc, 0, "clock_gettime(CLOCK_PROCESS_CPUTIME_ID) failed");
    std::time::Duration::new(ts.tv_sec as u64, ts.tv_nsec as u32)
}

fn now_ns() -> f64 {
    process_cpu().as_nanos() as f64
}

impl Measurement for CpuTime {
    type Intermediate = f64;
    type Value = f64;

    fn start(&self) -> f64 {
        now_ns()
    }

    fn end(&self, start: f64) -> f64 {
        now_ns() - start
    }

    fn add(&self, a: &f64, b: &f64) -> f64 {
        a + b
    }

    fn zero(&self) -> f64 {
        0.0
    }

    fn to_f64(&self, v: &f64) -> f64 {
        *v
    }

    fn formatter(&self) -> &dyn ValueFormatter {
        &CpuFormatter
    }
}

struct CpuFormatter;

impl ValueFormatter for CpuFormatter {
    fn scale_values(&self, typical_ns: f64, values: &mut [f64]) -> &'static str {
        let (factor, unit) = if typical_ns < 1e3 {
            (1.0, "ns cpu")
        } else if typical_ns < 1e6 {
            (1e-3, "µs cpu")
        } else if typical_ns < 1e9 {
            (1e-6, "ms cpu")
        } else {
            (1e-9, "s cpu")
        };
        values.iter_mut().for_each(|v| *v *= factor);
        unit
    }

    fn scale_throughputs(&self, typical_ns: f64, throughput: &Throughput, values: &mut [f64]) -> &'static str {
        let per_iteration = match throughput {
            Throughput::Elements(n) | Throughput::Bytes(n) | Throughput::BytesDecimal(n) | Throughput::Bits(n) => {
                *n as f64
            }
            Throughput::ElementsAndBytes { elements, .. } => *elements as f64,
        };
        let _ = typical_ns;
        // per CPU second, in millions
        values.iter_mut().for_each(|v| *v = per_iteration * 1e9 / *v / 1e6);
        "M/cpu-s"
    }

    fn scale_for_machines(&self, values: &mut [f64]) -> &'static str {
        let _ = values;
        "ns"
    }
}
