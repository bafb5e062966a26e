//! A complete, typed case: everything a run needs, in the units of the
//! numerics (angles in radians, lengths in element lengths).

use crate::aero::gust::Gust;
use crate::aero::lattice::{AeroParameters, CoreModel, VortexKernel, WakeMethod};
use crate::aero::{AerodynamicModel, Inflow, ModelInfo, Pose, indicial, lattice};
use crate::error::{Checker, InvalidParameters};
use crate::hamming::CorrectorOptions;
use crate::harvester::Harvester;
use crate::motion::Motion;
use crate::section::Section;
use crate::structure::State;

/// Which aerodynamics computes the loads (`aero.model`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum AeroModel {
    /// The nonlinear free-wake vortex lattice ([`crate::aero::lattice`]): the paper's.
    #[default]
    Uvlm,
    /// Classical linear aerodynamics with Wagner's function in Jones's
    /// approximation and the apparent-mass terms ([`crate::aero::indicial`]).
    Wagner,
}

impl Case {
    /// A short name of the aerodynamic model, for figures and messages.
    pub fn aero_model_label(&self) -> &'static str {
        self.aero_info().label
    }

    /// The structure of the case (its section, springs, preset angle and
    /// element count) at reduced velocity `reduced_velocity`.
    pub fn structure(&self, reduced_velocity: f64) -> crate::structure::Structure {
        crate::structure::Structure {
            section: self.section,
            springs: self.springs,
            reduced_velocity,
            preset_angle: self.preset_angle,
            elements: self.aero.elements,
            harvester: self.harvester,
        }
    }

    /// The discretised plate: its elements and elastic axis, and the flap's
    /// elements when the section has one (the hinge on the element boundary
    /// nearest `flap.hinge`).
    pub fn plate(&self) -> lattice::Plate {
        let n = self.aero.elements;
        match self.section.flap {
            None => lattice::Plate::new(n, self.section.elastic_axis),
            Some(f) => lattice::Plate::with_flap(
                n,
                self.section.elastic_axis,
                lattice::Plate::flap_start_for(n, f.hinge),
            ),
        }
    }

    /// The plate's prescribed pose at time `tau` (`None`: a free response):
    /// the section's prescribed motion (held at its preset angle while a
    /// driven flap moves), with the flap at its preset or driven
    /// ([`crate::section::FlapMotion`]).
    pub fn prescribed_pose(&self, tau: f64) -> Option<Pose> {
        use crate::section::FlapMotion;
        let n = self.aero.elements;
        let Some(flap) = self.section.flap else {
            return self.motion.pose(tau, n, self.preset_angle);
        };
        match flap.motion {
            FlapMotion::Harmonic {
                amplitude,
                reduced_frequency,
            } => {
                let w = 2.0 * reduced_frequency / n as f64;
                let mut pose = self.motion.pose(tau, n, self.preset_angle).unwrap_or(Pose {
                    theta: self.preset_angle,
                    ..Pose::default()
                });
                pose.beta = flap.preset_angle + amplitude * (w * tau).sin();
                pose.beta_dot = amplitude * w * (w * tau).cos();
                Some(pose)
            }
            _ => self.motion.pose(tau, n, self.preset_angle).map(|mut p| {
                p.beta = flap.preset_angle;
                p
            }),
        }
    }

    /// The prescribed flap acceleration `beta''` at `tau` (0 unless the flap
    /// is driven).
    pub fn prescribed_flap_acceleration(&self, tau: f64) -> f64 {
        match self.section.flap.map(|f| f.motion) {
            Some(crate::section::FlapMotion::Harmonic {
                amplitude,
                reduced_frequency,
            }) => {
                let w = 2.0 * reduced_frequency / self.aero.elements as f64;
                -amplitude * w * w * (w * tau).sin()
            }
            _ => 0.0,
        }
    }

    /// What the case's aerodynamic model is and can do.
    pub fn aero_info(&self) -> ModelInfo {
        match self.aero_model {
            AeroModel::Uvlm => lattice::INFO,
            AeroModel::Wagner => indicial::INFO,
        }
    }

    /// The model the case asks for (`aero.model`), about to start at
    /// `pose`: the one place where the choice of model is read.
    pub fn build_model(&self, pose: Pose) -> Box<dyn AerodynamicModel> {
        let inflow = Inflow::with_gust(self.gust.clone());
        match self.aero_model {
            AeroModel::Uvlm => Box::new(lattice::Aerodynamics::with_plate(
                self.aero,
                self.section.elastic_axis,
                self.plate(),
                pose,
                inflow,
            )),
            AeroModel::Wagner => {
                let model = indicial::Indicial::with_inflow(
                    self.aero.elements,
                    self.section.elastic_axis,
                    inflow,
                );
                match self.section.flap {
                    None => Box::new(model),
                    Some(f) => Box::new(model.with_flap(f.hinge)),
                }
            }
        }
    }
}

/// One simulation case.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    /// Structural groups.
    pub section: Section,
    /// Nonlinear springs and structural damping (zero: the paper's linear,
    /// undamped structure).
    pub springs: crate::structure::Springs,
    /// Reduced velocity `V = U / (b w_alpha)`.
    pub reduced_velocity: f64,
    /// Preset angle of attack `alpha0`, radians.
    pub preset_angle: f64,
    /// The aerodynamic model (`aero.model`).
    pub aero_model: AeroModel,
    /// Vortex-lattice discretisation (with [`AeroModel::Wagner`] only its
    /// element count, which sets the length unit, and its time step apply).
    pub aero: AeroParameters,
    /// Initial state (free motion only). With `about_equilibrium`, `h` and
    /// `alpha` are offsets from the static equilibrium.
    pub initial: State,
    /// Take the initial displacements as offsets from the static
    /// equilibrium at the preset angle (free motion only).
    pub about_equilibrium: bool,
    /// Hold the plate at its static position (the equilibrium with
    /// `about_equilibrium`, else `h = alpha = 0`) for this many steps while
    /// the starting vortex washes downstream, then release it with the
    /// initial state (free motion only).
    pub hold_steps: usize,
    /// What drives the plate.
    pub motion: Motion,
    /// Number of time steps.
    pub steps: usize,
    /// Corrector iteration settings.
    pub corrector: CorrectorOptions,
    /// A run stops as diverged when `|alpha|` exceeds this, radians.
    pub max_pitch: f64,
    /// A step whose corrector does not converge stops the run (`true`) or is
    /// counted and reported (`false`).
    pub fail_on_unconverged: bool,
    /// A piezoelectric harvester on one spring (`[harvester]`;
    /// [`Harvester::NONE`] by default).
    pub harvester: Harvester,
    /// A vertical gust travelling with the freestream (`[gust]`;
    /// [`Gust::NONE`] by default).
    pub gust: Gust,
}

impl Case {
    /// The paper's Table 1 case at `V = 2.0`, `alpha0 = 0`, released from a
    /// 0.5 degree pitch, 20 elements, `dtau = 1`, Lamb-Oseen core of radius
    /// 0.05 elements, shed at 0.25 of the edge's last step, the far wake
    /// amalgamated beyond 20 chords ([`crate::aero::lattice::Amalgamation::DEFAULT`];
    /// the paper's model is [`crate::aero::lattice::FarWake::Free`]), 3000 steps.
    pub fn table1() -> Self {
        Self {
            section: Section::TABLE1,
            springs: crate::structure::Springs::default(),
            reduced_velocity: 2.0,
            preset_angle: 0.0,
            aero_model: AeroModel::Uvlm,
            aero: AeroParameters {
                elements: 20,
                time_step: 1.0,
                core: VortexKernel {
                    model: CoreModel::LambOseen,
                    radius: 0.05,
                },
                shed_fraction: 0.25,
                wake_length: 0.0,
                wake_method: WakeMethod::Auto,
                far_wake: crate::aero::lattice::FarWake::default(),
                fmm_order: 24,
                load_scheme: crate::aero::lattice::LoadScheme::Paper,
                leading_edge: crate::aero::lattice::LeadingEdge::Attached,
                near_wake: crate::aero::lattice::NearWake::PAPER,
            },
            initial: State {
                alpha: 0.5f64.to_radians(),
                ..State::default()
            },
            about_equilibrium: false,
            hold_steps: 0,
            motion: Motion::Free,
            steps: 3000,
            corrector: CorrectorOptions::default(),
            max_pitch: 60f64.to_radians(),
            fail_on_unconverged: false,
            harvester: Harvester::NONE,
            gust: Gust::NONE,
        }
    }

    /// Semichord `b` in element lengths (`Nel / 2`).
    pub fn semichord(&self) -> f64 {
        0.5 * self.aero.elements as f64
    }

    /// Pitch natural frequency `w_alpha` in units of `U / l`: `2 / (Nel V)`.
    pub fn pitch_frequency(&self) -> f64 {
        self.pitch_frequency_at(self.reduced_velocity)
    }

    /// Pitch natural frequency `w_alpha` in units of `U / l` of this
    /// section at reduced velocity `reduced_velocity` (`2 / (Nel V)`): the
    /// unit of a frequency measured in steps at another speed of a sweep.
    pub fn pitch_frequency_at(&self, reduced_velocity: f64) -> f64 {
        1.0 / (self.semichord() * reduced_velocity)
    }

    /// Checks every parameter, reporting all problems at once. Angles are
    /// reported in degrees, as the case file has them.
    pub fn validate(&self) -> Result<(), InvalidParameters> {
        let mut c = Checker::default();
        c.extend(self.section.validate());
        if self.section.flap.is_some() {
            c.require(
                self.aero.leading_edge == crate::aero::lattice::LeadingEdge::Attached,
                "flap.hinge",
                self.section.flap.map_or(1.0, |f| f.hinge),
                "a flap needs aero.leading_edge = \"attached\" (leading-edge shedding is for \
                 the straight plate)",
            );
            c.require(
                self.motion == Motion::Free || self.motion == Motion::Fixed,
                "flap.hinge",
                self.section.flap.map_or(1.0, |f| f.hinge),
                "a flap runs with motion.kind = \"free\" or \"fixed\" (prescribed section \
                 motions are for the straight plate; flap.motion = \"harmonic\" drives the flap)",
            );
        }
        let sp = &self.springs;
        c.finite("structure.pitch_cubic", sp.pitch_cubic);
        c.finite("structure.pitch_quintic", sp.pitch_quintic);
        c.finite("structure.plunge_cubic", sp.plunge_cubic);
        let free = sp.pitch_freeplay.to_degrees();
        c.require(
            free.is_finite() && (0.0..45.0).contains(&free),
            "structure.pitch_freeplay_deg",
            free,
            "must satisfy 0 <= pitch_freeplay_deg < 45 (the half-width of the freeplay, degrees)",
        );
        for (key, z) in [
            ("structure.pitch_damping", sp.pitch_damping),
            ("structure.plunge_damping", sp.plunge_damping),
        ] {
            c.require(
                z.is_finite() && (0.0..=10.0).contains(&z),
                key,
                z,
                "must be a damping ratio from 0 to 10",
            );
        }
        c.greater("flow.reduced_velocity", self.reduced_velocity, 0.0);
        let deg = self.preset_angle.to_degrees();
        c.require(
            deg.is_finite() && deg.abs() < 90.0,
            "flow.preset_angle_deg",
            deg,
            "must satisfy |preset_angle_deg| < 90",
        );
        c.require(
            (2..=2000).contains(&self.aero.elements),
            "aero.elements",
            self.aero.elements,
            "must be an integer from 2 to 2000",
        );
        c.greater("aero.time_step", self.aero.time_step, 0.0);
        c.at_least("aero.core_radius", self.aero.core.radius, 0.0);
        c.at_least("aero.wake_length", self.aero.wake_length, 0.0);
        if let crate::aero::lattice::FarWake::Amalgamate(a) = self.aero.far_wake {
            let d = a.beyond_chords;
            c.require(
                d.is_finite() && (1.0..=10_000.0).contains(&d),
                "aero.amalgamate_beyond_chords",
                d,
                "must be a number of chords from 1 to 10000",
            );
            let t = a.tolerance;
            c.require(
                t.is_finite() && t > 0.0 && t <= 1.0,
                "aero.amalgamate_tolerance",
                t,
                "must satisfy 0 < amalgamate_tolerance <= 1 (a cell's size over its distance \
                 from the trailing edge)",
            );
        }
        c.require(
            (4..=60).contains(&self.aero.fmm_order),
            "aero.fmm_order",
            self.aero.fmm_order,
            "must be an integer from 4 to 60",
        );
        c.require(
            (1..=64).contains(&self.aero.near_wake.substeps),
            "aero.convection_substeps",
            self.aero.near_wake.substeps,
            "must be an integer from 1 to 64",
        );
        let f = self.aero.shed_fraction;
        c.require(
            f.is_finite() && f > 0.0 && f <= 1.0,
            "aero.shed_fraction",
            f,
            "must satisfy 0 < shed_fraction <= 1",
        );
        c.finite("initial.plunge", self.initial.h);
        c.finite("initial.pitch_deg", self.initial.alpha.to_degrees());
        c.finite("initial.plunge_rate", self.initial.h_dot);
        c.finite("initial.pitch_rate", self.initial.alpha_dot.to_degrees());
        c.require(
            self.steps >= 1,
            "run.steps",
            self.steps,
            "must be a positive integer",
        );
        c.greater("run.corrector_tolerance", self.corrector.tolerance, 0.0);
        c.require(
            self.corrector.max_iterations >= 1,
            "run.max_corrector_iterations",
            self.corrector.max_iterations,
            "must be a positive integer",
        );
        let mp = self.max_pitch.to_degrees();
        c.require(
            mp.is_finite() && mp > 0.0 && mp <= 180.0,
            "run.max_pitch_deg",
            mp,
            "must satisfy 0 < max_pitch_deg <= 180",
        );
        // An initial pitch the run's own guard would stop at once.
        let a0 = self.initial.alpha.to_degrees();
        c.require(
            !(a0.is_finite() && mp.is_finite() && a0.abs() >= mp),
            "initial.pitch_deg",
            a0,
            format!(
                "must lie within run.max_pitch_deg = {mp} (the run stops where |alpha| exceeds it); \
                 give a smaller initial.pitch_deg, or raise run.max_pitch_deg (at most 180)"
            ),
        );
        match self.motion {
            Motion::HarmonicPitch {
                amplitude,
                reduced_frequency,
            } => {
                c.finite("motion.pitch_amplitude_deg", amplitude.to_degrees());
                c.greater("motion.reduced_frequency", reduced_frequency, 0.0);
            }
            Motion::HarmonicPlunge {
                amplitude,
                reduced_frequency,
            } => {
                c.finite("motion.plunge_amplitude", amplitude);
                c.greater("motion.reduced_frequency", reduced_frequency, 0.0);
            }
            Motion::HarmonicPitchPlunge {
                pitch_amplitude,
                plunge_amplitude,
                phase,
                reduced_frequency,
            } => {
                c.finite("motion.pitch_amplitude_deg", pitch_amplitude.to_degrees());
                c.finite("motion.plunge_amplitude_chords", plunge_amplitude);
                c.finite("motion.phase_deg", phase.to_degrees());
                c.greater("motion.reduced_frequency", reduced_frequency, 0.0);
            }
            Motion::Free | Motion::Fixed => {}
        }
        let hv = &self.harvester;
        c.require(
            hv.coupling.is_finite() && (0.0..=10.0).contains(&hv.coupling),
            "harvester.coupling",
            hv.coupling,
            "must be an electromechanical coupling kappa^2 = theta^2 / (C_p K) from 0 to 10",
        );
        c.require(
            hv.load.is_finite() && hv.load >= 0.0,
            "harvester.load",
            hv.load,
            "must be a finite beta = 1 / (R C_p w_alpha) >= 0 (0: open circuit; large: short circuit)",
        );
        c.finish()
    }
}

impl Default for Case {
    fn default() -> Self {
        Self::table1()
    }
}
