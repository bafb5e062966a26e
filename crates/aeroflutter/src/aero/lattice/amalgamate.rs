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
//! Vortices within `D` are not merged. Vortices of opposite signs in one
//! cell are merged apart by default ([`CellSigns::BySign`]: the centroid
//! of a circulation that cancels is not defined). With leading-edge
//! shedding the default is [`CellSigns::Net`], one vortex of the cell's
//! net circulation: a separated wake mixes both signs in one cell, and
//! merging them apart turns a mixed cloud, whose signs drift apart
//! slowly, into a tight pair of strong opposite vortices, a dipole that
//! crosses the plane at `G / (2 pi s)` (a pair of +164 and -163 0.37
//! chord apart, 18 chords downstream and 22 to the side, came back
//! through a plate held at 20 deg in 230 steps, and its lift spiked to
//! -52; see docs/models.md). The net vortex keeps the cell's circulation but not
//! its dipole moment, whose field at a distance `d` is at most `tol` of
//! the cell's gross circulation's.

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
    /// What becomes of a cell's vortices of opposite signs
    /// (`aero.amalgamate_signs`).
    pub signs: CellSigns,
}

/// How a far-wake cell's vortices of opposite signs merge
/// (`aero.amalgamate_signs`).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum CellSigns {
    /// Each sign into its own vortex (`"by_sign"`, the attached flow's
    /// default): the circulation of each sign and its first moments
    /// kept.
    BySign,
    /// All of them into one vortex of their net circulation at the
    /// centroid of `|G|` (`"net"`, shedding's default): the circulation
    /// kept, the cell's dipole moment dropped.
    Net,
}

impl FarWake {
    /// The rule in a few words for a figure's caption, after a comma
    /// (`", merged beyond 20 chords"`, `", merged beyond 5 chords, signs
    /// netted"`; `", free"` for the free wake).
    pub fn caption(&self) -> String {
        match self {
            FarWake::Free => ", free".into(),
            FarWake::Amalgamate(a) => {
                let signs = match a.signs {
                    CellSigns::BySign => "",
                    CellSigns::Net => ", signs netted",
                };
                format!(", merged beyond {} chords{signs}", a.beyond_chords)
            }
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
/// `sum |G| x`, `sum |G| y`, `sum G` and its first moments `sum G x`,
/// `sum G y` (a cell of the far wake here, a period's vortices of one sign
/// in the lattice shooting's continuation).
#[derive(Clone, Copy)]
pub(crate) struct Sums {
    weight: f64,
    x: f64,
    y: f64,
    gamma: f64,
    moment: (f64, f64),
}

impl Sums {
    /// No vortex yet.
    pub(crate) const ZERO: Sums = Sums {
        weight: 0.0,
        x: 0.0,
        y: 0.0,
        gamma: 0.0,
        moment: (0.0, 0.0),
    };

    /// Adds the vortex `g` at `(x, y)`.
    pub(crate) fn add(&mut self, x: f64, y: f64, g: f64) {
        let w = g.abs();
        self.weight += w;
        self.x += w * x;
        self.y += w * y;
        self.gamma += g;
        self.moment = (self.moment.0 + g * x, self.moment.1 + g * y);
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
        signs: CellSigns::BySign,
    };

    /// The defaults with leading-edge shedding (`aero.leading_edge =
    /// "lesp"` and neither amalgamation key set): merging from 5 chords,
    /// in cells a twentieth of their distance, each cell's vortices into
    /// one of their net circulation. The shed clouds fill the plane rather
    /// than a sheet, and with the plain defaults a held plate at 16 deg
    /// kept 930 vortices where the attached run keeps 417, at about five
    /// times its cost; see docs/models.md for the merge's effect on the
    /// loads.
    pub const SHEDDING: Amalgamation = Amalgamation {
        beyond_chords: 5.0,
        tolerance: 0.05,
        signs: CellSigns::Net,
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
    /// cell by cell (and sign by sign with [`CellSigns::BySign`]); the
    /// survivors take the place of the oldest vortex of their cell, the
    /// rest of the order is kept.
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
            let positive = match self.signs {
                CellSigns::BySign => wake.gamma[k] >= 0.0,
                CellSigns::Net => true,
            };
            let key = self.cell(d, wake.y[k], start, positive);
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
        if self.signs == CellSigns::Net {
            // The first moments the merged vortices no longer carry (each
            // sign's are kept by sign, to rounding).
            for t in &sums {
                if let Some((x, y, g)) = t.merged() {
                    let m = &mut wake.merged_moment;
                    *m = (m.0 + t.moment.0 - g * x, m.1 + t.moment.1 - g * y);
                }
            }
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
            FarWake::Amalgamate(Amalgamation::SHEDDING).caption(),
            ", merged beyond 5 chords, signs netted"
        );
        assert_eq!(
            FarWake::Frozen { free_vortices: 30 }.caption(),
            ", 30 newest free, the rest frozen"
        );
    }

    use super::*;
    use crate::aero::lattice::kernel::{CoreModel, VortexKernel};
    use std::f64::consts::PI;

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
            signs: CellSigns::BySign,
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
                signs: CellSigns::BySign,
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
            signs: CellSigns::BySign,
        };
        assert_eq!(a.apply(&mut w, 0.0, 20.0), 1);
        assert_eq!(w.gamma, [1.5, -1.0]);
        assert!((w.x[0] - (1000.0 + 0.5 * 1000.2) / 1.5).abs() < 1e-12);
        assert_eq!((w.x[1], w.y[1]), (1000.5, 0.1));
    }

    /// With [`CellSigns::Net`] a cell's vortices of both signs become one
    /// of their net circulation at the centroid of `|G|`, and a mixed
    /// cloud does not propel itself: merged by sign it becomes a dipole
    /// of its gross circulation, seven times faster than the cloud.
    #[test]
    fn net_cells_keep_the_circulation_and_make_no_dipole() {
        let mut w = Wake::default();
        w.push(1000.0, 0.0, 1.0);
        w.push(1000.5, 0.1, -1.0);
        w.push(1000.2, 0.2, 0.5);
        let net = Amalgamation {
            signs: CellSigns::Net,
            ..Amalgamation::DEFAULT
        };
        assert_eq!(net.apply(&mut w, 0.0, 20.0), 2);
        assert_eq!(w.gamma, [0.5]);
        assert!((w.x[0] - (1000.0 + 1000.5 + 0.5 * 1000.2) / 2.5).abs() < 1e-12);
        assert!((w.y[0] - (0.1 + 0.5 * 0.2) / 2.5).abs() < 1e-12);
        // The first moments the net vortex drops are kept aside.
        let (mx, my) = w.merged_moment;
        assert!((w.gamma[0] * w.x[0] + mx - (1000.0 - 1000.5 + 0.5 * 1000.2)).abs() < 1e-9);
        assert!((w.gamma[0] * w.y[0] + my - (-0.1 + 0.5 * 0.2)).abs() < 1e-12);

        // A cloud of 400 vortices of alternating sign spread over one cell
        // (94 element lengths across, 950 to 1030 downstream of the edge
        // and 5 to 85 across), the positive ones a fifth of the cell
        // below the negative ones: its gross circulation 400, its net 0.
        let frac = |k: usize, a: f64| (k as f64 * a).fract();
        let mut cloud = Wake::default();
        for k in 0..400 {
            let (sign, low) = if k % 2 == 0 { (1.0, 5.0) } else { (-1.0, 21.0) };
            cloud.push(
                950.0 + 80.0 * frac(k, 0.618_033_988_7),
                low + 64.0 * frac(k, 0.414_213_562_4),
                sign,
            );
        }
        let kernel = VortexKernel {
            model: CoreModel::Algebraic,
            radius: 1.3,
        };
        // How fast the centroid of each sign's |G| moves under the
        // wake's own velocities (the faster sign's).
        let drift = |w: &Wake| {
            let n = w.len();
            let (mut u, mut v) = (vec![0.0; n], vec![0.0; n]);
            kernel.add_velocities(&w.x, &w.y, w.sources(), &mut u, &mut v);
            [true, false]
                .iter()
                .map(|&positive| {
                    let mut m = (0.0, 0.0, 0.0);
                    for k in (0..n).filter(|&k| (w.gamma[k] > 0.0) == positive) {
                        let g = w.gamma[k].abs();
                        m = (m.0 + g * u[k], m.1 + g * v[k], m.2 + g);
                    }
                    if m.2 > 0.0 { m.0.hypot(m.1) / m.2 } else { 0.0 }
                })
                .fold(0.0, f64::max)
        };
        let merge = |signs| {
            let mut w = cloud.clone();
            Amalgamation {
                signs,
                ..Amalgamation::DEFAULT
            }
            .apply(&mut w, 0.0, 20.0);
            w
        };
        let (by_sign, netted) = (merge(CellSigns::BySign), merge(CellSigns::Net));
        let net_total: f64 = netted.gamma.iter().sum();
        assert!(net_total.abs() < 1e-12, "{net_total}");
        let (free, pair, net) = (drift(&cloud), drift(&by_sign), drift(&netted));
        eprintln!("drift: cloud {free:.4}, by sign {pair:.4}, net {net:.4}");
        // The cloud's signs drift apart at a seventh of the pair's speed,
        // about G / (2 pi s) = 200 / (2 pi 16).
        assert!(pair > 5.0 * free, "{pair} {free}");
        assert!((pair - 200.0 / (2.0 * PI * 16.0)).abs() < 0.2, "{pair}");
        assert!(net <= free, "{net} {free}");
    }
}
