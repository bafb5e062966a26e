//! A vertical gust: a frozen field `w(xi)` travelling with the freestream,
//! `xi = (t - arrival) - x` the distance behind its front (element
//! lengths), so that the front reaches the leading edge's position at rest
//! (`x = 0`) at `t = arrival`. Velocities over `U`, positive up.
//!
//! Shapes (`gust.kind`): a sharp-edged gust `W` behind the front, a
//! 1-cosine gust `W/2 (1 - cos(2 pi xi / L))` over `0 <= xi <= L`, a
//! sinusoidal gust `W sin(w xi)` behind the front, and von Karman
//! turbulence ([`Turbulence`]): a reproducible random field sampled on a
//! grid and interpolated linearly.

use std::sync::Arc;

/// The shape of a gust field.
#[derive(Debug, Clone, PartialEq, Default)]
pub enum GustShape {
    /// No gust.
    #[default]
    None,
    /// `W` everywhere behind the front.
    SharpEdged,
    /// `W/2 (1 - cos(2 pi xi / length))` for `0 <= xi <= length` (element
    /// lengths).
    OneMinusCosine {
        /// The gust's length, element lengths.
        length: f64,
    },
    /// `W sin(frequency xi)` behind the front; `frequency` in radians per
    /// element length (`2 k / Nel` for the reduced frequency `k`).
    Sinusoidal {
        /// Wavenumber, radians per element length.
        frequency: f64,
    },
    /// Von Karman turbulence (its samples; `W` scales them).
    VonKarman(Arc<Turbulence>),
}

/// A sampled turbulence field: `w(xi)` at `xi = k spacing`, `k = 0..`,
/// periodic beyond the last sample, of unit RMS.
#[derive(Debug, Clone, PartialEq)]
pub struct Turbulence {
    /// Sample spacing, element lengths.
    pub spacing: f64,
    /// The samples (unit RMS).
    pub samples: Vec<f64>,
    /// The field's integral from 0 to each sample (trapezoids), one more
    /// than the samples (the last the period's).
    integral: Vec<f64>,
    /// The von Karman scale length it was made with, element lengths (0:
    /// not known).
    pub scale: f64,
    inverse_spacing: f64,
}

impl Turbulence {
    /// The field of `samples` spaced `spacing` (element lengths), of scale
    /// length `scale`.
    pub fn new(spacing: f64, samples: Vec<f64>, scale: f64) -> Self {
        let n = samples.len();
        let mut integral = Vec::with_capacity(n + 1);
        let mut acc = 0.0;
        integral.push(0.0);
        for i in 0..n {
            acc += 0.5 * spacing * (samples[i] + samples[(i + 1) % n]);
            integral.push(acc);
        }
        Self {
            spacing,
            samples,
            integral,
            scale,
            inverse_spacing: 1.0 / spacing,
        }
    }

    /// `int_0^xi w`, `xi >= 0` (exact for the linear interpolation).
    pub fn integral(&self, xi: f64) -> f64 {
        let n = self.samples.len();
        if n == 0 {
            return 0.0;
        }
        let period = n as f64 * self.spacing;
        let turns = (xi / period).floor();
        let rest = xi - turns * period;
        let k = ((rest / self.spacing).floor() as usize).min(n - 1);
        let f = rest - k as f64 * self.spacing;
        let (a, b) = (self.samples[k], self.samples[(k + 1) % n]);
        let slope = (b - a) / self.spacing;
        turns * self.integral[n] + self.integral[k] + a * f + 0.5 * slope * f * f
    }

    /// The field at `xi >= 0`, linearly interpolated (periodic).
    pub fn at(&self, xi: f64) -> f64 {
        let n = self.samples.len();
        if n == 0 {
            return 0.0;
        }
        let u = xi * self.inverse_spacing;
        let k = u.floor();
        let f = u - k;
        // The field is made longer than a run: the wrap is rare.
        let mut i = k as usize;
        if i >= n {
            i %= n;
        }
        let j = if i + 1 == n { 0 } else { i + 1 };
        self.samples[i] * (1.0 - f) + self.samples[j] * f
    }
}

/// A gust.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Gust {
    /// Its shape.
    pub shape: GustShape,
    /// Its vertical velocity over `U` (the RMS for turbulence).
    pub amplitude: f64,
    /// When the front reaches the leading edge's position at rest, in
    /// units of `l / U`.
    pub arrival: f64,
    /// Whether the wake's vortices move with the gust too (`false`: the
    /// classical frozen wake, convected by the freestream and the vortices
    /// alone).
    pub convect_wake: bool,
}

impl Gust {
    /// No gust.
    pub const NONE: Gust = Gust {
        shape: GustShape::None,
        amplitude: 0.0,
        arrival: 0.0,
        convect_wake: true,
    };

    /// Whether there is a gust at all.
    pub fn is_active(&self) -> bool {
        self.shape != GustShape::None
    }

    /// The vertical gust velocity over `U` at ground abscissa `x` (element
    /// lengths) and time `t` (`l / U`).
    pub fn vertical(&self, t: f64, x: f64) -> f64 {
        let xi = (t - self.arrival) - x;
        if xi < 0.0 {
            return 0.0;
        }
        let w = self.amplitude;
        match &self.shape {
            GustShape::None => 0.0,
            GustShape::SharpEdged => w,
            GustShape::OneMinusCosine { length } => {
                if xi <= *length {
                    0.5 * w * (1.0 - (2.0 * std::f64::consts::PI * xi / length).cos())
                } else {
                    0.0
                }
            }
            GustShape::Sinusoidal { frequency } => w * (frequency * xi).sin(),
            GustShape::VonKarman(field) => w * field.at(xi),
        }
    }

    /// Adds the vertical gust at the ground abscissae `x` at time `t` to
    /// `out` (the wake's velocities): [`Gust::vertical`] at each, with the
    /// shape matched once.
    pub fn add_vertical(&self, t: f64, x: &[f64], out: &mut [f64]) {
        let front = t - self.arrival;
        match &self.shape {
            GustShape::VonKarman(field) => {
                let w = self.amplitude;
                for (o, &xk) in out.iter_mut().zip(x) {
                    let xi = front - xk;
                    if xi >= 0.0 {
                        *o += w * field.at(xi);
                    }
                }
            }
            _ => {
                for (o, &xk) in out.iter_mut().zip(x) {
                    *o += self.vertical(t, xk);
                }
            }
        }
    }

    /// `int_0^xi w` of the profile (0 for `xi <= 0`), the amplitude
    /// included.
    fn antiderivative(&self, xi: f64) -> f64 {
        if xi <= 0.0 {
            return 0.0;
        }
        let w = self.amplitude;
        match &self.shape {
            GustShape::None => 0.0,
            GustShape::SharpEdged => w * xi,
            GustShape::OneMinusCosine { length } => {
                let x = xi.min(*length);
                let tau = 2.0 * std::f64::consts::PI;
                0.5 * w * (x - length / tau * (tau * x / length).sin())
            }
            GustShape::Sinusoidal { frequency } => w * (1.0 - (frequency * xi).cos()) / frequency,
            GustShape::VonKarman(field) => w * field.integral(xi),
        }
    }

    /// The vertical gust's average over the ground abscissae `x -
    /// width/2 .. x + width/2` at time `t`, exactly: what an element of
    /// the plate (`width` 1) sees, so that a sharp front crosses it over
    /// one element's travel instead of switching it on within a step; for
    /// a smooth field the point value to `(w width)^2 / 24` relative.
    pub fn average(&self, t: f64, x: f64, width: f64) -> f64 {
        let xi = (t - self.arrival) - x;
        let (a, b) = (xi - 0.5 * width, xi + 0.5 * width);
        if b <= 0.0 {
            return 0.0;
        }
        (self.antiderivative(b) - self.antiderivative(a)) / width
    }

    /// The gust at the leading edge's position at rest (`x = 0`): the
    /// history's `gust_w`.
    pub fn at_leading_edge(&self, t: f64) -> f64 {
        self.vertical(t, 0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The profiles: nothing ahead of the front, the sharp edge's step,
    /// the 1-cosine's peak at half its length and its end, the sinusoid's
    /// phase, and a frozen field (a shift in time is a shift in space).
    #[test]
    fn profiles_travel_frozen() {
        let g = |shape| Gust {
            shape,
            amplitude: 0.1,
            arrival: 5.0,
            convect_wake: false,
        };
        let sharp = g(GustShape::SharpEdged);
        assert_eq!(sharp.vertical(4.9, 0.0), 0.0);
        assert_eq!(sharp.vertical(5.1, 0.0), 0.1);
        assert_eq!(sharp.vertical(6.0, 2.0), 0.0);
        let cosine = g(GustShape::OneMinusCosine { length: 10.0 });
        assert!((cosine.vertical(10.0, 0.0) - 0.1).abs() < 1e-15);
        assert!(cosine.vertical(15.0 + 1e-9, 0.0).abs() < 1e-15);
        assert!((cosine.vertical(12.0, 3.0) - cosine.vertical(9.0, 0.0)).abs() < 1e-15);
        let sine = g(GustShape::Sinusoidal { frequency: 0.5 });
        assert!((sine.vertical(5.0 + std::f64::consts::PI, 0.0) - 0.1).abs() < 1e-15);
        let field = Turbulence::new(0.5, vec![0.0, 1.0, -1.0, 2.0], 0.0);
        assert_eq!(field.at(0.25), 0.5);
        assert_eq!(field.at(2.0), 0.0);
        // Its integral: over one period, and half a sample in.
        assert!((field.integral(2.0) - 0.5 * (0.5 + 0.0 + 0.5 + 1.0)).abs() < 1e-15);
        assert!((field.integral(0.25) - 0.0625).abs() < 1e-15);
        assert!(!Gust::NONE.is_active() && Gust::NONE.vertical(10.0, 0.0) == 0.0);
        // Element averages against a fine midpoint rule of the point
        // values, across the front and inside.
        for gust in [sharp, cosine, sine] {
            for (t, x) in [(5.2, 0.0), (9.0, 1.0), (14.9, 0.3)] {
                let m = 4000;
                let mean = (0..m)
                    .map(|i| gust.vertical(t, x - 0.5 + (i as f64 + 0.5) / m as f64))
                    .sum::<f64>()
                    / m as f64;
                assert!(
                    (gust.average(t, x, 1.0) - mean).abs() < 1e-6,
                    "{gust:?} {t} {x}"
                );
            }
        }
    }
}
