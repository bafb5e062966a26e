//! Damping and frequency identification from a sampled response, by the
//! matrix pencil method (Hua & Sarkar), with a log-decrement cross-check.
//!
//! The signal (mean removed) is decimated to at most `max_samples` points,
//! a Hankel matrix of it is reduced by an SVD to its `order` dominant
//! singular directions, and the shift-invariance of those directions gives
//! the discrete poles `z = exp(s dt)`. Amplitudes follow by linear least
//! squares, and the dominant mode is the oscillatory one that carries the
//! most energy over the window. For a pole `s = -zeta w + i w sqrt(1 -
//! zeta^2)` the damping ratio is `zeta = -Re s / |s|` and the frequency `w =
//! |s|` (undamped natural frequency of the mode; the damped one is also
//! reported).

use faer::Mat;

/// Settings of the identification.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IdentifyOptions {
    /// Largest number of samples kept after decimation.
    pub max_samples: usize,
    /// Largest model order (number of real poles; a damped sinusoid takes two).
    pub max_order: usize,
    /// Singular values below this fraction of the largest are discarded.
    pub singular_tolerance: f64,
}

impl Default for IdentifyOptions {
    fn default() -> Self {
        Self {
            max_samples: 400,
            max_order: 10,
            singular_tolerance: 1e-9,
        }
    }
}

/// One identified mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mode {
    /// Damping ratio `zeta` (negative: growing).
    pub damping: f64,
    /// Undamped natural frequency `|s|`, radians per unit of the sample time.
    pub frequency: f64,
    /// Damped frequency `Im s`.
    pub damped_frequency: f64,
    /// Amplitude at the first sample.
    pub amplitude: f64,
    /// Root-mean-square of the mode over the window.
    pub rms: f64,
}

/// The result of an identification.
#[derive(Debug, Clone, PartialEq)]
pub struct Identification {
    /// The oscillatory mode with the largest RMS over the window.
    pub dominant: Mode,
    /// Every oscillatory mode found, by decreasing RMS.
    pub modes: Vec<Mode>,
    /// RMS of the fit residual over the RMS of the (mean-removed) signal.
    pub residual: f64,
    /// Damping ratio from the logarithmic decrement of successive peaks,
    /// when there are at least three peaks (meaningful for a one-mode signal).
    pub log_decrement_damping: Option<f64>,
    /// Samples used after decimation, and the decimation stride.
    pub samples: usize,
    /// Decimation stride.
    pub stride: usize,
    /// Cycles of the dominant mode in the window.
    pub cycles: f64,
}

/// Why a signal could not be identified.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum IdentifyError {
    /// Fewer than 16 samples.
    #[error("signal too short to identify ({0} samples, need at least 16)")]
    TooShort(usize),
    /// A non-finite sample.
    #[error("signal has a non-finite sample")]
    NotFinite,
    /// The signal is constant or has no oscillatory component.
    #[error("no oscillatory mode found in the signal")]
    NoOscillation,
    /// The linear algebra failed.
    #[error("identification failed: {0}")]
    Numerical(String),
}

/// The real basis of the fit from the poles `(|z|, arg z, Re z)`: `r^k` for
/// a real pole, `r^k cos(k theta)` and `r^k sin(k theta)` for each pole in
/// the upper half-plane (poles below are the conjugates), over `n` samples;
/// beside each column, `(ln r, theta)` for the cosine of an oscillatory
/// pair and `None` otherwise.
#[allow(clippy::type_complexity)]
fn real_basis(
    poles: impl Iterator<Item = (f64, f64, f64)>,
    n: usize,
) -> (Vec<Vec<f64>>, Vec<Option<(f64, f64)>>) {
    // Real basis: r^k for real poles, r^k cos, r^k sin for each upper pole.
    let mut columns: Vec<Vec<f64>> = Vec::new();
    let mut which: Vec<Option<(f64, f64)>> = Vec::new(); // (ln r, theta) for oscillatory pairs
    for (r, th, re) in poles {
        if !(r.is_finite() && r > 0.0) || th < 0.0 {
            continue;
        }
        let lr = r.ln();
        if th < 1e-12 || (std::f64::consts::PI - th) < 1e-12 {
            columns.push(
                (0..n)
                    .map(|k| (re.signum()).powi(k as i32) * (lr * k as f64).exp())
                    .collect(),
            );
            which.push(None);
        } else {
            columns.push(
                (0..n)
                    .map(|k| (lr * k as f64).exp() * (th * k as f64).cos())
                    .collect(),
            );
            columns.push(
                (0..n)
                    .map(|k| (lr * k as f64).exp() * (th * k as f64).sin())
                    .collect(),
            );
            which.push(Some((lr, th)));
            which.push(None);
        }
    }
    (columns, which)
}

/// Identifies the modes of `signal` sampled every `dt`.
pub fn identify(
    signal: &[f64],
    dt: f64,
    options: &IdentifyOptions,
) -> Result<Identification, IdentifyError> {
    let n_all = signal.len();
    if n_all < 16 {
        return Err(IdentifyError::TooShort(n_all));
    }
    if signal.iter().any(|v| !v.is_finite()) {
        return Err(IdentifyError::NotFinite);
    }
    let mean = signal.iter().sum::<f64>() / n_all as f64;
    let stride = n_all.div_ceil(options.max_samples.max(16));
    let y: Vec<f64> = signal.iter().step_by(stride).map(|v| v - mean).collect();
    let n = y.len();
    let h = dt * stride as f64;
    let scale = y.iter().map(|v| v * v).sum::<f64>().sqrt();
    if scale == 0.0 {
        return Err(IdentifyError::NoOscillation);
    }
    // Hankel matrix and its dominant right singular vectors.
    let pencil = n / 3;
    let rows = n - pencil;
    let cols = pencil + 1;
    let hankel = Mat::<f64>::from_fn(rows, cols, |i, j| y[i + j] / scale);
    let svd = hankel
        .thin_svd()
        .map_err(|e| IdentifyError::Numerical(format!("SVD: {e:?}")))?;
    let sv: Vec<f64> = svd.S().column_vector().iter().copied().collect();
    let order = sv
        .iter()
        .take_while(|&&s| s > options.singular_tolerance * sv[0])
        .count()
        .clamp(2, options.max_order.max(2))
        .min(cols - 1);
    let v = svd.V();
    let v1 = Mat::<f64>::from_fn(cols - 1, order, |i, j| v[(i, j)]);
    let v2 = Mat::<f64>::from_fn(cols - 1, order, |i, j| v[(i + 1, j)]);
    let shift = least_squares(&v1, &v2)?;
    let poles = shift
        .eigenvalues()
        .map_err(|e| IdentifyError::Numerical(format!("eigenvalues: {e:?}")))?;
    let (columns, which) = real_basis(poles.into_iter().map(|z| (z.norm(), z.arg(), z.re)), n);
    if !which.iter().any(std::option::Option::is_some) {
        return Err(IdentifyError::NoOscillation);
    }
    let basis = Mat::<f64>::from_fn(n, columns.len(), |i, j| columns[j][i]);
    let rhs = Mat::<f64>::from_fn(n, 1, |i, _| y[i]);
    let coef = least_squares(&basis, &rhs)?;
    let mut fit = vec![0.0; n];
    let mut modes = Vec::new();
    for (j, w) in which.iter().enumerate() {
        let c = coef[(j, 0)];
        let contribution: Vec<f64> = if let Some((lr, th)) = w {
            let d = coef[(j + 1, 0)];
            let m: Vec<f64> = (0..n)
                .map(|k| c * columns[j][k] + d * columns[j + 1][k])
                .collect();
            let s_re = lr / h;
            let s_im = th / h;
            let wn = s_re.hypot(s_im);
            modes.push(Mode {
                damping: -s_re / wn,
                frequency: wn,
                damped_frequency: s_im,
                amplitude: c.hypot(d),
                rms: (m.iter().map(|v| v * v).sum::<f64>() / n as f64).sqrt(),
            });
            m
        } else if j > 0 && which[j - 1].is_some() {
            continue; // the sine column of a pair, already counted
        } else {
            (0..n).map(|k| c * columns[j][k]).collect()
        };
        for k in 0..n {
            fit[k] += contribution[k];
        }
    }
    let res = y
        .iter()
        .zip(&fit)
        .map(|(a, b)| (a - b) * (a - b))
        .sum::<f64>()
        .sqrt()
        / scale;
    modes.sort_by(|a, b| b.rms.total_cmp(&a.rms));
    let dominant = modes[0];
    let duration = h * (n - 1) as f64;
    Ok(Identification {
        dominant,
        residual: res,
        log_decrement_damping: log_decrement(signal, mean, dt),
        samples: n,
        stride,
        cycles: dominant.damped_frequency * duration / (2.0 * std::f64::consts::PI),
        modes,
    })
}

/// `X` minimising `|A X - B|` (QR least squares).
fn least_squares(a: &Mat<f64>, b: &Mat<f64>) -> Result<Mat<f64>, IdentifyError> {
    use faer::linalg::solvers::SolveLstsq;
    let x = a.qr().solve_lstsq(b);
    if x.col_iter().all(|c| c.iter().all(|v| v.is_finite())) {
        Ok(x)
    } else {
        Err(IdentifyError::Numerical(
            "least squares gave non-finite values".into(),
        ))
    }
}

/// Damping ratio from successive positive peaks: a straight-line fit of
/// `ln(peak)` against time gives the decay rate, their mean spacing the
/// damped frequency.
pub fn log_decrement(signal: &[f64], mean: f64, dt: f64) -> Option<f64> {
    let y: Vec<f64> = signal.iter().map(|v| v - mean).collect();
    let mut peaks = Vec::new();
    for i in 1..y.len().saturating_sub(1) {
        if y[i] > 0.0 && y[i] > y[i - 1] && y[i] >= y[i + 1] {
            // Parabola through the three samples.
            let (a, b, c) = (y[i - 1], y[i], y[i + 1]);
            let den = a - 2.0 * b + c;
            let off = if den != 0.0 { 0.5 * (a - c) / den } else { 0.0 };
            let peak = b - 0.25 * (a - c) * off;
            peaks.push(((i as f64 + off) * dt, peak.ln()));
        }
    }
    if peaks.len() < 3 {
        return None;
    }
    let m = peaks.len() as f64;
    let (st, sl) = peaks
        .iter()
        .fold((0.0, 0.0), |(a, b), (t, l)| (a + t, b + l));
    let (mt, ml) = (st / m, sl / m);
    let (num, den) = peaks.iter().fold((0.0, 0.0), |(a, b), (t, l)| {
        (a + (t - mt) * (l - ml), b + (t - mt) * (t - mt))
    });
    let sigma = num / den;
    let spacing = (peaks[peaks.len() - 1].0 - peaks[0].0) / (m - 1.0);
    let wd = 2.0 * std::f64::consts::PI / spacing;
    Some(-sigma / sigma.hypot(wd))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    fn noise(seed: &mut u64) -> f64 {
        *seed = seed
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((*seed >> 11) as f64 / (1u64 << 53) as f64) - 0.5
    }

    fn damped(t: f64, zeta: f64, w: f64, phase: f64) -> f64 {
        let wd = w * (1.0 - zeta * zeta).sqrt();
        (-zeta * w * t).exp() * (wd * t + phase).cos()
    }

    /// Known answers: damping from -0.05 to +0.05, an offset, a second
    /// (weaker, more damped) mode and a little noise.
    #[test]
    fn synthetic_signals_are_identified_to_1e_4() {
        let w = 0.04; // about 157 samples per period, like the UVLM flutter mode
        for &zeta in &[-0.05, -0.02, -0.005, 0.0, 0.001, 0.01, 0.03, 0.05] {
            let mut seed = 42;
            let n = 1900;
            let sig: Vec<f64> = (0..n)
                .map(|i| {
                    let t = i as f64;
                    0.3 + 1e-2 * damped(t, zeta, w, 0.4)
                        + 3e-3 * damped(t, 0.06, 0.065, 1.0)
                        + 1e-6 * noise(&mut seed)
                })
                .collect();
            let id = identify(&sig, 1.0, &IdentifyOptions::default()).unwrap();
            let d = id.dominant;
            assert!((d.damping - zeta).abs() < 1e-4, "zeta {zeta}: {d:?}");
            assert!((d.frequency / w - 1.0).abs() < 1e-4, "zeta {zeta}: {d:?}");
            assert!(id.residual < 1e-3, "residual {}", id.residual);
            // Second mode found too.
            assert!(
                id.modes
                    .iter()
                    .any(|m| (m.frequency / 0.065 - 1.0).abs() < 1e-2),
                "{:?}",
                id.modes
            );
        }
    }

    #[test]
    fn log_decrement_agrees_on_a_single_mode() {
        let (zeta, w) = (0.02, 0.05);
        let sig: Vec<f64> = (0..2000)
            .map(|i| 1.0 + damped(i as f64, zeta, w, 0.0))
            .collect();
        let ld = log_decrement(&sig, 1.0, 1.0).unwrap();
        assert!((ld - zeta).abs() < 2e-4, "{ld}");
        let id = identify(&sig, 1.0, &IdentifyOptions::default()).unwrap();
        assert!(
            (id.dominant.damping - zeta).abs() < 1e-6,
            "{:?}",
            id.dominant
        );
        assert!((id.cycles - 2000.0 * w / (2.0 * PI)).abs() < 0.1);
    }

    #[test]
    fn flat_or_short_signals_are_errors() {
        assert_eq!(
            identify(&[1.0; 10], 1.0, &IdentifyOptions::default()),
            Err(IdentifyError::TooShort(10))
        );
        assert_eq!(
            identify(&[1.0; 100], 1.0, &IdentifyOptions::default()),
            Err(IdentifyError::NoOscillation)
        );
    }
}
