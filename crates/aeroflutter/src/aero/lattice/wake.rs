//! The free wake: shed point vortices in structure-of-arrays form.

use super::kernel::Sources;

/// Which edge of the plate a wake vortex left.
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum Origin {
    /// The trailing edge (Kutta condition; every step).
    #[default]
    TrailingEdge,
    /// The leading edge (only where the LESP criterion sheds one).
    LeadingEdge,
}

impl Origin {
    /// The short name written to `wake.csv`: `te` or `le`.
    pub fn label(self) -> &'static str {
        match self {
            Origin::TrailingEdge => "te",
            Origin::LeadingEdge => "le",
        }
    }
}

/// Wake vortices: positions (element lengths, ground frame) and
/// circulations (clockwise positive), oldest first.
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Wake {
    /// Abscissae.
    pub x: Vec<f64>,
    /// Ordinates.
    pub y: Vec<f64>,
    /// Circulations.
    pub gamma: Vec<f64>,
    /// Where each vortex was shed; empty when every vortex came from the
    /// trailing edge (the attached-flow wake, and checkpoints written before
    /// leading-edge shedding existed).
    #[cfg_attr(feature = "serde", serde(default))]
    pub origin: Vec<Origin>,
    /// The first moments `(sum G x, sum G y)` (circulation times element
    /// lengths) the far-wake merge took out of the wake when it netted a
    /// cell's opposite signs ([`super::CellSigns::Net`]); zero otherwise.
    /// The flow's vortex impulse is the wake's and the plate's plus this:
    /// a dipole left to itself keeps its impulse.
    #[cfg_attr(feature = "serde", serde(default))]
    pub merged_moment: (f64, f64),
}

impl Wake {
    /// An empty wake with room for `capacity` vortices.
    pub fn with_capacity(capacity: usize) -> Self {
        Self {
            x: Vec::with_capacity(capacity),
            y: Vec::with_capacity(capacity),
            gamma: Vec::with_capacity(capacity),
            origin: Vec::new(),
            merged_moment: (0.0, 0.0),
        }
    }

    /// Number of vortices.
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// Whether the wake has no vortex.
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }

    /// Appends a vortex shed at the trailing edge.
    pub fn push(&mut self, x: f64, y: f64, gamma: f64) {
        self.x.push(x);
        self.y.push(y);
        self.gamma.push(gamma);
        if !self.origin.is_empty() {
            self.origin.push(Origin::TrailingEdge);
        }
    }

    /// Appends a vortex shed at the leading edge.
    pub fn push_leading_edge(&mut self, x: f64, y: f64, gamma: f64) {
        if self.origin.len() != self.x.len() {
            self.origin = vec![Origin::TrailingEdge; self.x.len()];
        }
        self.x.push(x);
        self.y.push(y);
        self.gamma.push(gamma);
        self.origin.push(Origin::LeadingEdge);
    }

    /// Where vortex `k` was shed.
    pub fn origin(&self, k: usize) -> Origin {
        self.origin.get(k).copied().unwrap_or_default()
    }

    /// Number of vortices shed at the leading edge.
    pub fn leading_edge_count(&self) -> usize {
        self.origin
            .iter()
            .filter(|&&o| o == Origin::LeadingEdge)
            .count()
    }

    /// Whether each vortex came from the leading edge (empty when none
    /// did).
    pub fn leading_edge_flags(&self) -> Vec<bool> {
        if self.leading_edge_count() == 0 {
            return Vec::new();
        }
        (0..self.len())
            .map(|k| self.origin(k) == Origin::LeadingEdge)
            .collect()
    }

    /// Whether the newest vortex came from the leading edge.
    pub fn newest_is_leading_edge(&self) -> bool {
        self.origin.len() == self.x.len() && self.origin.last() == Some(&Origin::LeadingEdge)
    }

    /// Total circulation (summed oldest first).
    pub fn total_circulation(&self) -> f64 {
        self.gamma.iter().sum()
    }

    /// Removes every vortex with `x > limit` (order kept) and returns their
    /// total circulation.
    pub fn drop_beyond(&mut self, limit: f64) -> f64 {
        if !self.x.iter().any(|&x| x > limit) {
            return 0.0;
        }
        let mut removed = 0.0;
        self.rebuild(|w, i| {
            if w.x[i] > limit {
                removed += w.gamma[i];
                None
            } else {
                Some((w.x[i], w.y[i], w.gamma[i]))
            }
        });
        removed
    }

    /// Rebuilds the wake in place, in order: vortex `i` becomes `keep(self,
    /// i)` (its new position and circulation, its origin kept) or is
    /// removed (`None`). `keep` sees the vortices `i..` as they were.
    pub(crate) fn rebuild(
        &mut self,
        mut keep: impl FnMut(&Self, usize) -> Option<(f64, f64, f64)>,
    ) {
        let mut k = 0;
        let tagged = self.origin.len() == self.x.len();
        for i in 0..self.x.len() {
            if let Some((x, y, g)) = keep(self, i) {
                self.x[k] = x;
                self.y[k] = y;
                self.gamma[k] = g;
                if tagged {
                    self.origin[k] = self.origin[i];
                }
                k += 1;
            }
        }
        self.x.truncate(k);
        self.y.truncate(k);
        self.gamma.truncate(k);
        if tagged {
            self.origin.truncate(k);
        }
    }

    /// The vortices as kernel sources.
    pub fn sources(&self) -> Sources<'_> {
        Sources {
            x: &self.x,
            y: &self.y,
            gamma: &self.gamma,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Origins stay with their vortices through the far-wake truncation,
    /// and a wake without leading-edge vortices carries no tags.
    #[test]
    fn origins_follow_their_vortices() {
        let mut w = Wake::default();
        w.push(30.0, 0.0, -1.0);
        assert!(w.origin.is_empty() && w.origin(0) == Origin::TrailingEdge);
        w.push_leading_edge(5.0, 1.0, 0.3);
        w.push(40.0, 0.0, -0.5);
        w.push_leading_edge(6.0, 1.0, 0.2);
        assert_eq!(w.leading_edge_count(), 2);
        assert!(w.newest_is_leading_edge());
        let removed = w.drop_beyond(25.0);
        assert_eq!(removed, -1.5);
        assert_eq!(w.len(), 2);
        assert_eq!(w.origin, [Origin::LeadingEdge, Origin::LeadingEdge]);
        assert_eq!(w.gamma, [0.3, 0.2]);
        assert_eq!(Origin::LeadingEdge.label(), "le");
    }
}
