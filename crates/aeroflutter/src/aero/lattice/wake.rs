//! The free wake: shed point vortices in structure-of-arrays form.

use super::kernel::Sources;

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
}

impl Wake {
    /// An empty wake with room for `capacity` vortices.
    pub fn with_capacity(capacity: usize) -> Self {
        Self {
            x: Vec::with_capacity(capacity),
            y: Vec::with_capacity(capacity),
            gamma: Vec::with_capacity(capacity),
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

    /// Appends a vortex.
    pub fn push(&mut self, x: f64, y: f64, gamma: f64) {
        self.x.push(x);
        self.y.push(y);
        self.gamma.push(gamma);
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
        let mut k = 0;
        for i in 0..self.x.len() {
            if self.x[i] > limit {
                removed += self.gamma[i];
            } else {
                self.x[k] = self.x[i];
                self.y[k] = self.y[i];
                self.gamma[k] = self.gamma[i];
                k += 1;
            }
        }
        self.x.truncate(k);
        self.y.truncate(k);
        self.gamma.truncate(k);
        removed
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
