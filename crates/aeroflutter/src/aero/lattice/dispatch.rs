//! The vector instructions the processor has, detected once per process
//! and used by every vectorised loop of the lattice (the pair kernels and
//! the FMM's expansions): AVX-512, AVX with FMA, or the portable code. Every
//! path performs the same IEEE operations in the same order, so the level
//! changes the speed, never the bits.

/// A level of vector instructions.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub(crate) enum Level {
    /// The portable code (lanes in scalar registers).
    Portable,
    /// AVX with fused multiply-adds.
    AvxFma,
    /// AVX-512F.
    Avx512,
}

/// The processor's level, detected on first use.
pub(crate) fn level() -> Level {
    static LEVEL: std::sync::OnceLock<Level> = std::sync::OnceLock::new();
    *LEVEL.get_or_init(detect)
}

/// Whether the processor has AVX and FMA (whatever its level: a test may
/// take that path on an AVX-512 processor).
pub(crate) fn has_avx_fma() -> bool {
    static AVX_FMA: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *AVX_FMA.get_or_init(|| {
        #[cfg(target_arch = "x86_64")]
        {
            std::arch::is_x86_feature_detected!("avx") && std::arch::is_x86_feature_detected!("fma")
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            false
        }
    })
}

fn detect() -> Level {
    #[cfg(target_arch = "x86_64")]
    {
        if std::arch::is_x86_feature_detected!("avx512f") {
            return Level::Avx512;
        }
        if has_avx_fma() {
            return Level::AvxFma;
        }
    }
    Level::Portable
}
