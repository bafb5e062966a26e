//! Von Karman turbulence on the free section: the time domain's RMS
//! response against the linear model's spectral integral.

mod common;

/// Von Karman turbulence (scale 10 chords, RMS 1e-3 U) on the free section
/// at 0.8 V_F, 40 000 steps at 20 elements: the RMS of the lift, pitch,
/// plunge and moment against the linear model's spectral integral, within
/// three standard errors of the run's own estimate (batch means: 20
/// batches of 1 750 steps, each about nine scale lengths, whose means of
/// the squared signal are close to independent), which must itself be
/// under 7 %.
#[test]
fn turbulence_rms_against_the_spectral_integral() {
    use aeroflutter::jobs::response::ResponseJob;
    use aeroflutter::linear::frequency::Input;
    let sets: Vec<String> = [
        "flow.reduced_velocity=1.67",
        "initial.pitch_deg=0",
        "gust.kind=\"von_karman\"",
        "gust.intensity=1e-3",
        "gust.scale_chords=10",
        "gust.convect_wake=false",
        "aero.wake_length=40",
        "run.steps=40000",
    ]
    .map(String::from)
    .to_vec();
    let resolved = aeroflutter::config::load(None, &sets).unwrap();
    let ks: Vec<f64> = (1..=1500).map(|i| 0.002 * i as f64).collect();
    let linear = ResponseJob::new(&resolved, Input::Gust, &ks)
        .unwrap()
        .run()
        .unwrap()
        .turbulence_rms
        .unwrap();
    let h = common::run(resolved.case.clone());
    let start = 5000;
    let b = resolved.case.semichord();
    let rms = |x: &[f64]| -> (f64, f64) {
        let x = &x[start..];
        let mean = x.iter().sum::<f64>() / x.len() as f64;
        let sq: Vec<f64> = x.iter().map(|v| (v - mean).powi(2)).collect();
        let batches: Vec<f64> = sq
            .chunks(sq.len() / 20)
            .take(20)
            .map(|c| c.iter().sum::<f64>() / c.len() as f64)
            .collect();
        let m = batches.iter().sum::<f64>() / 20.0;
        let var = batches.iter().map(|v| (v - m).powi(2)).sum::<f64>() / 19.0;
        let r = m.sqrt();
        (r, 0.5 * (var / 20.0).sqrt() / m)
    };
    let h_over_b: Vec<f64> = h.h.iter().map(|x| x / b).collect();
    for (name, x, expected) in [
        ("cl", &h.cl[..], linear.cl),
        ("alpha", &h.alpha[..], linear.alpha),
        ("h_over_b", &h_over_b[..], linear.h_over_b),
        ("cm", &h.cm[..], linear.cm),
    ] {
        let (r, error) = rms(x);
        eprintln!(
            "{name}: time domain RMS {r:.4e} (+- {:.1} %), spectral integral {expected:.4e} ({:+.2} %)",
            100.0 * error,
            100.0 * (r / expected - 1.0)
        );
        assert!(error < 0.07, "{name}");
        assert!((r / expected - 1.0).abs() < 3.0 * error, "{name}");
    }
}
