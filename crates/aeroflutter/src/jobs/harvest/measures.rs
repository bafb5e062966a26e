//! What a run or a limit cycle harvested: the mean electrical power over a
//! window and the voltage's amplitude, nondimensional and, when the case
//! gives the physical keys, in volts and watts (`summary.json`'s and
//! `lco.json`'s `harvester`).

use crate::config::{CaseFile, harvester::dimensional};
use crate::harvester::Harvester;
use crate::history::mean_amplitude;
use serde::Serialize;

/// The harvest over a window of samples.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HarvestMeasures {
    /// `harvester.dof`.
    pub dof: &'static str,
    /// `harvester.coupling`, `kappa^2`.
    pub coupling: f64,
    /// `harvester.load`, `beta`.
    pub load: f64,
    /// Mean electrical power `beta <v^2>` over the window, in units of
    /// `K b^2 w_alpha` (`K w_alpha` for the pitch).
    pub mean_power: f64,
    /// Half the voltage's peak-to-peak over the window (nondimensional, as
    /// in the history's `voltage`).
    pub voltage_amplitude: f64,
    /// The voltage's RMS about zero over the window.
    pub voltage_rms: f64,
    /// `mean_power` in watts (when the physical keys are given).
    pub mean_power_w: Option<f64>,
    /// `voltage_amplitude` in volts (when the physical keys are given).
    pub voltage_amplitude_v: Option<f64>,
    /// The load resistance `1 / (beta C_p w_alpha)`, ohms (when the
    /// physical keys are given).
    pub resistance_ohm: Option<f64>,
    /// The units of `mean_power` and the voltage.
    pub units: &'static str,
}

/// The units the nondimensional harvest is given in.
pub const HARVEST_UNITS: &str = "power in K b^2 w_alpha (K w_alpha for the pitch), K the coupled \
     spring's stiffness; voltage V_e sqrt(C_p / K) / b (without 1 / b for the pitch)";

impl HarvestMeasures {
    /// The measures of the samples `voltage` and `power` of a run of the
    /// case `file` with harvester `harvester`; `None` without a
    /// harvester or samples.
    pub fn of(
        file: &CaseFile,
        harvester: &Harvester,
        voltage: &[f64],
        power: &[f64],
    ) -> Option<Self> {
        if !harvester.is_active() || voltage.is_empty() || power.is_empty() {
            return None;
        }
        let mean_power = power.iter().sum::<f64>() / power.len() as f64;
        let voltage_amplitude = mean_amplitude(voltage).amplitude;
        let voltage_rms =
            (voltage.iter().map(|v| v * v).sum::<f64>() / voltage.len() as f64).sqrt();
        let si = dimensional(&file.harvester, harvester);
        Some(HarvestMeasures {
            dof: harvester.dof.name(),
            coupling: harvester.coupling,
            load: harvester.load,
            mean_power,
            voltage_amplitude,
            voltage_rms,
            mean_power_w: si.map(|d| mean_power * d.watts),
            voltage_amplitude_v: si.map(|d| voltage_amplitude * d.volts),
            resistance_ohm: si.map(|d| d.resistance_ohm),
            units: HARVEST_UNITS,
        })
    }
}
