//! Leading-edge separation by the LESP criterion (Ramesh, Gopalarathnam,
//! Granlund, Ol & Edwards, J. Fluid Mech. 751, 2014, the "LDVM"): when the
//! leading-edge suction parameter `A0` of the attached solution would
//! exceed a critical value, a vortex is shed at the leading edge in that
//! step, its strength solved together with the bound circulation and the
//! trailing-edge vortex so that `A0` equals the critical value (with the
//! sign of the attached `A0`) and Kelvin's theorem holds
//! ([`super::CirculationSolver::solve_with_leading_edge`]). It then
//! convects freely with the rest of the wake.
//!
//! Placement (our choice, after Ansari, Zbikowski & Knowles 2006 and the
//! LDVM): a vortex shed in the step right after another leading-edge
//! vortex sits a third of the way from the leading edge to that one (the
//! shear layer feeding the vortex); the first of a run sits on the leading
//! edge's path relative to the fluid, `shed_fraction` of its last
//! displacement downstream of the edge, as the trailing-edge vortex does,
//! mirrored across the plate's line if that puts it on the side away from
//! the one the suction's sign calls for (above the plate for `A0 > 0`,
//! where the flow turns round the edge from below).

use super::plate::{Plate, Pose};
use super::wake::Wake;

/// What happens at the leading edge.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
pub enum LeadingEdge {
    /// Attached flow (the paper's model): nothing is shed at the leading
    /// edge, whatever its suction.
    #[default]
    Attached,
    /// Vortices are shed so that `|A0|` never exceeds `critical`.
    Lesp {
        /// The critical leading-edge suction parameter (0.19 for a flat
        /// plate's sharp edge; it depends on the edge's shape and the
        /// Reynolds number).
        critical: f64,
    },
}

impl LeadingEdge {
    /// The value `A0` is held at when the attached solution gives `a0`, or
    /// `None` when nothing is shed.
    pub fn target(self, a0: f64) -> Option<f64> {
        match self {
            LeadingEdge::Attached => None,
            LeadingEdge::Lesp { critical } => (a0.abs() > critical).then(|| critical.copysign(a0)),
        }
    }
}

/// Where a leading-edge vortex shed at the trial `pose` sits, one step of
/// `dt` after the accepted pose `before`, with the wake as it stands and
/// the suction held at `target`.
pub fn placement(
    plate: &Plate,
    pose: &Pose,
    before: &Pose,
    wake: &Wake,
    target: f64,
    shed_fraction: f64,
    dt: f64,
) -> (f64, f64) {
    let (xl, yl) = plate.position(pose, 0.0);
    if wake.newest_is_leading_edge() {
        let k = wake.len() - 1;
        return (xl + (wake.x[k] - xl) / 3.0, yl + (wake.y[k] - yl) / 3.0);
    }
    let (x0, y0) = plate.position(before, 0.0);
    let (dx, dy) = (
        shed_fraction * (dt - (xl - x0)),
        shed_fraction * (0.0 - (yl - y0)),
    );
    // Height above the plate's line, and the mirror image if on the wrong side.
    let (nx, ny) = Plate::normal(pose);
    let above = dx * nx + dy * ny;
    if above * target < 0.0 {
        (xl + dx - 2.0 * above * nx, yl + dy - 2.0 * above * ny)
    } else {
        (xl + dx, yl + dy)
    }
}

/// The plate's line at one pose: its leading edge, tangent and normal
/// (ground frame), for the chordwise position and height of many points.
#[derive(Debug, Clone, Copy)]
pub struct PlateFrame {
    leading_edge: (f64, f64),
    tangent: (f64, f64),
    normal: (f64, f64),
    chord: f64,
}

impl PlateFrame {
    /// The frame of `plate` at `pose`.
    pub fn of(plate: &Plate, pose: &Pose) -> Self {
        Self {
            leading_edge: plate.position(pose, 0.0),
            tangent: Plate::tangent(pose),
            normal: Plate::normal(pose),
            chord: plate.chord(),
        }
    }

    /// Whether the point `p` lies within `margin` of the plate: beside
    /// it, or beyond either edge, by at most `margin` along and across
    /// its line.
    pub fn is_near(&self, p: (f64, f64), margin: f64) -> bool {
        let (s, d) = self.body(p);
        d.abs() <= margin && (-margin..=self.chord + margin).contains(&s)
    }

    /// Chordwise position (from the leading edge) and height above the
    /// plate's line of the point `p`.
    fn body(&self, p: (f64, f64)) -> (f64, f64) {
        let (dx, dy) = (p.0 - self.leading_edge.0, p.1 - self.leading_edge.1);
        (
            dx * self.tangent.0 + dy * self.tangent.1,
            dx * self.normal.0 + dy * self.normal.1,
        )
    }
}

/// A wake vortex that moved from `from` (beside the plate in the frame
/// `before`) to `to` (beside it in `after`) through the plate, or `None` if
/// it did not cross: it is put back at the mirror image of `to` across the
/// plate's line. The lumped-vortex plate holds no penetration only at its
/// control points, so a vortex close to it (leading-edge vortices are born
/// there) can be carried through it between two of them; in an inviscid
/// flow nothing crosses a solid wall.
pub fn crossing(
    before: &PlateFrame,
    after: &PlateFrame,
    from: (f64, f64),
    to: (f64, f64),
) -> Option<(f64, f64)> {
    let (s0, d0) = before.body(from);
    let (s1, d1) = after.body(to);
    if d0 * d1 >= 0.0 {
        return None;
    }
    // Where the straight path meets the plate's line.
    let s = s0 + (s1 - s0) * d0 / (d0 - d1);
    if !(0.0..=after.chord).contains(&s) {
        return None;
    }
    let (nx, ny) = after.normal;
    Some((to.0 - 2.0 * d1 * nx, to.1 - 2.0 * d1 * ny))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plate_at(theta: f64) -> (Plate, Pose) {
        (
            Plate::new(10, -0.4),
            Pose {
                theta,
                ..Pose::default()
            },
        )
    }

    /// Through the plate within its chord: put back at the mirror image;
    /// past its ends or on one side: left alone.
    #[test]
    fn a_vortex_never_crosses_the_plate() {
        let (plate, pose) = plate_at(0.0);
        let frame = PlateFrame::of(&plate, &pose);
        // The plate lies on y = 0 from x = 0 to 10.
        let back = crossing(&frame, &frame, (4.0, 0.2), (4.5, -0.3)).unwrap();
        assert!((back.0 - 4.5).abs() < 1e-15 && (back.1 - 0.3).abs() < 1e-15);
        assert!(crossing(&frame, &frame, (10.5, 0.2), (11.0, -0.3)).is_none());
        assert!(crossing(&frame, &frame, (4.0, 0.2), (4.5, 0.1)).is_none());
    }

    /// The first vortex of a run sits a quarter of the step downstream of
    /// the leading edge, on the side the suction's sign calls for; the next
    /// a third of the way to it.
    #[test]
    fn placement_follows_the_suction_and_the_feeding_sheet() {
        let (plate, pose) = plate_at(0.3);
        let le = plate.position(&pose, 0.0);
        let wake = Wake::default();
        let above = |p: (f64, f64)| {
            let (nx, ny) = Plate::normal(&pose);
            (p.0 - le.0) * nx + (p.1 - le.1) * ny
        };
        let up = placement(&plate, &pose, &pose, &wake, 0.19, 0.25, 1.0);
        assert!((up.0 - le.0 - 0.25).abs() < 1e-12 && (up.1 - le.1).abs() < 1e-12);
        assert!(above(up) > 0.0);
        let down = placement(&plate, &pose, &pose, &wake, -0.19, 0.25, 1.0);
        assert!(above(down) < 0.0);
        assert!((above(down) + above(up)).abs() < 1e-12);
        let mut fed = Wake::default();
        fed.push(20.0, 0.0, -1.0);
        fed.push_leading_edge(le.0 + 3.0, le.1 + 1.5, 0.2);
        let next = placement(&plate, &pose, &pose, &fed, 0.19, 0.25, 1.0);
        assert!((next.0 - le.0 - 1.0).abs() < 1e-12 && (next.1 - le.1 - 0.5).abs() < 1e-12);
    }
}
