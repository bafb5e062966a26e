//! Far-wake amalgamation (`aero.far_wake = "amalgamate"`): the vortices
//! far downstream merged into fewer ones, so that the cost of a step stops
//! growing with the length of the run.
//!
//! Beyond `D` (`aero.amalgamate_beyond_chords`) downstream of the trailing
//! edge the plane is cut into cells whose size grows with the distance `d`
//! from the edge: columns `d in [D q^i, D q^(i+1))` with `q = 1 + tol`
//! (`tol` = `aero.amalgamate_tolerance`), each cut into rows of the
//! column's width `tol D q^i`. After every step the vortices of one sign in
//! one cell become one vortex at their circulation's centroid: the
//! circulation of each sign and its first moments `sum G x`, `sum G y` are
//! kept exactly, so the far wake's field at the plate, a distance `d` away,
//! changes only by its second moments, a relative `tol^2` of a cell's
//! field (`(tol d)^2 / d^2`). The columns up to a distance `X` number
//! `ln(X / D) / ln(q)`, so the far wake holds a number of vortices that
//! grows only with the logarithm of its length.
//!
//! Vortices of opposite signs are not merged (their centroid is not
//! defined when their circulations cancel), nor are those within `D`.

use super::wake::Wake;
use std::collections::HashMap;

/// What becomes of the far wake (the default: amalgamated at
/// [`Amalgamation::DEFAULT`]).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum FarWake {
    /// Every vortex moves freely (the paper's model).
    Free,
    /// The vortices beyond a distance merged cell by cell.
    Amalgamate(Amalgamation),
    /// Every vortex but the newest `free_vortices` moves with the
    /// freestream alone, as the linearised wake does, and induces on the
    /// plate and on the free ones: the lattice shooting's wake (a smooth
    /// map with a periodic orbit, where the rolled-up free wake's is not;
    /// see `continuation::lattice`). Not a case key.
    Frozen {
        /// Vortices kept free, the newest (one a step: the steps since
        /// they were shed).
        free_vortices: usize,
    },
}

/// The settings of [`FarWake::Amalgamate`].
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub struct Amalgamation {
    /// Vortices farther than this many chords downstream of the trailing
    /// edge are merged (`aero.amalgamate_beyond_chords`).
    pub beyond_chords: f64,
    /// A cell's size over its distance from the trailing edge
    /// (`aero.amalgamate_tolerance`): the relative error of the merged
    /// field is about its square.
    pub tolerance: f64,
}

impl FarWake {
    /// The rule in a few words for a figure's caption, after a comma
    /// (`", merged beyond 20 chords"`; `", free"` for the free wake).
    pub fn caption(&self) -> String {
        match self {
            FarWake::Free => ", free".into(),
            FarWake::Amalgamate(a) => format!(", merged beyond {} chords", a.beyond_chords),
            FarWake::Frozen { free_vortices } => {
                format!(", {free_vortices} newest free, the rest frozen")
            }
        }
    }
}

impl Default for FarWake {
    fn default() -> Self {
        FarWake::Amalgamate(Amalgamation::DEFAULT)
    }
}

/// A cell of the far wake and the sign of the vortices merged in it.
type CellKey = (i64, i64, bool);

/// The running sums of a group of vortices merged into one: `sum |G|`,
/// `sum |G| x`, `sum |G| y`, `sum G` (a cell of the far wake here, a
/// period's vortices of one sign in the lattice shooting's continuation).
#[derive(Clone, Copy)]
pub(crate) struct Sums {
    weight: f64,
    x: f64,
    y: f64,
    gamma: f64,
}

impl Sums {
    /// No vortex yet.
    pub(crate) const ZERO: Sums = Sums {
        weight: 0.0,
        x: 0.0,
        y: 0.0,
        gamma: 0.0,
    };

    /// Adds the vortex `g` at `(x, y)`.
    pub(crate) fn add(&mut self, x: f64, y: f64, g: f64) {
        let w = g.abs();
        self.weight += w;
        self.x += w * x;
        self.y += w * y;
        self.gamma += g;
    }

    /// The merged vortex `(x, y, G)`: the total circulation at the
    /// centroid of `|G|` (`None` without circulation, whose centroid is
    /// not defined).
    pub(crate) fn merged(&self) -> Option<(f64, f64, f64)> {
        (self.weight > 0.0).then(|| (self.x / self.weight, self.y / self.weight, self.gamma))
    }
}

impl Amalgamation {
    /// The defaults of `aero.amalgamate_beyond_chords` and
    /// `aero.amalgamate_tolerance`: merging from 20 chords behind the
    /// trailing edge, in cells a tenth of their distance from it.
    pub const DEFAULT: Amalgamation = Amalgamation {
        beyond_chords: 20.0,
        tolerance: 0.1,
    };

    /// The defaults with leading-edge shedding (`aero.leading_edge =
    /// "lesp"` and neither amalgamation key set): merging from 5 chords,
    /// in cells a twentieth of their distance. The shed clouds fill the
    /// plane rather than a sheet, and with the plain defaults a held plate
    /// at 16 deg kept 930 vortices where the attached run keeps 417, at
    /// about five times its cost; here 405. Against the free wake its mean
    /// lift moved by 0.04 % (the plain defaults: 0.8 %); see
    /// docs/models.md.
    pub const SHEDDING: Amalgamation = Amalgamation {
        beyond_chords: 5.0,
        tolerance: 0.05,
    };

    /// The cell of a vortex at `(x, y)`, `d = x - edge > start` from the
    /// trailing edge, with the first column starting at `start` (element
    /// lengths).
    fn cell(&self, d: f64, y: f64, start: f64, positive: bool) -> CellKey {
        let ratio = 1.0 + self.tolerance;
        let column = ((d / start).ln() / ratio.ln()).floor();
        let width = self.tolerance * start * ratio.powf(column);
        (column as i64, (y / width).floor() as i64, positive)
    }

    /// Merges the vortices of `wake` farther than
    /// [`Amalgamation::beyond_chords`] downstream of the trailing edge at
    /// abscissa `edge` (element lengths, a chord being `chord` of them),
    /// cell by cell and sign by sign; the survivors take the place of the
    /// oldest vortex of their cell, the rest of the order is kept.
    /// Returns how many vortices were merged away.
    pub fn apply(&self, wake: &mut Wake, edge: f64, chord: f64) -> usize {
        let start = self.beyond_chords * chord;
        if !wake.x.iter().any(|&x| x - edge > start) {
            return 0;
        }
        let n = wake.len();
        let mut survivor: HashMap<CellKey, usize> = HashMap::new();
        // For each vortex, the index of the survivor it joins (itself if it
        // is one, `usize::MAX` within the near wake).
        let mut joins = vec![usize::MAX; n];
        let mut sums: Vec<Sums> = Vec::new();
        let mut slot = vec![usize::MAX; n];
        for k in 0..n {
            let d = wake.x[k] - edge;
            if d <= start {
                continue;
            }
            let key = self.cell(d, wake.y[k], start, wake.gamma[k] >= 0.0);
            let s = *survivor.entry(key).or_insert(k);
            joins[k] = s;
            if s == k {
                slot[k] = sums.len();
                sums.push(Sums::ZERO);
            }
            sums[slot[s]].add(wake.x[k], wake.y[k], wake.gamma[k]);
        }
        let merged = joins
            .iter()
            .enumerate()
            .filter(|&(k, &s)| s != usize::MAX && s != k)
            .count();
        if merged == 0 {
            return 0;
        }
        wake.rebuild(|w, k| {
            let s = joins[k];
            if s == usize::MAX {
                return Some((w.x[k], w.y[k], w.gamma[k]));
            }
            if s != k {
                return None;
            }
            let t = sums[slot[k]];
            // A cell of vortices without circulation keeps its first.
            Some(t.merged().unwrap_or((w.x[k], w.y[k], t.gamma)))
        });
        merged
    }
}

#[cfg(test)]
mod tests {
    /// Each rule's caption names it, the defaults' distance among them.
    #[test]
    fn captions_name_the_rule() {
        assert_eq!(FarWake::Free.caption(), ", free");
        assert_eq!(FarWake::default().caption(), ", merged beyond 20 chords");
        assert_eq!(
            FarWake::Frozen { free_vortices: 30 }.caption(),
            ", 30 newest free, the rest frozen"
        );
    }

    use super::*;
    use crate::aero::lattice::kernel::{CoreModel, VortexKernel};

    /// A scattered far wake, 20 to 400 chords of 20 elements behind an
    /// edge at x = 20, circulations of both signs.
    fn scattered(n: usize) -> Wake {
        // Fractional parts of multiples of irrationals: well spread.
        let frac = |k: usize, a: f64| (k as f64 * a).fract();
        let mut w = Wake::default();
        for k in 1..=n {
            let x = 20.0 + 8000.0 * frac(k, 0.618_033_988_7);
            let y = 200.0 * (frac(k, 0.414_213_562_4) - 0.5);
            w.push(x, y, frac(k, 0.732_050_807_6) - 0.5);
        }
        w
    }

    fn moments(w: &Wake, positive: bool) -> (f64, f64, f64) {
        let mut m = (0.0, 0.0, 0.0);
        for k in 0..w.len() {
            if (w.gamma[k] >= 0.0) == positive {
                m.0 += w.gamma[k];
                m.1 += w.gamma[k] * w.x[k];
                m.2 += w.gamma[k] * w.y[k];
            }
        }
        m
    }

    /// The circulation of each sign and its first moments are kept (to
    /// rounding), the near wake is untouched, and the count falls.
    #[test]
    fn merging_keeps_circulation_and_first_moments_by_sign() {
        let mut w = scattered(5000);
        let before = w.clone();
        let a = Amalgamation {
            beyond_chords: 20.0,
            tolerance: 0.1,
        };
        let merged = a.apply(&mut w, 20.0, 20.0);
        assert_eq!(merged, before.len() - w.len());
        assert!(
            w.len() < before.len() / 2,
            "{} of {}",
            w.len(),
            before.len()
        );
        for positive in [true, false] {
            let (m0, m1) = (moments(&before, positive), moments(&w, positive));
            let scale = before.gamma.iter().map(|g| g.abs()).sum::<f64>();
            assert!((m0.0 - m1.0).abs() < 1e-12 * scale);
            assert!((m0.1 - m1.1).abs() < 1e-12 * scale * 8000.0);
            assert!((m0.2 - m1.2).abs() < 1e-12 * scale * 8000.0);
        }
        // The near wake (within 20 chords = 400 elements) is as it was.
        let near = |w: &Wake| -> Vec<(f64, f64, f64)> {
            (0..w.len())
                .filter(|&k| w.x[k] - 20.0 <= 400.0)
                .map(|k| (w.x[k], w.y[k], w.gamma[k]))
                .collect()
        };
        assert_eq!(near(&before), near(&w));
        // A second pass merges nothing more.
        assert_eq!(a.apply(&mut w, 20.0, 20.0), 0);
    }

    /// The field at the plate (a chord of 20 elements at the origin)
    /// changes by about `tol^2` of the far wake's own field, and by less
    /// for a finer tolerance.
    #[test]
    fn the_merged_field_at_the_plate_errs_by_the_square_of_the_tolerance() {
        let kernel = VortexKernel {
            model: CoreModel::LambOseen,
            radius: 0.05,
        };
        let before = scattered(5000);
        let tx: Vec<f64> = (0..20).map(|k| k as f64 + 0.75).collect();
        let ty = vec![0.0; 20];
        let field = |w: &Wake| {
            let (mut u, mut v) = (vec![0.0; 20], vec![0.0; 20]);
            kernel.add_velocities(&tx, &ty, w.sources(), &mut u, &mut v);
            (u, v)
        };
        let (u0, v0) = field(&before);
        let scale = u0.iter().chain(&v0).fold(0.0f64, |m, a| m.max(a.abs()));
        let mut errors = Vec::new();
        for tol in [0.2, 0.1, 0.05] {
            let mut w = before.clone();
            Amalgamation {
                beyond_chords: 20.0,
                tolerance: tol,
            }
            .apply(&mut w, 20.0, 20.0);
            let (u, v) = field(&w);
            let e = (0..20)
                .map(|i| (u[i] - u0[i]).hypot(v[i] - v0[i]))
                .fold(0.0, f64::max)
                / scale;
            assert!(e < tol * tol, "tol {tol}: relative error {e:e}");
            errors.push(e);
        }
        assert!(errors[2] < errors[0], "{errors:?}");
    }

    /// Opposite signs in one cell stay apart; a cell of one vortex is
    /// left as it is.
    #[test]
    fn opposite_signs_are_not_merged() {
        let mut w = Wake::default();
        w.push(1000.0, 0.0, 1.0);
        w.push(1000.5, 0.1, -1.0);
        w.push(1000.2, 0.2, 0.5);
        let a = Amalgamation {
            beyond_chords: 20.0,
            tolerance: 0.1,
        };
        assert_eq!(a.apply(&mut w, 0.0, 20.0), 1);
        assert_eq!(w.gamma, [1.5, -1.0]);
        assert!((w.x[0] - (1000.0 + 0.5 * 1000.2) / 1.5).abs() < 1e-12);
        assert_eq!((w.x[1], w.y[1]), (1000.5, 0.1));
    }
}
