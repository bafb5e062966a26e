//! A piezoelectric energy harvester on one of the section's springs
//! (`[harvester]`, docs/method.md section 1b): a transducer of capacitance
//! `C_p` and electromechanical coupling `theta_e` across that spring,
//! discharging through a load resistance `R`.
//!
//! With `q` the coupled coordinate (plunge `h / b` in semichords, or pitch
//! `alpha` in radians), `K` its spring's stiffness, time in `1 / w_alpha`
//! (`T = w_alpha t`) and the voltage scaled as `v = V_e sqrt(C_p / K) / b`
//! (the pitch: without the `1 / b`), the circuit and the force it adds are
//!
//! ```text
//!   v' + beta v - kappa q' = 0,         beta    = 1 / (R C_p w_alpha)  (harvester.load)
//!   the force -theta_e V_e on q: the spring's restoring force becomes
//!   K (q + kappa v),                    kappa^2 = theta_e^2 / (C_p K)   (harvester.coupling)
//! ```
//!
//! (`v' + beta v + kappa q' = 0` with the force `+theta_e V_e` is the same
//! harvester with the voltage's sign reversed.)
//! so that the capacitor holds `K b^2 v^2 / 2` (the spring's energy at a
//! deflection of `v` semichords) and the load dissipates the power
//! `beta v^2` in units of `K b^2 w_alpha` (`K w_alpha` for the pitch).
//! Open circuit (`beta = 0`) stiffens the spring by `1 + kappa^2`; short
//! circuit (`beta -> infinity`) leaves it as it was.

/// Which degree of freedom's spring carries the transducer
/// (`harvester.dof`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum HarvesterDof {
    /// No harvester: the paper's section.
    #[default]
    None,
    /// On the plunge spring.
    Plunge,
    /// On the pitch spring.
    Pitch,
}

impl HarvesterDof {
    /// The case-file name of the degree of freedom.
    pub fn name(self) -> &'static str {
        match self {
            HarvesterDof::None => "none",
            HarvesterDof::Plunge => "plunge",
            HarvesterDof::Pitch => "pitch",
        }
    }
}

/// The harvester's parameters (nondimensional, see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Harvester {
    /// The coupled degree of freedom.
    pub dof: HarvesterDof,
    /// `kappa^2 = theta_e^2 / (C_p K)`, the electromechanical coupling of
    /// that spring (`harvester.coupling`, >= 0).
    pub coupling: f64,
    /// `beta = 1 / (R C_p w_alpha)`, the circuit's inverse time constant
    /// over the pitch frequency (`harvester.load`, >= 0; 0 is the open
    /// circuit, a large value the short circuit).
    pub load: f64,
}

impl Harvester {
    /// No harvester (its load the matched `beta = 1`, should one be
    /// switched on).
    pub const NONE: Harvester = Harvester {
        dof: HarvesterDof::None,
        coupling: 0.0,
        load: 1.0,
    };

    /// Whether there is a circuit (its voltage is then integrated with the
    /// section, even at zero coupling).
    pub fn is_active(&self) -> bool {
        self.dof != HarvesterDof::None
    }

    /// Number of states the circuit adds to the integrated state (0 or 1).
    pub fn states(&self) -> usize {
        usize::from(self.is_active())
    }

    /// `kappa`, the square root of the coupling.
    pub fn kappa(&self) -> f64 {
        self.coupling.max(0.0).sqrt()
    }

    /// The voltage's rate `dv/dtau` in the integrator's time (`tau`, in
    /// `l / U`), from the voltage `v` and the section's rates: `h_dot` in
    /// element lengths and `alpha_dot` in radians per `tau`. `a = 2 /
    /// Nel` (the element over the semichord) and `speed` the reduced
    /// velocity (`w_alpha = a / speed` in these units).
    pub fn voltage_rate(&self, v: f64, h_dot: f64, alpha_dot: f64, a: f64, speed: f64) -> f64 {
        let q_dot = match self.dof {
            HarvesterDof::None => return 0.0,
            HarvesterDof::Plunge => a * h_dot,
            HarvesterDof::Pitch => alpha_dot,
        };
        -(a / speed) * self.load * v + self.kappa() * q_dot
    }

    /// The voltage as the spring sees it: the deflection `(dh, dalpha)` (element
    /// lengths, radians) whose restoring force equals the transducer's,
    /// `kappa v` of the coupled coordinate.
    pub fn deflection(&self, v: f64, a: f64) -> (f64, f64) {
        match self.dof {
            HarvesterDof::None => (0.0, 0.0),
            HarvesterDof::Plunge => (self.kappa() * v / a, 0.0),
            HarvesterDof::Pitch => (0.0, self.kappa() * v),
        }
    }

    /// The instantaneous electrical power `beta v^2`, in units of `K b^2
    /// w_alpha` (plunge) or `K w_alpha` (pitch).
    pub fn power(&self, v: f64) -> f64 {
        if self.is_active() {
            self.load * v * v
        } else {
            0.0
        }
    }

    /// The mean power of a prescribed harmonic motion of the coupled
    /// coordinate, amplitude `amplitude` (semichords or radians) at
    /// frequency `frequency` (over `w_alpha`), once the circuit's transient
    /// has decayed: `kappa^2 beta w^2 X^2 / (2 (w^2 + beta^2))`.
    pub fn harmonic_mean_power(&self, amplitude: f64, frequency: f64) -> f64 {
        let (w2, b) = (frequency * frequency, self.load);
        self.coupling * b * w2 * amplitude * amplitude / (2.0 * (w2 + b * b))
    }

    /// The load `beta` that maximises [`Self::harmonic_mean_power`] at
    /// frequency `frequency`: `beta = w` (the circuit's time constant
    /// matched to the motion's period).
    pub fn optimal_load(frequency: f64) -> f64 {
        frequency.abs()
    }
}

/// The dimensional scales of a harvester whose physical parameters are
/// known (the optional keys `harvester.capacitance_f`, `stiffness_si`,
/// `semichord_m`, `pitch_frequency_rad_s`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dimensional {
    /// Volts per unit of the nondimensional voltage: `b sqrt(K / C_p)`
    /// (plunge) or `sqrt(K / C_p)` (pitch).
    pub volts: f64,
    /// Watts per unit of the nondimensional power: `K b^2 w_alpha`
    /// (plunge) or `K w_alpha` (pitch).
    pub watts: f64,
    /// The load resistance `R = 1 / (beta C_p w_alpha)`, ohms.
    pub resistance_ohm: f64,
}

impl Harvester {
    /// The dimensional scales from the capacitance `C_p` (F), the coupled
    /// spring's stiffness `K` (N/m for the plunge, N m/rad for the pitch),
    /// the semichord `b` (m) and `w_alpha` (rad/s); `None` without a
    /// harvester.
    pub fn dimensional(
        &self,
        capacitance: f64,
        stiffness: f64,
        semichord: f64,
        pitch_frequency: f64,
    ) -> Option<Dimensional> {
        let length = match self.dof {
            HarvesterDof::None => return None,
            HarvesterDof::Plunge => semichord,
            HarvesterDof::Pitch => 1.0,
        };
        Some(Dimensional {
            volts: length * (stiffness / capacitance).sqrt(),
            watts: stiffness * length * length * pitch_frequency,
            resistance_ohm: 1.0 / (self.load * capacitance * pitch_frequency),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The circuit's steady response to a harmonic plunge, integrated
    /// here by a fine RK4 independently of the solver, gives the closed
    /// form's mean power; the optimum load is the frequency.
    #[test]
    fn harmonic_power_matches_a_direct_integration() {
        let hv = Harvester {
            dof: HarvesterDof::Plunge,
            coupling: 0.05,
            load: 0.3,
        };
        let (x, w) = (0.2, 0.7);
        let q_dot = |t: f64| x * w * (w * t).cos();
        let rate = |t: f64, v: f64| -hv.load * v + hv.kappa() * q_dot(t);
        let (dt, mut v, mut t) = (1e-3, 0.0, 0.0);
        let period = 2.0 * std::f64::consts::PI / w;
        let (mut energy, mut time) = (0.0, 0.0);
        while t < 40.0 * period {
            let k1 = rate(t, v);
            let k2 = rate(t + 0.5 * dt, v + 0.5 * dt * k1);
            let k3 = rate(t + 0.5 * dt, v + 0.5 * dt * k2);
            let k4 = rate(t + dt, v + dt * k3);
            let v1 = v + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
            if t >= 30.0 * period {
                energy += 0.5 * dt * (hv.power(v) + hv.power(v1));
                time += dt;
            }
            v = v1;
            t += dt;
        }
        let mean = energy / time;
        let exact = hv.harmonic_mean_power(x, w);
        assert!((mean - exact).abs() < 2e-3 * exact, "{mean} {exact}");
        let p = |b: f64| Harvester { load: b, ..hv }.harmonic_mean_power(x, w);
        let best = Harvester::optimal_load(w);
        assert!(p(best) > p(0.9 * best) && p(best) > p(1.1 * best));
    }

    /// In the integrator's units the rate is the module's equation: one
    /// unit of `tau` is `a / V` units of `w_alpha t`.
    #[test]
    fn rates_and_deflections_in_the_integrators_units() {
        let hv = Harvester {
            dof: HarvesterDof::Plunge,
            coupling: 0.04,
            load: 2.0,
        };
        let (a, speed) = (0.1, 2.0);
        // q' = dq/dT = (V / a) a h_dot = V h_dot; v' = -beta v + kappa q'.
        let (v, h_dot) = (0.3, 0.01);
        let expected = (a / speed) * (-2.0 * v + 0.2 * speed * h_dot);
        assert!((hv.voltage_rate(v, h_dot, 5.0, a, speed) - expected).abs() < 1e-15);
        assert_eq!(hv.deflection(v, a), (0.2 * v / a, 0.0));
        let pitch = Harvester {
            dof: HarvesterDof::Pitch,
            ..hv
        };
        assert_eq!(pitch.deflection(v, a), (0.0, 0.2 * v));
        assert_eq!(Harvester::NONE.voltage_rate(1.0, 1.0, 1.0, a, speed), 0.0);
        assert_eq!(Harvester::NONE.power(3.0), 0.0);
    }
}
