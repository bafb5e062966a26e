//! The case keys' reference: for every key of the schema, what it means
//! (with its unit) and the values it accepts. The defaults come from the
//! schema itself ([`CaseFile::default`]); a test checks that the table
//! names every key of the schema, and only those, so that the reference
//! (`aeroflutter keys`, `docs/keys.md`) cannot drift from the code.

use super::CaseFile;

/// One row of the reference: one key, or a few that go together.
#[derive(Debug, Clone, Copy)]
pub struct KeyDoc {
    /// The dotted keys (`section.key`) the row describes.
    pub keys: &'static [&'static str],
    /// What the key means, with its unit (Markdown).
    pub meaning: &'static str,
    /// The values it accepts (Markdown).
    pub allowed: &'static str,
}

/// The sections of a case file, in the reference's order, each with a
/// line on what it holds.
pub const SECTIONS: &[(&str, &str)] = &[
    (
        "section",
        "the section's structural groups (Table 1 of the paper)",
    ),
    (
        "structure",
        "nonlinear springs and structural damping (all 0: the paper's linear, undamped structure)",
    ),
    ("flow", "the flight condition"),
    ("aero", "the aerodynamic model and its discretisation"),
    ("initial", "the initial state of a free response"),
    ("run", "the time march"),
    ("motion", "prescribed motions instead of the free response"),
    ("output", "optional outputs"),
    ("flutter", "damping identification and the flutter search"),
    (
        "lco",
        "settling and measuring limit cycles (`lco`, `bifurcation`, `harvest`)",
    ),
    (
        "linear",
        "the linearised model (`stability`, `flutter --method eigen`, the error bars)",
    ),
    ("gust", "a vertical gust travelling with the freestream"),
    ("harvester", "a piezoelectric harvester on one spring"),
    (
        "rig",
        "a wind-tunnel rig in SI units instead of `[section]` and the pitch spring and damping keys (every key 0: no rig); per unit span unless `span_m` is given, when masses, inertia, stiffnesses and damping are totals over the span; docs/case-files.md gives the conversion",
    ),
    (
        "flap",
        "a trailing-edge flap, the third degree of freedom (`hinge = 1`, the trailing edge: none); Theodorsen's notation, the flap's groups about its hinge",
    ),
];

/// Every case key's reference row, grouped by section in the order of
/// [`SECTIONS`].
pub const KEY_DOCS: &[KeyDoc] = &[
    KeyDoc {
        keys: &["section.mass_ratio"],
        meaning: "`mu = m / (pi rho b^2)`",
        allowed: "> 0",
    },
    KeyDoc {
        keys: &["section.frequency_ratio"],
        meaning: "`wbar = w_h / w_alpha`",
        allowed: ">= 0",
    },
    KeyDoc {
        keys: &["section.radius_of_gyration"],
        meaning: "`r_a`, semichords",
        allowed: "> |cg_offset| (else singular inertia)",
    },
    KeyDoc {
        keys: &["section.elastic_axis"],
        meaning: "`a`, semichords aft of mid-chord",
        allowed: "-1 to 1",
    },
    KeyDoc {
        keys: &["section.cg_offset"],
        meaning: "`x_a`, semichords aft of the elastic axis",
        allowed: "finite",
    },
    KeyDoc {
        keys: &["section.heave_mass_ratio"],
        meaning: "`m_T / m_w`: the mass that moves in plunge (wing and support) over the wing's `m`; `mu`, `r_a`, `x_a` are the wing's and `w_h = sqrt(k_h / m_T)` (1: the paper's section, whose whole mass pitches)",
        allowed: ">= 1",
    },
    KeyDoc {
        keys: &["structure.pitch_cubic"],
        meaning: "`c`: the pitch restoring moment is `k_a (g + q g^2 + c g^3)`, `g` the spring's deflection (`alpha`, less the freeplay); > 0 hardens, < 0 softens",
        allowed: "finite; a softening that leaves no static equilibrium at the case's speed and preset angle is refused",
    },
    KeyDoc {
        keys: &["structure.pitch_quadratic"],
        meaning: "`q` (per radian): the pitch moment gains `k_a q g^2`, an asymmetric spring (a rig's): the static equilibrium shifts and the cycles are asymmetric (`alpha_max_deg`, `alpha_min_deg`)",
        allowed: "finite (the same check)",
    },
    KeyDoc {
        keys: &["structure.pitch_quintic"],
        meaning: "`c5`: the pitch moment gains `k_a c5 g^5`; with a softening cubic it bounds the cycles of a subcritical Hopf bifurcation",
        allowed: "finite (the same check)",
    },
    KeyDoc {
        keys: &["structure.plunge_cubic"],
        meaning: "the plunge restoring force is `k_h (h + c h^3 / b^2)`",
        allowed: "finite (the same check)",
    },
    KeyDoc {
        keys: &["structure.pitch_freeplay_deg"],
        meaning: "`delta`: no pitch stiffness for `|alpha| <= delta` about the spring's neutral position (`alpha = 0`); outside, the spring deflects by `|alpha| - delta`, so the moment is continuous and its slope jumps. No event location: the switch is evaluated at every corrector evaluation, so a step that crosses `|alpha| = delta` is integrated at reduced order (the moment stays continuous, so the corrector still converges)",
        allowed: "0 to 45",
    },
    KeyDoc {
        keys: &["structure.pitch_damping"],
        meaning: "viscous pitch damping ratio `zeta_a` (moment `2 zeta_a w_a I_a alpha'`)",
        allowed: "0 to 10",
    },
    KeyDoc {
        keys: &["structure.plunge_damping"],
        meaning: "viscous plunge damping ratio `zeta_h` (force `2 zeta_h w_h m h'`)",
        allowed: "0 to 10",
    },
    KeyDoc {
        keys: &["flow.reduced_velocity"],
        meaning: "`V = U / (b w_alpha)`",
        allowed: "> 0",
    },
    KeyDoc {
        keys: &["flow.preset_angle_deg"],
        meaning: "`alpha0`, degrees",
        allowed: "|value| < 90",
    },
    KeyDoc {
        keys: &["flow.speed_m_s"],
        meaning: "a rig's flow speed `U`, m/s; sets `flow.reduced_velocity = U / (b w_alpha)` (0: not given)",
        allowed: "> 0, with a `[rig]` only",
    },
    KeyDoc {
        keys: &["aero.model"],
        meaning: "the aerodynamics: `\"uvlm\"` (the paper's free-wake vortex lattice) or `\"wagner\"` (classical linear aerodynamics: Wagner's function in Jones's approximation plus the apparent mass; see docs/models.md)",
        allowed: "one of these; with `\"wagner\"` every vortex-lattice key (`aero.core_model`, `core_radius`, `shed_fraction`, `wake_length`, `wake_method`, `fmm_order`, `load_scheme`, `linear.*`, `output.wake_every`) must stay at its default (a setting it would ignore is refused, naming the key)",
    },
    KeyDoc {
        keys: &["aero.elements"],
        meaning: "`Nel`, bound elements (with `\"wagner\"` only the length unit `l = c / Nel`)",
        allowed: "2 to 2000",
    },
    KeyDoc {
        keys: &["aero.time_step"],
        meaning: "`dtau`, in `l / U`",
        allowed: "> 0",
    },
    KeyDoc {
        keys: &["aero.core_model"],
        meaning: "vortex core: `\"lamb_oseen\"` (Gaussian), `\"algebraic\"` (`r^2 + delta^2`), `\"singular\"`; with `aero.leading_edge = \"lesp\"` and not set: `\"algebraic\"` (see docs/models.md)",
        allowed: "one of these",
    },
    KeyDoc {
        keys: &["aero.core_radius"],
        meaning: "`delta`, element lengths; with `aero.leading_edge = \"lesp\"` and not set: 0.065 chord (`0.065 aero.elements`: 1.3 at the default 20 elements), at least 0.5",
        allowed: ">= 0",
    },
    KeyDoc {
        keys: &["aero.near_wake_scheme"],
        meaning: "how the wake vortices within a chord of the plate move in each of `aero.convection_substeps` sub-steps of a step (the bound vortices held, the rest of the wake's velocity on them held at the step's start): `\"euler\"` (with 1 sub-step the paper's single step) or `\"heun\"` (second order). With `aero.leading_edge = \"lesp\"`, unless set: `\"heun\"` (and 2 sub-steps) (the shed layer rolls up over the plate faster than one Euler step resolves; see docs/models.md)",
        allowed: "one of these",
    },
    KeyDoc {
        keys: &["aero.convection_substeps"],
        meaning: "sub-steps per time step of `aero.near_wake_scheme` (1 with the attached flow's `\"euler\"`: the paper's step; 2 with shedding's defaults)",
        allowed: "integer from 1 to 64",
    },
    KeyDoc {
        keys: &["aero.shed_fraction"],
        meaning: "new vortex placed this fraction of the trailing edge's last step (relative to the fluid) behind the edge",
        allowed: "(0, 1]",
    },
    KeyDoc {
        keys: &["aero.wake_length"],
        meaning: "far-wake truncation: vortices more than this many chords behind the trailing edge are dropped (their circulation still counts in Kelvin's theorem); 0 keeps all. With `aero.far_wake = \"free\"`, `lco`, `bifurcation` and `harvest` use 60 unless set (with the default amalgamated far wake they keep every vortex)",
        allowed: ">= 0",
    },
    KeyDoc {
        keys: &["aero.wake_method"],
        meaning: "how the wake's velocities (on itself and on the plate) are summed: `\"direct\"` (vectorised, each pair once, parallel), the fast multipole method `\"fmm\"`, or `\"auto\"`: direct below 600 wake vortices, FMM from there (the measured crossover of whole steps; direct always with the algebraic core, whose far field is not 1/r)",
        allowed: "one of these",
    },
    KeyDoc {
        keys: &["aero.far_wake"],
        meaning: "`\"free\"`: every wake vortex moves freely (the paper's model); `\"amalgamate\"`: beyond `aero.amalgamate_beyond_chords` the vortices of one sign in one cell merge into one at their circulation's centroid, after every step (circulation and first moments kept; both signs netted with shedding, see `aero.amalgamate_signs`; the cost per step stops growing; its effect on loads, flutter speeds and cycles is below 1e-3 of them at the defaults, see docs/performance.md)",
        allowed: "one of these",
    },
    KeyDoc {
        keys: &["aero.amalgamate_beyond_chords"],
        meaning: "with `\"amalgamate\"`: chords behind the trailing edge where merging starts; with `aero.leading_edge = \"lesp\"` and neither this key nor `aero.amalgamate_tolerance` set: 5 (and the tolerance 0.05), shedding's own merge (its shed clouds fill the plane; see docs/models.md)",
        allowed: "1 to 10000",
    },
    KeyDoc {
        keys: &["aero.amalgamate_tolerance"],
        meaning: "with `\"amalgamate\"`: a merging cell's size over its distance from the trailing edge (the field's relative error is about its square)",
        allowed: "0 < tol <= 1",
    },
    KeyDoc {
        keys: &["aero.amalgamate_signs"],
        meaning: "with `\"amalgamate\"`: what becomes of a cell's vortices of opposite signs: `\"by_sign\"`, each sign into its own vortex (circulation and first moments of each sign kept; the attached flow's default) or `\"net\"`, all into one of their net circulation (with `aero.leading_edge = \"lesp\"` and this key not set, whatever the other merge keys: merged by sign, a separated wake's mixed cells became tight dipoles of strong vortices that crossed the plane and the plate; see docs/models.md)",
        allowed: "one of these",
    },
    KeyDoc {
        keys: &["aero.fmm_order"],
        meaning: "FMM expansion order (precision): largest error over the largest velocity about 1e-8 at 16, 4e-11 at 24, 1e-13 at 32, 4e-15 at 40 on wake-like sets",
        allowed: "4 to 60",
    },
    KeyDoc {
        keys: &["aero.lesp_critical"],
        meaning: "the leading-edge suction parameter beyond which the leading edge would separate (the flat plate's value of Ramesh et al., J. Fluid Mech. 751, 2014; it depends on the leading edge's shape and the Reynolds number): runs, equilibria and limit cycles beyond it are flagged",
        allowed: "> 0, up to 10",
    },
    KeyDoc {
        keys: &["aero.leading_edge"],
        meaning: "`\"attached\"` (the paper's model: the flow stays round the leading edge) or `\"lesp\"` (a vortex is shed at the leading edge in every step where |LESP| would exceed `aero.lesp_critical`; its vortex core defaults to the algebraic one of 0.065 chord, at least half an element, and its near wake to two Heun sub-steps per step; not with `aero.model = \"wagner\"`); see docs/models.md",
        allowed: "one of these",
    },
    KeyDoc {
        keys: &["aero.load_scheme"],
        meaning: "the unsteady term of the loads: `\"paper\"` (potential at each element's end, backward difference over one step: first order in the elements) or `\"second_order\"` (potential averaged over the element, second-order backward difference: second order, measured in docs/flutter.md)",
        allowed: "one of these",
    },
    KeyDoc {
        keys: &["initial.plunge"],
        meaning: "`h(0)`, element lengths",
        allowed: "finite",
    },
    KeyDoc {
        keys: &["initial.plunge_over_b"],
        meaning: "`h(0) / b`, semichords (instead of `initial.plunge`; the same whatever `aero.elements`)",
        allowed: "finite; not with a non-zero `initial.plunge`",
    },
    KeyDoc {
        keys: &["initial.pitch_deg"],
        meaning: "`alpha(0)`, degrees",
        allowed: "finite",
    },
    KeyDoc {
        keys: &["initial.plunge_rate"],
        meaning: "`dh/dtau (0)`",
        allowed: "finite",
    },
    KeyDoc {
        keys: &["initial.pitch_rate"],
        meaning: "`dalpha/dtau (0)`, degrees per unit time",
        allowed: "finite",
    },
    KeyDoc {
        keys: &["initial.about_equilibrium"],
        meaning: "`plunge` and `pitch_deg` are offsets from the static equilibrium at the preset angle (the lumped-vortex plate's steady loads: circulation `pi c sin(theta)`, centre of pressure at the quarter chord, normal force `2 pi sin(theta) cos(theta)`)",
        allowed: "true / false",
    },
    KeyDoc {
        keys: &["initial.hold_steps"],
        meaning: "hold the plate at its static position for this many steps (the starting vortex washes away), then release it with the initial state",
        allowed: ">= 0",
    },
    KeyDoc {
        keys: &["run.steps"],
        meaning: "time steps",
        allowed: ">= 1",
    },
    KeyDoc {
        keys: &["run.corrector_tolerance"],
        meaning: "corrector stops when no state component changes by more than `tol (1 + |value|)`",
        allowed: "> 0",
    },
    KeyDoc {
        keys: &["run.max_corrector_iterations"],
        meaning: "corrector cap per step; steps that hit it are counted and reported",
        allowed: ">= 1",
    },
    KeyDoc {
        keys: &["run.max_pitch_deg"],
        meaning: "`|alpha|` beyond this stops the run as diverged",
        allowed: "(0, 180]",
    },
    KeyDoc {
        keys: &["run.on_corrector_failure"],
        meaning: "a step whose corrector hits its cap is counted and reported (`\"warn\"`) or stops the run (`\"fail\"`, exit code 1)",
        allowed: "`\"warn\"`, `\"fail\"`",
    },
    KeyDoc {
        keys: &["run.memory_budget_mb"],
        meaning: "a run whose estimated memory (wake, history, snapshots) exceeds this is refused before it starts (exit code 2, with the estimate)",
        allowed: "> 0",
    },
    KeyDoc {
        keys: &["motion.kind"],
        meaning: "`\"free\"` (aeroelastic), `\"fixed\"` (held at the preset angle from rest: Wagner's problem), `\"harmonic_pitch\"` (about the elastic axis), `\"harmonic_plunge\"`, `\"harmonic_pitch_plunge\"` (both at one frequency, pitch about the elastic axis leading plunge by `phase_deg`)",
        allowed: "one of these",
    },
    KeyDoc {
        keys: &["motion.pitch_amplitude_deg"],
        meaning: "harmonic pitch amplitude, degrees (`harmonic_pitch`, `harmonic_pitch_plunge`)",
        allowed: "finite",
    },
    KeyDoc {
        keys: &["motion.plunge_amplitude"],
        meaning: "harmonic plunge amplitude, element lengths (`harmonic_plunge`)",
        allowed: "finite",
    },
    KeyDoc {
        keys: &["motion.plunge_amplitude_chords"],
        meaning: "plunge amplitude of `harmonic_pitch_plunge`, chords (positive up)",
        allowed: "finite",
    },
    KeyDoc {
        keys: &["motion.phase_deg"],
        meaning: "`harmonic_pitch_plunge`: the phase by which pitch leads plunge, degrees",
        allowed: "finite",
    },
    KeyDoc {
        keys: &["motion.reduced_frequency"],
        meaning: "`k = omega b / U` of the harmonic motions",
        allowed: "> 0",
    },
    KeyDoc {
        keys: &["output.wake_every"],
        meaning: "wake snapshot interval for `wake.npz` (0: none)",
        allowed: ">= 0",
    },
    KeyDoc {
        keys: &["flutter.tolerance"],
        meaning: "width of the final bracket on V_F",
        allowed: "> 0",
    },
    KeyDoc {
        keys: &["flutter.cycles"],
        meaning: "periods of the mode used by each identification",
        allowed: ">= 3",
    },
    KeyDoc {
        keys: &["flutter.skip_cycles"],
        meaning: "periods skipped after release (the release transient)",
        allowed: ">= 0",
    },
    KeyDoc {
        keys: &["flutter.hold_semichords"],
        meaning: "travel (semichords) at the static equilibrium before release, at non-zero preset angles",
        allowed: ">= 0",
    },
    KeyDoc {
        keys: &["flutter.speed_min", "flutter.speed_max"],
        meaning: "initial bracket on V_F (0, 0: 0.995 and 1.005 times the eigen flutter speed, or 0.97 and 1.03 times Theodorsen's if the linear model finds none); widened outwards until the damping changes sign",
        allowed: "0 < min < max",
    },
    KeyDoc {
        keys: &["flutter.start"],
        meaning: "how a damping run reaches the static equilibrium: `\"steady\"` starts in the discrete steady state (steady bound circulation, the starting vortex taken to infinity); `\"hold\"` holds the plate there for `hold_semichords` first (the earlier default; its starting vortex moves V_F at 12 degrees by up to 0.07 % with the hold length)",
        allowed: "`\"steady\"`, `\"hold\"`",
    },
    KeyDoc {
        keys: &["flutter.error_tolerance"],
        meaning: "relative discretisation error of a flutter speed above which it is flagged unconverged (warning, `\"converged\": false`)",
        allowed: "(0, 1)",
    },
    KeyDoc {
        keys: &["lco.tolerance"],
        meaning: "relative change of the cycle amplitude per cycle that counts as settled",
        allowed: "> 0",
    },
    KeyDoc {
        keys: &["lco.settle_cycles"],
        meaning: "consecutive settled cycles required",
        allowed: ">= 1",
    },
    KeyDoc {
        keys: &["lco.min_cycles", "lco.max_cycles"],
        meaning: "fewest and most cycles (of the first period guess) run for one point",
        allowed: ">= 1, >= 2",
    },
    KeyDoc {
        keys: &["lco.measure_cycles"],
        meaning: "cycles over which amplitudes, means, RMS and spectra are measured",
        allowed: ">= 1",
    },
    KeyDoc {
        keys: &["lco.rest_amplitude_deg"],
        meaning: "pitch amplitude below which the response is at rest (a steady exponential decay after a tenfold drop counts as at rest too)",
        allowed: ">= 0",
    },
    KeyDoc {
        keys: &["lco.error_bar"],
        meaning: "discretisation error bars on cycles (`lco`, `bifurcation`): \"auto\" settles the cycle again at a half and a quarter of the elements (and, where the far wake is truncated, at the case's elements with the whole wake, its far part amalgamated), \"full\" at half and twice the elements (about five times the cost), \"off\" none",
        allowed: "\"auto\", \"off\", \"full\"",
    },
    KeyDoc {
        keys: &["linear.wake_length"],
        meaning: "chords of explicit perturbation wake in the linear model",
        allowed: "0.5 to 10000",
    },
    KeyDoc {
        keys: &["linear.wake_wavelengths"],
        meaning: "and at least this many wavelengths `pi V / w` of the mode sought (0: `linear.wake_length` alone); up to 1000 chords",
        allowed: "0 to 20",
    },
    KeyDoc {
        keys: &["linear.far_wake"],
        meaning: "add the wake beyond `linear.wake_length` in closed form (a straight wake convected with the freestream)",
        allowed: "true / false",
    },
    KeyDoc {
        keys: &["gust.kind"],
        meaning: "a vertical gust travelling with the freestream: `\"sharp_edged\"`, `\"one_minus_cosine\"`, `\"sinusoidal\"` or `\"von_karman\"` turbulence; see docs/gusts-and-harvesting.md",
        allowed: "one of these",
    },
    KeyDoc {
        keys: &["gust.amplitude"],
        meaning: "its vertical velocity over `U`, positive up",
        allowed: "|value| <= 1",
    },
    KeyDoc {
        keys: &["gust.intensity"],
        meaning: "`von_karman`: the RMS vertical velocity over `U`",
        allowed: "0 to 1",
    },
    KeyDoc {
        keys: &["gust.length_chords"],
        meaning: "`one_minus_cosine`: the gust's length, chords",
        allowed: "> 0",
    },
    KeyDoc {
        keys: &["gust.reduced_frequency"],
        meaning: "`sinusoidal`: `k = w b / U`",
        allowed: "> 0",
    },
    KeyDoc {
        keys: &["gust.scale_chords"],
        meaning: "`von_karman`: the turbulence scale length `L`, chords",
        allowed: "> 0",
    },
    KeyDoc {
        keys: &["gust.seed"],
        meaning: "`von_karman`: the random field's seed (the same field on every machine)",
        allowed: ">= 0",
    },
    KeyDoc {
        keys: &["gust.arrival_s"],
        meaning: "the front reaches the leading edge after this many semichords",
        allowed: ">= 0",
    },
    KeyDoc {
        keys: &["gust.convect_wake"],
        meaning: "the wake's vortices move with the gust too (false: the classical frozen wake, as Sears and Kussner assume)",
        allowed: "true / false",
    },
    KeyDoc {
        keys: &["harvester.dof"],
        meaning: "a piezoelectric harvester on the `\"plunge\"` or the `\"pitch\"` spring (`\"none\"`: the paper's section); see docs/gusts-and-harvesting.md",
        allowed: "one of these",
    },
    KeyDoc {
        keys: &["harvester.coupling"],
        meaning: "`kappa^2 = theta^2 / (C_p K)`, the electromechanical coupling of that spring (`K` its stiffness)",
        allowed: "0 to 10",
    },
    KeyDoc {
        keys: &["harvester.load"],
        meaning: "`beta = 1 / (R C_p w_alpha)`: the circuit's inverse time constant over the pitch frequency (0: open circuit; large: short circuit)",
        allowed: ">= 0",
    },
    KeyDoc {
        keys: &[
            "harvester.capacitance_f",
            "harvester.stiffness_si",
            "harvester.semichord_m",
            "harvester.pitch_frequency_rad_s",
        ],
        meaning: "optional physical values (F; N/m for the plunge spring or N m/rad for the pitch spring; m; rad/s) for outputs in volts, watts and ohms",
        allowed: "all > 0, or all 0",
    },
    KeyDoc {
        keys: &["rig.semichord_m"],
        meaning: "semichord `b`, m",
        allowed: "> 0",
    },
    KeyDoc {
        keys: &["rig.elastic_axis"],
        meaning: "`a`, semichords aft of mid-chord (as `section.elastic_axis`)",
        allowed: "-1 to 1",
    },
    KeyDoc {
        keys: &["rig.wing_mass_kg"],
        meaning: "`m_w`, kg: the wing, what pitches",
        allowed: "> 0",
    },
    KeyDoc {
        keys: &["rig.heave_mass_kg"],
        meaning: "`m_T`, kg: everything that moves in heave (the wing and its support)",
        allowed: ">= rig.wing_mass_kg",
    },
    KeyDoc {
        keys: &["rig.pitch_inertia_kg_m2"],
        meaning: "`I_a` about the elastic axis, kg m^2",
        allowed: "> 0",
    },
    KeyDoc {
        keys: &["rig.static_unbalance_kg_m"],
        meaning: "`S_a = m_w x_a b`, kg m (> 0: centre of mass aft of the elastic axis)",
        allowed: "`S_a^2 < m_T I_a` (else the mass matrix is singular)",
    },
    KeyDoc {
        keys: &["rig.heave_stiffness_n_m"],
        meaning: "`k_h`, N/m",
        allowed: "> 0",
    },
    KeyDoc {
        keys: &["rig.pitch_stiffness_nm_rad"],
        meaning: "`k_a`, N m/rad",
        allowed: "> 0",
    },
    KeyDoc {
        keys: &["rig.pitch_stiffness_quadratic_nm_rad2"],
        meaning: "`k_a2`, N m/rad^2: the pitch moment gains `k_a2 alpha^2` (`structure.pitch_quadratic = k_a2 / k_a`)",
        allowed: "finite",
    },
    KeyDoc {
        keys: &["rig.pitch_stiffness_cubic_nm_rad3"],
        meaning: "`k_a3`, N m/rad^3: the pitch moment gains `k_a3 alpha^3` (`structure.pitch_cubic = k_a3 / k_a`)",
        allowed: "finite",
    },
    KeyDoc {
        keys: &["rig.heave_damping_ns_m"],
        meaning: "viscous heave damping `c_h`, N s/m (`structure.plunge_damping = c_h / (2 m_T w_h)`)",
        allowed: ">= 0",
    },
    KeyDoc {
        keys: &["rig.pitch_damping_nms_rad"],
        meaning: "viscous pitch damping `c_a`, N m s/rad (`structure.pitch_damping = c_a / (2 I_a w_alpha)`)",
        allowed: ">= 0",
    },
    KeyDoc {
        keys: &["rig.air_density_kg_m3"],
        meaning: "`rho`, kg/m^3",
        allowed: "> 0",
    },
    KeyDoc {
        keys: &["rig.span_m"],
        meaning: "span, m: the masses, inertia, stiffnesses and damping above are totals over it (0: per unit span, as a 2D model reads them)",
        allowed: ">= 0",
    },
    KeyDoc {
        keys: &["rig.flap_inertia_kg_m2"],
        meaning: "the flap's inertia `I_b` about its hinge, kg m^2 (`flap.radius_of_gyration = sqrt(I_b / (m_w b^2))`; 0 with the other flap keys: the flap's groups come from `[flap]`)",
        allowed: "> 0 when a rig flap key is given",
    },
    KeyDoc {
        keys: &["rig.flap_static_unbalance_kg_m"],
        meaning: "the flap's static unbalance `S_b` about its hinge, kg m (`flap.static_unbalance = S_b / (m_w b)`; positive: centre of mass aft of the hinge)",
        allowed: "finite",
    },
    KeyDoc {
        keys: &["rig.flap_stiffness_nm_rad"],
        meaning: "the hinge's stiffness `k_b`, N m/rad (`flap.frequency_ratio = sqrt(k_b / I_b) / w_alpha`)",
        allowed: ">= 0",
    },
    KeyDoc {
        keys: &["rig.flap_damping_ratio"],
        meaning: "the flap's damping ratio `zeta_b` (`flap.damping`)",
        allowed: ">= 0",
    },
    KeyDoc {
        keys: &["flap.hinge"],
        meaning: "the hinge `c`, semichords from mid-chord; moved onto the nearest element boundary (the resolved case says where); 1, the trailing edge: no flap",
        allowed: "-1 < hinge < 1, aft of the elastic axis, with at least 2 elements on each side (1: none)",
    },
    KeyDoc {
        keys: &["flap.frequency_ratio"],
        meaning: "`w_beta / w_alpha`, `w_beta = sqrt(k_beta / I_beta)` about the hinge",
        allowed: ">= 0",
    },
    KeyDoc {
        keys: &["flap.static_unbalance"],
        meaning: "`x_beta = S_beta / (m b)` about the hinge, semichords (positive: the flap's centre of mass aft of the hinge)",
        allowed: "finite; with r_beta, a positive definite mass matrix",
    },
    KeyDoc {
        keys: &["flap.radius_of_gyration"],
        meaning: "`r_beta = sqrt(I_beta / (m b^2))` about the hinge, semichords",
        allowed: "> 0 with a flap",
    },
    KeyDoc {
        keys: &["flap.damping"],
        meaning: "viscous damping ratio `zeta_beta` (hinge moment `2 zeta_beta w_beta I_beta beta'`)",
        allowed: "0 to 10",
    },
    KeyDoc {
        keys: &["flap.freeplay_deg"],
        meaning: "the flap's freeplay half-width, degrees (no hinge stiffness for `|beta| < freeplay`)",
        allowed: "0 <= freeplay_deg < 45",
    },
    KeyDoc {
        keys: &["flap.cubic"],
        meaning: "cubic hinge stiffness `c`: moment `k_beta (beta + c beta^3)` (beyond the freeplay)",
        allowed: "finite",
    },
    KeyDoc {
        keys: &["flap.preset_deg"],
        meaning: "the flap's static deflection, degrees, trailing edge down: its spring is relaxed there",
        allowed: "-90 to 90",
    },
    KeyDoc {
        keys: &["flap.motion"],
        meaning: "`\"free\"` (a third degree of freedom), `\"fixed\"` (held at `preset_deg`: the section keeps two coordinates) or `\"harmonic\"` (driven, `beta = amplitude_deg sin(w t)` about `preset_deg`, the section held; `summary.json`'s `flap.harmonics` has the loads per unit deflection)",
        allowed: "one of those",
    },
    KeyDoc {
        keys: &["flap.amplitude_deg"],
        meaning: "`harmonic`: the flap's amplitude, degrees",
        allowed: "finite",
    },
    KeyDoc {
        keys: &["flap.reduced_frequency"],
        meaning: "`harmonic`: `k = w b / U`",
        allowed: "> 0",
    },
    KeyDoc {
        keys: &["flap.initial_deg"],
        meaning: "the flap's initial deflection in a free response, degrees (from `preset_deg`)",
        allowed: "finite",
    },
];

/// Every dotted key of the schema with its default, as TOML text (`2.0`,
/// `"uvlm"`, `true`).
pub fn schema_defaults() -> Vec<(String, String)> {
    dotted_table(&super::schema_table())
}

/// Every dotted key of `file` with its value, as TOML text.
pub fn dotted_values(file: &CaseFile) -> Vec<(String, String)> {
    dotted_table(&toml::Table::try_from(file).expect("a case file serialises"))
}

/// Every dotted key of `table` with its value, as TOML text.
fn dotted_table(table: &toml::Table) -> Vec<(String, String)> {
    let mut out = Vec::new();
    for (section, keys) in table {
        if let toml::Value::Table(keys) = keys {
            for (key, value) in keys {
                out.push((format!("{section}.{key}"), value.to_string()));
            }
        }
    }
    out
}
