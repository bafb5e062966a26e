//! Geometry and kinematics of the flat plate (docs/method.md section 2).
//!
//! Body coordinate `x` runs along the chord from the leading edge (0) to the
//! trailing edge (`Nel`); the elastic axis is at `x_ea = (Nel/2)(1 + a)` and
//! stays at ground abscissa `X = x_ea`; the freestream `(1, 0)` flows past.

/// Position and velocity of the plate at one instant.
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Pose {
    /// Plunge of the elastic axis `h`, element lengths, positive up.
    pub h: f64,
    /// Total twist `theta = alpha0 + alpha`, radians, nose-up positive.
    pub theta: f64,
    /// Plunge rate.
    pub h_dot: f64,
    /// Pitch rate, radians per unit time.
    pub alpha_dot: f64,
    /// The flap's angle to the rest of the plate, radians, trailing edge
    /// down (its preset plus its deflection; 0 without a flap).
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "crate::numerics::is_zero")
    )]
    pub beta: f64,
    /// The flap's rate relative to the rest of the plate, radians per unit
    /// time.
    #[cfg_attr(
        feature = "serde",
        serde(default, skip_serializing_if = "crate::numerics::is_zero")
    )]
    pub beta_dot: f64,
}

/// The discretised plate: `Nel` lumped-vortex elements of unit length, a
/// chain of rigid segments: the plate ahead of the hinge, which pitches
/// about the elastic axis, and (with a flap) the elements behind it, which
/// turn by the pose's `beta` about the hinge.
#[derive(Debug, Clone, PartialEq)]
pub struct Plate {
    /// Number of elements `Nel`.
    pub elements: usize,
    /// Body abscissa of the elastic axis, `x_ea = (Nel/2)(1 + a)`.
    pub elastic_axis_x: f64,
    /// Body abscissae of the bound vortices, `j + 1/4`.
    pub vortex_x: Vec<f64>,
    /// Body abscissae of the control points, `j + 3/4`.
    pub control_x: Vec<f64>,
    /// The first element of the flap (`Nel` without a flap): the hinge is
    /// at body abscissa `flap_start`, an element boundary.
    pub flap_start: usize,
}

impl Plate {
    /// A plate of `elements` elements with the elastic axis at `a` semichords
    /// aft of mid-chord.
    pub fn new(elements: usize, elastic_axis: f64) -> Self {
        let n = elements as f64;
        Self {
            elements,
            elastic_axis_x: 0.5 * n * (1.0 + elastic_axis),
            vortex_x: (0..elements).map(|j| j as f64 + 0.25).collect(),
            control_x: (0..elements).map(|j| j as f64 + 0.75).collect(),
            flap_start: elements,
        }
    }

    /// [`Plate::new`] with a flap from element `flap_start` to the
    /// trailing edge (`flap_start == elements`: none).
    pub fn with_flap(elements: usize, elastic_axis: f64, flap_start: usize) -> Self {
        Self {
            flap_start: flap_start.min(elements),
            ..Self::new(elements, elastic_axis)
        }
    }

    /// Whether the plate has a flap.
    pub fn has_flap(&self) -> bool {
        self.flap_start < self.elements
    }

    /// Body abscissa of the hinge (the trailing edge without a flap).
    pub fn hinge_x(&self) -> f64 {
        self.flap_start as f64
    }

    /// The element boundary nearest a hinge at `c` semichords aft of
    /// mid-chord on a plate of `elements` elements.
    pub fn flap_start_for(elements: usize, hinge: f64) -> usize {
        (0.5 * elements as f64 * (1.0 + hinge)).round() as usize
    }

    /// Chord length in element lengths (`Nel`).
    pub fn chord(&self) -> f64 {
        self.elements as f64
    }

    /// Ground position of the body point `x`.
    pub fn position(&self, pose: &Pose, x: f64) -> (f64, f64) {
        let xh = self.hinge_x();
        if x > xh {
            let (px, py) = self.position(pose, xh);
            let (s, c) = (pose.theta + pose.beta).sin_cos();
            let e = x - xh;
            return (px + e * c, py - e * s);
        }
        let (s, c) = pose.theta.sin_cos();
        let d = x - self.elastic_axis_x;
        (self.elastic_axis_x + d * c, pose.h - d * s)
    }

    /// Ground velocity of the body point `x`.
    pub fn velocity(&self, pose: &Pose, x: f64) -> (f64, f64) {
        let xh = self.hinge_x();
        if x > xh {
            let (vx, vy) = self.velocity(pose, xh);
            let (s, c) = (pose.theta + pose.beta).sin_cos();
            let (e, w) = (x - xh, pose.alpha_dot + pose.beta_dot);
            return (vx - e * s * w, vy - e * c * w);
        }
        let (s, c) = pose.theta.sin_cos();
        let d = x - self.elastic_axis_x;
        (-d * s * pose.alpha_dot, pose.h_dot - d * c * pose.alpha_dot)
    }

    /// Unit normal `(sin theta, cos theta)` (upward for small twist).
    pub fn normal(pose: &Pose) -> (f64, f64) {
        pose.theta.sin_cos()
    }

    /// Unit tangent `(cos theta, -sin theta)`, from leading to trailing edge.
    pub fn tangent(pose: &Pose) -> (f64, f64) {
        let (s, c) = pose.theta.sin_cos();
        (c, -s)
    }

    /// The twist of element `j`'s segment: `theta`, or `theta + beta` on
    /// the flap.
    pub fn element_theta(&self, pose: &Pose, j: usize) -> f64 {
        if j >= self.flap_start {
            pose.theta + pose.beta
        } else {
            pose.theta
        }
    }

    /// Ground position of the trailing edge.
    pub fn trailing_edge(&self, pose: &Pose) -> (f64, f64) {
        self.position(pose, self.chord())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nose_up_twist_lowers_the_trailing_edge_and_rotates_about_the_axis() {
        let plate = Plate::new(10, -0.4);
        assert!((plate.elastic_axis_x - 3.0).abs() < 1e-15);
        let pose = Pose {
            h: 0.5,
            theta: 0.1,
            ..Default::default()
        };
        let (xe, ye) = plate.position(&pose, plate.elastic_axis_x);
        assert!((xe - 3.0).abs() < 1e-15 && (ye - 0.5).abs() < 1e-15);
        let (_, yt) = plate.trailing_edge(&pose);
        let (_, yl) = plate.position(&pose, 0.0);
        assert!(yt < 0.5 && yl > 0.5);
        // Velocity is the time derivative of position (finite difference).
        let moving = Pose {
            h_dot: 0.3,
            alpha_dot: 0.02,
            ..pose
        };
        let dt = 1e-6;
        let later = Pose {
            h: pose.h + 0.3 * dt,
            theta: pose.theta + 0.02 * dt,
            ..pose
        };
        let (x0, y0) = plate.position(&pose, 8.0);
        let (x1, y1) = plate.position(&later, 8.0);
        let (vx, vy) = plate.velocity(&moving, 8.0);
        assert!(((x1 - x0) / dt - vx).abs() < 1e-6);
        assert!(((y1 - y0) / dt - vy).abs() < 1e-6);
    }
}
