//! Frequency responses (`aeroflutter response`, `af.response`): the linear
//! model's lift, moment, plunge and pitch per unit harmonic input (a gust,
//! or a prescribed pitch or plunge) against the reduced frequency at the
//! case's speed and preset angle, with the exact flat-plate functions
//! beside them where the structure is held, and, for von Karman
//! turbulence, the RMS of each output from the spectral integral.

use crate::Case;
use crate::aero::gust::GustShape;
use crate::aero::turbulence::spectrum;
use crate::config::{self, InputError, Resolved};
use crate::linear::frequency::{Input, Response, response};
use crate::linear::{LinearModel, LinearOptions};
use crate::theory::gust::sears_leading_edge;
use crate::theory::harmonic_lift;
use num_complex::Complex64;
use rayon::prelude::*;
use serde::Serialize;

/// One complex amplitude as magnitude and phase.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Amplitude {
    /// `|z|`.
    pub magnitude: f64,
    /// `arg z`, degrees.
    pub phase_deg: f64,
    /// Real part.
    pub re: f64,
    /// Imaginary part.
    pub im: f64,
}

impl From<Complex64> for Amplitude {
    fn from(z: Complex64) -> Self {
        Amplitude {
            magnitude: z.norm(),
            phase_deg: z.arg().to_degrees(),
            re: z.re,
            im: z.im,
        }
    }
}

/// The response at one frequency.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ResponsePoint {
    /// Reduced frequency `k = w b / U`.
    pub reduced_frequency: f64,
    /// `w / w_alpha` (`k V`).
    pub frequency: f64,
    /// Lift coefficient per unit input.
    pub cl: Amplitude,
    /// Moment coefficient per unit input.
    pub cm: Amplitude,
    /// Plunge, semichords, per unit input (0 held).
    pub h_over_b: Amplitude,
    /// Pitch, radians, per unit input (0 held).
    pub alpha: Amplitude,
    /// The flat plate's exact lift where the structure is held: `2 pi
    /// S(k)` (Sears, referred to the leading edge) or Theodorsen's.
    pub cl_exact: Option<Amplitude>,
}

/// RMS outputs in turbulence.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct TurbulenceRms {
    /// Lift coefficient.
    pub cl: f64,
    /// Moment coefficient.
    pub cm: f64,
    /// Plunge, semichords.
    pub h_over_b: f64,
    /// Pitch, radians.
    pub alpha: f64,
    /// The gust's RMS over the frequencies integrated (just under
    /// `gust.intensity` when they cover the spectrum).
    pub gust: f64,
}

/// `response.json`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ResponseDocument {
    /// `gust`, `pitch` or `plunge`.
    pub input: &'static str,
    /// Whether the structure is held (prescribed motion, or `motion.kind =
    /// "fixed"` with a gust).
    pub held: bool,
    /// Reduced velocity.
    pub reduced_velocity: f64,
    /// Preset angle, degrees.
    pub preset_angle_deg: f64,
    /// Elements.
    pub elements: usize,
    /// One point per frequency.
    pub points: Vec<ResponsePoint>,
    /// With `gust.kind = "von_karman"` (a free section): the RMS of each
    /// output by `sigma_y^2 = int |H|^2 Phi dW` over the frequencies given.
    pub turbulence_rms: Option<TurbulenceRms>,
    /// What the numbers are per.
    pub units: &'static str,
    /// Warnings.
    pub warnings: Vec<String>,
}

/// A checked frequency-response job.
#[derive(Debug, Clone)]
pub struct ResponseJob {
    case: Case,
    input: Input,
    held: bool,
    frequencies: Vec<f64>,
    options: LinearOptions,
}

/// The names of the inputs.
pub fn input_of(name: &str) -> Result<Input, InputError> {
    match name {
        "gust" => Ok(Input::Gust),
        "pitch" => Ok(Input::Pitch),
        "plunge" => Ok(Input::Plunge),
        other => Err(InputError::from(format!(
            "--input {other}: must be \"gust\", \"pitch\" or \"plunge\""
        ))),
    }
}

impl ResponseJob {
    /// Checks the inputs: the lattice's linear model (the Wagner model's
    /// has no gust input), positive frequencies.
    pub fn new(resolved: &Resolved, input: Input, frequencies: &[f64]) -> Result<Self, InputError> {
        let case = resolved.case.clone();
        if case.aero_model != crate::AeroModel::Uvlm {
            return Err(InputError::from(
                "aero.model = \"wagner\": response takes the vortex lattice's linear model \
                 (the Wagner model's linearisation has no gust input); use aero.model = \"uvlm\""
                    .to_string(),
            ));
        }
        if frequencies.is_empty() || frequencies.iter().any(|k| !(k.is_finite() && *k > 0.0)) {
            return Err(InputError::from(format!(
                "--frequencies {frequencies:?}: must be reduced frequencies k > 0"
            )));
        }
        let (options, _) = config::linear_options(&resolved.file)?;
        let held = input != Input::Gust || case.motion == crate::Motion::Fixed;
        let mut frequencies = frequencies.to_vec();
        frequencies.sort_by(f64::total_cmp);
        frequencies.dedup();
        Ok(ResponseJob {
            case,
            input,
            held,
            frequencies,
            options,
        })
    }

    /// The responses, in parallel over the frequencies.
    pub fn run(&self) -> Result<ResponseDocument, crate::linear::LinearError> {
        let v = self.case.reduced_velocity;
        let responses: Result<Vec<Response>, _> = self
            .frequencies
            .par_iter()
            .map(|&k| {
                let options = self.options.for_mode(v, k * v);
                LinearModel::new(&self.case, v, &options)
                    .map(|m| response(&m, self.input, self.held, k))
            })
            .collect();
        let responses = responses?;
        let a = self.case.section.elastic_axis;
        let one = Complex64::new(1.0, 0.0);
        let zero = Complex64::new(0.0, 0.0);
        let exact = |k: f64| -> Option<Complex64> {
            match (self.input, self.held) {
                (Input::Gust, true) => Some(2.0 * std::f64::consts::PI * sears_leading_edge(k)),
                (Input::Pitch, _) => Some(harmonic_lift(k, a, one, zero)),
                (Input::Plunge, _) => Some(harmonic_lift(k, a, zero, one)),
                (Input::Gust, false) | (Input::Flap, _) => None,
            }
        };
        let points = responses
            .iter()
            .map(|r| ResponsePoint {
                reduced_frequency: r.reduced_frequency,
                frequency: r.reduced_frequency * v,
                cl: r.cl.into(),
                cm: r.cm.into(),
                h_over_b: r.h_over_b.into(),
                alpha: r.alpha.into(),
                cl_exact: exact(r.reduced_frequency).map(Amplitude::from),
            })
            .collect();
        let mut warnings = Vec::new();
        if self.case.preset_angle != 0.0 && self.held {
            warnings.push(
                "the exact functions (cl_exact) are the flat plate's at zero incidence".to_string(),
            );
        }
        Ok(ResponseDocument {
            input: match self.input {
                Input::Gust => "gust",
                Input::Pitch => "pitch",
                Input::Plunge => "plunge",
                Input::Flap => "flap",
            },
            held: self.held,
            reduced_velocity: v,
            preset_angle_deg: self.case.preset_angle.to_degrees(),
            elements: self.case.aero.elements,
            points,
            turbulence_rms: self.turbulence_rms(&responses),
            units: "per unit input: gust W / U at the leading edge, pitch 1 rad, plunge 1 semichord; \
                    phases referred to the input at the same instant",
            warnings,
        })
    }

    /// The RMS outputs of a von Karman gust from the spectral integral over
    /// the frequencies run (trapezoids, the response held constant below
    /// the first).
    fn turbulence_rms(&self, r: &[Response]) -> Option<TurbulenceRms> {
        let GustShape::VonKarman(field) = &self.case.gust.shape else {
            return None;
        };
        if self.input != Input::Gust || r.is_empty() {
            return None;
        }
        // The spectrum per unit wavenumber (radians per element length),
        // the scale in element lengths.
        let n = self.case.aero.elements as f64;
        let scale = field.scale;
        let sigma = self.case.gust.amplitude;
        let wavenumber = |k: f64| 2.0 * k / n;
        let mut sums = [0.0; 5];
        let mut last: Option<(f64, [f64; 5])> = None;
        let first_w = wavenumber(r[0].reduced_frequency);
        for p in r {
            let w = wavenumber(p.reduced_frequency);
            let phi = spectrum(scale, w);
            let g = [
                p.cl.norm_sqr() * phi,
                p.cm.norm_sqr() * phi,
                p.h_over_b.norm_sqr() * phi,
                p.alpha.norm_sqr() * phi,
                phi,
            ];
            match last {
                None => {
                    for i in 0..5 {
                        sums[i] += g[i] * first_w;
                    }
                }
                Some((w0, g0)) => {
                    for i in 0..5 {
                        sums[i] += 0.5 * (g[i] + g0[i]) * (w - w0);
                    }
                }
            }
            last = Some((w, g));
        }
        let rms = |i: usize| sigma * sums[i].sqrt();
        Some(TurbulenceRms {
            cl: rms(0),
            cm: rms(1),
            h_over_b: rms(2),
            alpha: rms(3),
            gust: rms(4),
        })
    }
}
