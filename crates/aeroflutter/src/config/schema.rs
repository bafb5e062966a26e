//! The case-file schema: the `*Keys` structs, one per section of a case
//! file, each field a case key of the same name, with the paper's Table 1
//! case as every default (`cases/table1.toml` lists them with their units,
//! `config::reference` gives the meanings and allowed ranges, `docs/keys.md`).

// The fields are the case keys themselves, documented once in
// `cases/table1.toml` and `config::reference`, not twice.
#![allow(missing_docs)]

use super::{core_name, round_deg};
use crate::aero::lattice::{Amalgamation, FarWake};
use crate::analysis::flutter::FlutterOptions;
use crate::analysis::lco::SettleOptions;
use crate::{AeroModel, Case};
use serde::{Deserialize, Serialize};
/// The default `aero.lesp_critical`: the flat plate's critical
/// leading-edge suction parameter of Ramesh et al. (J. Fluid Mech. 751,
/// 2014), a property of the leading edge's shape and the Reynolds number.
pub const DEFAULT_LESP_CRITICAL: f64 = 0.19;

/// The defaults of `aero.amalgamate_beyond_chords` and
/// `aero.amalgamate_tolerance` (used when `aero.far_wake = "amalgamate"`).
pub const DEFAULT_AMALGAMATION: Amalgamation = Amalgamation::DEFAULT;

/// A case file as written by the user: nondimensional units of the paper,
/// angles in degrees. Every key has a default (the paper's Table 1 case).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CaseFile {
    pub section: SectionKeys,
    pub structure: StructureKeys,
    pub flow: FlowKeys,
    pub aero: AeroKeys,
    pub initial: InitialKeys,
    pub run: RunKeys,
    pub motion: MotionKeys,
    pub output: OutputKeys,
    pub flutter: FlutterKeys,
    pub lco: LcoKeys,
    pub linear: LinearKeys,
    pub harvester: HarvesterKeys,
    pub gust: GustKeys,
    /// `[rig]`: a wind-tunnel rig in SI units, an alternative to
    /// `[section]` and the pitch spring and damping keys of `[structure]`
    /// (every key 0: no rig).
    pub rig: crate::rig::RigParameters,
    /// `[flap]`: a trailing-edge flap, the third degree of freedom
    /// (`hinge = 1`, the trailing edge, its default: no flap; the table is
    /// then left out of resolved cases).
    #[serde(skip_serializing_if = "FlapKeys::is_absent")]
    pub flap: FlapKeys,
}

/// `[flap]`: a trailing-edge flap hinged at `hinge` semichords from
/// mid-chord (Theodorsen's c; 1, the default, is the trailing edge: no
/// flap).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FlapKeys {
    pub hinge: f64,
    /// `w_beta / w_alpha`.
    pub frequency_ratio: f64,
    /// `x_beta = S_beta / (m b)` about the hinge, semichords.
    pub static_unbalance: f64,
    /// `r_beta` about the hinge, semichords.
    pub radius_of_gyration: f64,
    /// Viscous damping ratio `zeta_beta`.
    pub damping: f64,
    /// Freeplay half-width, degrees.
    pub freeplay_deg: f64,
    /// Cubic hinge stiffness: moment `k_b (beta + c beta^3)`.
    pub cubic: f64,
    /// Static deflection, degrees, trailing edge down.
    pub preset_deg: f64,
    /// Initial deflection of the free response, degrees.
    pub initial_deg: f64,
    /// `"free"`, `"fixed"` (held at `preset_deg`) or `"harmonic"` (driven,
    /// the section held).
    pub motion: String,
    /// `harmonic`: the amplitude, degrees.
    pub amplitude_deg: f64,
    /// `harmonic`: the reduced frequency `k = w b / U`.
    pub reduced_frequency: f64,
}

impl FlapKeys {
    /// Whether the table describes no flap (the hinge at the trailing
    /// edge, every other key at its default).
    pub fn is_absent(&self) -> bool {
        *self == FlapKeys::default()
    }
}

impl Default for FlapKeys {
    fn default() -> Self {
        FlapKeys {
            hinge: 1.0,
            frequency_ratio: 1.0,
            static_unbalance: 0.0,
            radius_of_gyration: 0.0,
            damping: 0.0,
            freeplay_deg: 0.0,
            cubic: 0.0,
            preset_deg: 0.0,
            initial_deg: 0.0,
            motion: "free".into(),
            amplitude_deg: 1.0,
            reduced_frequency: 0.2,
        }
    }
}

/// `[gust]`: a vertical gust travelling with the freestream (`kind =
/// "none"`: none).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GustKeys {
    /// `"none"`, `"sharp_edged"`, `"one_minus_cosine"`, `"sinusoidal"`,
    /// `"von_karman"`.
    pub kind: String,
    /// Vertical gust velocity over `U`, positive up.
    pub amplitude: f64,
    /// Von Karman: the RMS vertical velocity over `U`.
    pub intensity: f64,
    /// 1-cosine: the gust's length, chords.
    pub length_chords: f64,
    /// Sinusoidal: `k = w b / U`.
    pub reduced_frequency: f64,
    /// Von Karman: the turbulence scale length, chords.
    pub scale_chords: f64,
    /// Von Karman: the random field's seed.
    pub seed: i64,
    /// When the front reaches the leading edge, semichords travelled.
    pub arrival_s: f64,
    /// The wake's vortices move with the gust too.
    pub convect_wake: bool,
}

/// `[harvester]`: a piezoelectric harvester on one spring (`dof = "none"`:
/// the paper's section). The scaling is that of `crate::harvester`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct HarvesterKeys {
    /// `"none"`, `"plunge"` or `"pitch"`.
    pub dof: String,
    /// `kappa^2 = theta^2 / (C_p K)`.
    pub coupling: f64,
    /// `beta = 1 / (R C_p w_alpha)`.
    pub load: f64,
    /// Optional, for dimensional outputs: the transducer's capacitance, F.
    pub capacitance_f: f64,
    /// Optional: the coupled spring's stiffness, N/m (plunge) or N m/rad (pitch).
    pub stiffness_si: f64,
    /// Optional: the semichord `b`, m.
    pub semichord_m: f64,
    /// Optional: the pitch frequency `w_alpha`, rad/s.
    pub pitch_frequency_rad_s: f64,
}

/// `[linear]`: the linearised model (`stability`, `flutter --method eigen`,
/// the error bars).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LinearKeys {
    /// Explicit perturbation wake, chords behind the trailing edge.
    pub wake_length: f64,
    /// The far wake beyond it in closed form.
    pub far_wake: bool,
    /// At least this many wavelengths of the mode sought.
    pub wake_wavelengths: f64,
}

/// `[lco]`: steady-state detection of limit cycles (`lco`, `bifurcation`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct LcoKeys {
    pub tolerance: f64,
    pub settle_cycles: i64,
    pub min_cycles: i64,
    pub max_cycles: i64,
    pub measure_cycles: i64,
    pub rest_amplitude_deg: f64,
    /// The cycles' discretisation error bars: `"auto"`, `"off"`, `"full"`.
    pub error_bar: String,
}

/// `[flutter]`: damping identification and the flutter search.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FlutterKeys {
    pub tolerance: f64,
    pub cycles: f64,
    pub skip_cycles: f64,
    pub hold_semichords: f64,
    pub speed_min: f64,
    pub speed_max: f64,
    pub error_tolerance: f64,
    pub start: String,
}

/// `[section]`: the structural groups.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SectionKeys {
    pub mass_ratio: f64,
    pub frequency_ratio: f64,
    pub radius_of_gyration: f64,
    pub elastic_axis: f64,
    pub cg_offset: f64,
    /// `m_T / m_w`: the heave mass over the wing's (1: the paper's).
    pub heave_mass_ratio: f64,
}

/// `[structure]`: nonlinear springs and structural damping (all 0: the
/// paper's linear, undamped structure).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct StructureKeys {
    /// Cubic pitch stiffness `c`: moment `k_a (alpha + c alpha^3)`.
    pub pitch_cubic: f64,
    /// Quadratic pitch stiffness `q`: moment gains `k_a q alpha^2`.
    pub pitch_quadratic: f64,
    /// Quintic pitch stiffness `c5`: moment gains `k_a c5 alpha^5`.
    pub pitch_quintic: f64,
    /// Cubic plunge stiffness: force `k_h (h + c h^3 / b^2)`.
    pub plunge_cubic: f64,
    /// Pitch freeplay half-width, degrees.
    pub pitch_freeplay_deg: f64,
    /// Viscous pitch damping ratio.
    pub pitch_damping: f64,
    /// Viscous plunge damping ratio.
    pub plunge_damping: f64,
}

/// `[flow]`: the flight condition.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FlowKeys {
    pub reduced_velocity: f64,
    pub preset_angle_deg: f64,
    /// The flow speed in m/s of a rig (0: `reduced_velocity` is the speed).
    pub speed_m_s: f64,
}

/// `[aero]`: the vortex-lattice discretisation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AeroKeys {
    /// `"uvlm"` (the free-wake vortex lattice) or `"wagner"`.
    pub model: String,
    pub elements: i64,
    pub time_step: f64,
    pub core_model: String,
    pub core_radius: f64,
    pub shed_fraction: f64,
    pub wake_length: f64,
    pub wake_method: String,
    /// `"free"` (the paper's model) or `"amalgamate"`.
    pub far_wake: String,
    /// Chords downstream of the trailing edge beyond which vortices merge.
    pub amalgamate_beyond_chords: f64,
    /// A merging cell's size over its distance from the trailing edge.
    pub amalgamate_tolerance: f64,
    /// `"by_sign"` or `"net"`: how a merging cell's opposite signs merge.
    pub amalgamate_signs: String,
    pub fmm_order: i64,
    pub load_scheme: String,
    /// Critical leading-edge suction parameter (the attached-flow envelope).
    pub lesp_critical: f64,
    /// `"attached"` (the paper's model) or `"lesp"` (leading-edge vortex
    /// shedding by the LESP criterion).
    pub leading_edge: String,
    /// `"euler"` (the paper's) or `"heun"`: the scheme that moves the wake
    /// near the plate.
    pub near_wake_scheme: String,
    /// Sub-steps per step for the wake vortices near the plate.
    pub convection_substeps: i64,
}

/// `[initial]`: the initial state of the free response.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct InitialKeys {
    pub plunge: f64,
    /// The initial plunge in semichords (instead of `plunge`).
    pub plunge_over_b: f64,
    pub pitch_deg: f64,
    pub plunge_rate: f64,
    pub pitch_rate: f64,
    pub about_equilibrium: bool,
    pub hold_steps: i64,
}

/// `[run]`: length of the run and integrator settings.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RunKeys {
    pub steps: i64,
    pub corrector_tolerance: f64,
    pub max_corrector_iterations: i64,
    pub max_pitch_deg: f64,
    pub on_corrector_failure: String,
    pub memory_budget_mb: f64,
}

/// `[motion]`: what drives the plate.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MotionKeys {
    pub kind: String,
    pub pitch_amplitude_deg: f64,
    pub plunge_amplitude: f64,
    /// `harmonic_pitch_plunge`: plunge amplitude in chords.
    pub plunge_amplitude_chords: f64,
    /// `harmonic_pitch_plunge`: the phase by which pitch leads plunge.
    pub phase_deg: f64,
    pub reduced_frequency: f64,
}

/// `[output]`: what is written besides the defaults.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct OutputKeys {
    pub wake_every: i64,
}

impl Default for CaseFile {
    fn default() -> Self {
        let c = Case::table1();
        Self {
            section: SectionKeys {
                mass_ratio: c.section.mass_ratio,
                frequency_ratio: c.section.frequency_ratio,
                radius_of_gyration: c.section.radius_of_gyration,
                elastic_axis: c.section.elastic_axis,
                cg_offset: c.section.cg_offset,
                heave_mass_ratio: c.section.heave_mass_ratio,
            },
            structure: StructureKeys {
                pitch_cubic: c.springs.pitch_cubic,
                pitch_quadratic: c.springs.pitch_quadratic,
                pitch_quintic: c.springs.pitch_quintic,
                plunge_cubic: c.springs.plunge_cubic,
                pitch_freeplay_deg: c.springs.pitch_freeplay.to_degrees(),
                pitch_damping: c.springs.pitch_damping,
                plunge_damping: c.springs.plunge_damping,
            },
            flow: FlowKeys {
                reduced_velocity: c.reduced_velocity,
                preset_angle_deg: c.preset_angle.to_degrees(),
                speed_m_s: 0.0,
            },
            aero: AeroKeys {
                model: match c.aero_model {
                    AeroModel::Uvlm => "uvlm",
                    AeroModel::Wagner => "wagner",
                }
                .into(),
                elements: c.aero.elements as i64,
                time_step: c.aero.time_step,
                core_model: core_name(c.aero.core.model).into(),
                core_radius: c.aero.core.radius,
                shed_fraction: c.aero.shed_fraction,
                wake_length: c.aero.wake_length,
                wake_method: "auto".into(),
                far_wake: match c.aero.far_wake {
                    FarWake::Free => "free",
                    FarWake::Amalgamate(_) => "amalgamate",
                    FarWake::Frozen { .. } => "frozen",
                }
                .into(),
                amalgamate_beyond_chords: match c.aero.far_wake {
                    FarWake::Amalgamate(a) => a.beyond_chords,
                    _ => DEFAULT_AMALGAMATION.beyond_chords,
                },
                amalgamate_tolerance: match c.aero.far_wake {
                    FarWake::Amalgamate(a) => a.tolerance,
                    _ => DEFAULT_AMALGAMATION.tolerance,
                },
                amalgamate_signs: crate::config::cell_signs_name(match c.aero.far_wake {
                    FarWake::Amalgamate(a) => a.signs,
                    _ => DEFAULT_AMALGAMATION.signs,
                })
                .into(),
                load_scheme: "paper".into(),
                fmm_order: c.aero.fmm_order as i64,
                lesp_critical: DEFAULT_LESP_CRITICAL,
                leading_edge: "attached".into(),
                near_wake_scheme: crate::config::scheme_name(c.aero.near_wake.scheme).into(),
                convection_substeps: c.aero.near_wake.substeps as i64,
            },
            initial: InitialKeys {
                plunge: c.initial.h,
                plunge_over_b: 0.0,
                pitch_deg: round_deg(c.initial.alpha),
                plunge_rate: c.initial.h_dot,
                pitch_rate: round_deg(c.initial.alpha_dot),
                about_equilibrium: c.about_equilibrium,
                hold_steps: c.hold_steps as i64,
            },
            run: RunKeys {
                steps: c.steps as i64,
                corrector_tolerance: c.corrector.tolerance,
                max_corrector_iterations: c.corrector.max_iterations as i64,
                max_pitch_deg: round_deg(c.max_pitch),
                on_corrector_failure: "warn".into(),
                memory_budget_mb: 4096.0,
            },
            motion: MotionKeys {
                kind: "free".into(),
                pitch_amplitude_deg: 1.0,
                plunge_amplitude: 1.0,
                plunge_amplitude_chords: 0.0,
                phase_deg: 90.0,
                reduced_frequency: 0.2,
            },
            output: OutputKeys { wake_every: 0 },
            lco: {
                let l = SettleOptions::default();
                LcoKeys {
                    tolerance: l.tolerance,
                    settle_cycles: l.settle_cycles as i64,
                    min_cycles: l.min_cycles as i64,
                    max_cycles: l.max_cycles as i64,
                    measure_cycles: l.measure_cycles as i64,
                    rest_amplitude_deg: round_deg(l.rest_amplitude),
                    error_bar: "auto".into(),
                }
            },
            flutter: {
                let f = FlutterOptions::default();
                FlutterKeys {
                    tolerance: f.tolerance,
                    cycles: f.cycles,
                    skip_cycles: f.skip_cycles,
                    hold_semichords: f.hold_semichords,
                    speed_min: 0.0,
                    speed_max: 0.0,
                    error_tolerance: 0.01,
                    start: "steady".into(),
                }
            },
            rig: crate::rig::RigParameters::default(),
            flap: FlapKeys::default(),
            gust: GustKeys {
                kind: "none".into(),
                amplitude: 0.01,
                intensity: 0.01,
                length_chords: 10.0,
                reduced_frequency: 0.5,
                scale_chords: 100.0,
                seed: 1,
                arrival_s: 0.0,
                convect_wake: true,
            },
            harvester: HarvesterKeys {
                dof: "none".into(),
                coupling: c.harvester.coupling,
                load: c.harvester.load,
                capacitance_f: 0.0,
                stiffness_si: 0.0,
                semichord_m: 0.0,
                pitch_frequency_rad_s: 0.0,
            },
            linear: {
                let l = crate::linear::LinearOptions::default();
                LinearKeys {
                    wake_length: l.wake_length,
                    far_wake: l.far_wake,
                    wake_wavelengths: l.wake_wavelengths,
                }
            },
        }
    }
}

macro_rules! impl_default_from_case_file {
    ($($t:ident => $field:ident),*) => {
        $(impl Default for $t {
            fn default() -> Self {
                CaseFile::default().$field
            }
        })*
    };
}
impl_default_from_case_file!(
    SectionKeys => section, StructureKeys => structure, FlowKeys => flow, AeroKeys => aero, InitialKeys => initial,
    RunKeys => run, MotionKeys => motion, OutputKeys => output, FlutterKeys => flutter, LcoKeys => lco,
    LinearKeys => linear, HarvesterKeys => harvester, GustKeys => gust
);
