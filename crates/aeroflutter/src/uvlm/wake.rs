//! The free wake: shed point vortices in structure-of-arrays form.

use super::kernel::Sources;

/// Wake vortices: positions (element lengths, ground frame) and
/// circulations (clockwise positive), oldest first.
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

    /// The vortices as kernel sources.
    pub fn sources(&self) -> Sources<'_> {
        Sources {
            x: &self.x,
            y: &self.y,
            gamma: &self.gamma,
        }
    }
}
