use super::*;
use std::convert::Infallible;

/// Hopf normal forms `r' = r (mu + c r^2 - r^4)` (c = -1: supercritical,
/// c = +1 (and the quintic): subcritical), `theta' = 1`, with
/// `mu = parameter - 2`, integrated by RK4. Observed: `h = x, alpha = y`.
pub struct NormalForm {
    pub mu: f64,
    pub cubic: f64,
    pub quintic: f64,
    pub state: [f64; 2],
    pub t: f64,
    pub dt: f64,
}

impl NormalForm {
    pub fn supercritical() -> Self {
        Self {
            mu: 0.0,
            cubic: -1.0,
            quintic: 0.0,
            state: [0.0, 0.0],
            t: 0.0,
            dt: 0.05,
        }
    }
    pub fn subcritical() -> Self {
        Self {
            mu: 0.0,
            cubic: 1.0,
            quintic: -1.0,
            state: [0.0, 0.0],
            t: 0.0,
            dt: 0.05,
        }
    }
    fn f(&self, s: [f64; 2]) -> [f64; 2] {
        let r2 = s[0] * s[0] + s[1] * s[1];
        let g = self.mu + self.cubic * r2 + self.quintic * r2 * r2;
        [g * s[0] - s[1], s[0] + g * s[1]]
    }
}

impl LimitCycleSystem for NormalForm {
    type Error = Infallible;
    fn time_step(&self) -> f64 {
        self.dt
    }
    fn set_parameter(&mut self, value: f64) -> Result<(), Infallible> {
        self.mu = value - 2.0;
        Ok(())
    }
    fn advance(&mut self) -> Result<Observation, Infallible> {
        let h = self.dt;
        let s = self.state;
        let k1 = self.f(s);
        let k2 = self.f([s[0] + 0.5 * h * k1[0], s[1] + 0.5 * h * k1[1]]);
        let k3 = self.f([s[0] + 0.5 * h * k2[0], s[1] + 0.5 * h * k2[1]]);
        let k4 = self.f([s[0] + h * k3[0], s[1] + h * k3[1]]);
        for i in 0..2 {
            self.state[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        self.t += h;
        let [x, y] = self.state;
        let d = self.f(self.state);
        Ok(Observation {
            time: self.t,
            values: [x, y, d[0], d[1], x, y],
            lesp: 0.0,
            voltage: 0.0,
            power: 0.0,
            flap: [0.0; 3],
        })
    }
    fn kick(&mut self) {
        self.state[1] += 0.01;
    }
    fn period_guess(&self) -> f64 {
        2.0 * std::f64::consts::PI
    }
}

#[test]
fn settled_amplitude_of_the_supercritical_normal_form_is_sqrt_mu() {
    let mut nf = NormalForm::supercritical();
    nf.state = [0.01, 0.0];
    nf.set_parameter(2.09).unwrap();
    let opts = SettleOptions {
        tolerance: 1e-5,
        ..SettleOptions::default()
    };
    let c = settle(&mut nf, &opts).unwrap();
    assert!(
        c.settled && !c.at_rest,
        "{:?}",
        (c.settled, c.last_change, c.steps)
    );
    let a = 0.09f64.sqrt();
    for q in [0, 1] {
        assert!(
            (c.measures[q].amplitude / a - 1.0).abs() < 1e-4,
            "{:?}",
            c.measures[q]
        );
        assert!(c.measures[q].mean.abs() < 1e-3 * a);
        assert!((c.measures[q].rms / (a / 2f64.sqrt()) - 1.0).abs() < 1e-3);
        assert!((c.measures[q].peaks_per_period - 1.0).abs() < 0.2);
    }
    assert!((c.frequency - 1.0).abs() < 2e-3, "{}", c.frequency);
    // Below the bifurcation it comes to rest.
    nf.set_parameter(1.95).unwrap();
    let c = settle(&mut nf, &SettleOptions::default()).unwrap();
    assert!(c.at_rest);
}

/// Near the onset the amplitude approaches its limit slowly (a ratio
/// of 0.88 per cycle at mu = 0.01): a small change per cycle alone would
/// stop 0.75 % short; the envelope's extrapolation runs on until the
/// change still to come is within the tolerance, and says how much it
/// is.
#[test]
fn a_slow_approach_near_the_onset_is_run_to_the_tolerance() {
    let mut nf = NormalForm::supercritical();
    nf.state = [0.05, 0.0];
    nf.set_parameter(2.01).unwrap();
    let opts = SettleOptions {
        max_cycles: 400,
        ..SettleOptions::default()
    };
    let c = settle(&mut nf, &opts).unwrap();
    assert!(c.settled && !c.at_rest, "{c:?}");
    let a = 0.01f64.sqrt();
    let error = (c.measures[1].amplitude / a - 1.0).abs();
    eprintln!(
        "amplitude {:.6} (exact {a}), error {error:.2e}, estimated {:.2e}, predicted {:?}",
        c.measures[1].amplitude, c.amplitude_error, c.predicted_amplitude
    );
    assert!(error < 1.5 * opts.tolerance, "{error}");
    assert!(c.amplitude_error < opts.tolerance);
}

#[test]
fn a_run_that_has_not_settled_says_so() {
    let mut nf = NormalForm::supercritical();
    nf.state = [1e-3, 0.0];
    nf.set_parameter(2.002).unwrap(); // growth time 1/mu = 500: far beyond the cap
    let opts = SettleOptions {
        max_cycles: 10,
        ..SettleOptions::default()
    };
    let c = settle(&mut nf, &opts).unwrap();
    assert!(!c.settled && !c.at_rest);
    assert!(c.last_change > opts.tolerance);
}
