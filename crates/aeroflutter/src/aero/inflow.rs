//! The one description of the flow that reaches the plate from outside:
//! the freestream and a gust field ([`super::gust`]). Every model takes what the plate
//! sees from here (the vortex lattice at its control points, bound vortices
//! and wake; the Wagner model the freestream at its three-quarter chord and
//! the gust at the leading edge, through Kussner's function), so a
//! disturbance added here reaches them all.
//!
//! Units: velocities in `U`, positions in element lengths (ground frame),
//! time in `l / U`.

use super::gust::Gust;

/// The undisturbed flow about the plate.
#[derive(Debug, Clone, PartialEq)]
pub struct Inflow {
    /// Freestream velocity `(u, v)` over `U`: `(1, 0)`.
    pub freestream: (f64, f64),
    /// A vertical gust travelling with the freestream ([`Gust::NONE`]:
    /// none).
    pub gust: Gust,
}

impl Default for Inflow {
    fn default() -> Self {
        Self::UNIFORM
    }
}

impl Inflow {
    /// The uniform unit freestream along `+x`.
    pub const UNIFORM: Inflow = Inflow {
        freestream: (1.0, 0.0),
        gust: Gust::NONE,
    };

    /// The uniform freestream with the gust `gust`.
    pub fn with_gust(gust: Gust) -> Inflow {
        Inflow {
            gust,
            ..Inflow::UNIFORM
        }
    }

    /// The velocity of the undisturbed flow at ground point `(x, y)` and
    /// time `t`: the freestream and the gust.
    pub fn velocity(&self, t: f64, x: f64, _y: f64) -> (f64, f64) {
        if self.gust.is_active() {
            let (u, v) = self.freestream;
            (u, v + self.gust.vertical(t, x))
        } else {
            self.freestream
        }
    }

    /// The velocity that convects a wake vortex at `(x, y)`, besides what
    /// the vortices induce: the freestream, and the gust if
    /// `gust.convect_wake` (else the classical frozen wake).
    pub fn wake_velocity(&self, t: f64, x: f64, y: f64) -> (f64, f64) {
        if self.gust.convect_wake {
            self.velocity(t, x, y)
        } else {
            self.freestream
        }
    }

    /// The flow relative to a point of the plate at `(x, y)` moving with
    /// `body`, with the velocity `induced` there by the model's own
    /// vortices: `inflow + induced - body`.
    pub fn relative(
        &self,
        t: f64,
        at: (f64, f64),
        induced: (f64, f64),
        body: (f64, f64),
    ) -> (f64, f64) {
        let (u, v) = self.velocity(t, at.0, at.1);
        (u + induced.0 - body.0, v + induced.1 - body.1)
    }

    /// The normal wash `w = (inflow + induced - body) . n` at a control
    /// point of the plate with unit normal `normal`, the gust averaged over
    /// the element's length about it ([`Gust::average`]).
    pub fn normal_wash(
        &self,
        t: f64,
        at: (f64, f64),
        induced: (f64, f64),
        body: (f64, f64),
        normal: (f64, f64),
    ) -> f64 {
        let (mut u, mut v) = self.freestream;
        if self.gust.is_active() {
            v += self.gust.average(t, at.0, 1.0);
        }
        // (Summed in the order of `relative`.)
        u = u + induced.0 - body.0;
        v = v + induced.1 - body.1;
        u * normal.0 + v * normal.1
    }

    /// The freestream's normal component over `U` at a point of the plate
    /// in thin-airfoil theory (small twist `theta`, the plate along `x`):
    /// `u theta + v` (a model subtracts the body's own normal velocity; a
    /// gust enters such a model through its own lag, Kussner's function,
    /// not at one point).
    pub fn linear_normal_flow(&self, theta: f64) -> f64 {
        let (u, v) = self.freestream;
        theta * u + v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The normal wash of the freestream on a plate at twist theta is
    /// `sin(theta)` (normal `(sin, cos)`), and its thin-airfoil form theta;
    /// a plate plunging down at `v` sees `v cos(theta)` more.
    #[test]
    fn freestream_normal_wash_is_sin_theta() {
        let f = Inflow::UNIFORM;
        let theta: f64 = 0.1;
        let n = theta.sin_cos();
        let w = f.normal_wash(3.0, (1.0, 2.0), (0.0, 0.0), (0.0, 0.0), n);
        assert!((w - theta.sin()).abs() < 1e-16);
        let w = f.normal_wash(3.0, (1.0, 2.0), (0.0, 0.0), (0.0, -0.2), n);
        assert!((w - theta.sin() - 0.2 * theta.cos()).abs() < 1e-16);
        assert_eq!(f.linear_normal_flow(theta), theta);
    }
}
