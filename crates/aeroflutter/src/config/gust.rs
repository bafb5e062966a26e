//! The `[gust]` keys: the gust of the case, in the numerics' units
//! (element lengths, `l / U`).

use super::{GustKeys, one_of};
use crate::aero::gust::{Gust, GustShape};

#[derive(Clone, Copy)]
enum Kind {
    None,
    SharpEdged,
    OneMinusCosine,
    Sinusoidal,
    VonKarman,
}

/// The gust of `[gust]` for a plate of `elements` elements run for
/// `duration` (`l / U`), every problem in `problems`.
pub(super) fn gust_of(
    k: &GustKeys,
    elements: usize,
    duration: f64,
    problems: &mut Vec<String>,
) -> Gust {
    let kind = one_of(
        "gust.kind",
        &k.kind,
        &[
            ("none", Kind::None),
            ("sharp_edged", Kind::SharpEdged),
            ("one_minus_cosine", Kind::OneMinusCosine),
            ("sinusoidal", Kind::Sinusoidal),
            ("von_karman", Kind::VonKarman),
        ],
        "must be \"none\", \"sharp_edged\", \"one_minus_cosine\", \"sinusoidal\" or \
         \"von_karman\"",
        problems,
    );
    let n = elements as f64;
    let mut require = |ok: bool, key: &str, value: f64, why: &str| {
        if !ok {
            problems.push(format!("{key} = {value}: {why}"));
        }
    };
    let finite_small = |v: f64| v.is_finite() && v.abs() <= 1.0;
    require(
        k.arrival_s.is_finite() && k.arrival_s >= 0.0,
        "gust.arrival_s",
        k.arrival_s,
        "must be a finite time >= 0 (semichords travelled when the front reaches the leading edge)",
    );
    let amplitude_ok = |require: &mut dyn FnMut(bool, &str, f64, &str)| {
        require(
            finite_small(k.amplitude),
            "gust.amplitude",
            k.amplitude,
            "must be a vertical gust velocity over U with |amplitude| <= 1",
        );
    };
    let shape = match kind {
        Kind::None => GustShape::None,
        Kind::SharpEdged => {
            amplitude_ok(&mut require);
            GustShape::SharpEdged
        }
        Kind::OneMinusCosine => {
            amplitude_ok(&mut require);
            require(
                k.length_chords.is_finite() && k.length_chords > 0.0,
                "gust.length_chords",
                k.length_chords,
                "must be a gust length > 0, chords",
            );
            GustShape::OneMinusCosine {
                length: k.length_chords * n,
            }
        }
        Kind::Sinusoidal => {
            amplitude_ok(&mut require);
            require(
                k.reduced_frequency.is_finite() && k.reduced_frequency > 0.0,
                "gust.reduced_frequency",
                k.reduced_frequency,
                "must be a reduced frequency k = w b / U > 0",
            );
            GustShape::Sinusoidal {
                frequency: 2.0 * k.reduced_frequency / n,
            }
        }
        Kind::VonKarman => {
            require(
                k.intensity.is_finite() && (0.0..=1.0).contains(&k.intensity),
                "gust.intensity",
                k.intensity,
                "must be an RMS vertical velocity over U from 0 to 1",
            );
            require(
                k.scale_chords.is_finite() && k.scale_chords > 0.0,
                "gust.scale_chords",
                k.scale_chords,
                "must be a turbulence scale length > 0, chords",
            );
            if k.seed < 0 {
                problems.push(format!("gust.seed = {}: must be an integer >= 0", k.seed));
            }
            if k.intensity.is_finite() && k.scale_chords.is_finite() && k.scale_chords > 0.0 {
                GustShape::VonKarman(std::sync::Arc::new(crate::aero::turbulence::von_karman(
                    k.scale_chords * n,
                    duration + 2.0 * n,
                    k.seed.max(0) as u64,
                    2.0 * crate::aero::turbulence::MAX_REDUCED_FREQUENCY / n,
                )))
            } else {
                GustShape::None
            }
        }
    };
    if shape == GustShape::None {
        return Gust::NONE;
    }
    Gust {
        shape,
        amplitude: match kind {
            Kind::VonKarman => k.intensity,
            _ => k.amplitude,
        },
        arrival: k.arrival_s * 0.5 * n,
        convect_wake: k.convect_wake,
    }
}
