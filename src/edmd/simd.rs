//! Which vector instructions the running CPU has, detected once: the hot pair scans are compiled twice (baseline
//! x86-64 and AVX2) and pick at run time, so one binary runs on any x86-64 node and uses AVX2 where it exists.
//! Only AVX2 is enabled, not FMA: every operation rounds as in the baseline build, so the trajectories agree bit
//! for bit (test `avx2_scans_change_no_trajectory` in `engine.rs`).

#[cfg(test)]
thread_local! {
    static BASELINE: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

/// Whether the AVX2 versions are to be used: the CPU supports AVX2 (the standard library caches the answer).
#[cfg(target_arch = "x86_64")]
#[inline(always)]
pub fn avx2() -> bool {
    #[cfg(test)]
    if BASELINE.with(|b| b.get()) {
        return false;
    }
    std::arch::is_x86_feature_detected!("avx2")
}

/// Run `f` on this thread with the AVX2 versions switched off (`baseline`) or left to the CPU.
#[cfg(test)]
pub fn with_baseline<R>(baseline: bool, f: impl FnOnce() -> R) -> R {
    let old = BASELINE.with(|b| b.replace(baseline));
    let out = f();
    BASELINE.with(|b| b.set(old));
    out
}

/// `fn NAME(ARGS) { BODY }` defines NAME to run BODY through one of two builds of it: with AVX2 enabled where
/// [`avx2`] says so, else the baseline one (BODY sits in an `#[inline(always)]` inner function that each build
/// inlines). Const generic parameters are passed on.
macro_rules! avx2_dispatch {
    (
        $(#[$meta:meta])*
        $vis:vis fn $name:ident $(<$(const $g:ident: $gt:ty),+>)? ($($arg:ident: $ty:ty),* $(,)?) $body:block
    ) => {
        $(#[$meta])*
        $vis fn $name $(<$(const $g: $gt),+>)? ($($arg: $ty),*) {
            #[allow(clippy::too_many_arguments)]
            #[inline(always)]
            fn body $(<$(const $g: $gt),+>)? ($($arg: $ty),*) $body
            #[cfg(target_arch = "x86_64")]
            if $crate::edmd::simd::avx2() {
                #[allow(clippy::too_many_arguments)]
                #[target_feature(enable = "avx2")]
                unsafe fn with_avx2 $(<$(const $g: $gt),+>)? ($($arg: $ty),*) {
                    body $(::<$($g),+>)? ($($arg),*)
                }
                // SAFETY: the CPU has AVX2 (checked at run time just above).
                return unsafe { with_avx2 $(::<$($g),+>)? ($($arg),*) };
            }
            body $(::<$($g),+>)? ($($arg),*)
        }
    };
}

pub(crate) use avx2_dispatch;
