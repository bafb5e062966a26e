//! Figures (PNG) drawn with plotters and the bundled DejaVu Sans font, so
//! no system font library is needed. Each figure is drawn to a temporary
//! file and renamed into place.

mod base;
pub mod continuation;
mod curves;
mod locus;
mod map;
mod wake;

pub use base::{set_enabled, symbol};
pub use curves::{Panel, Series, Style, curves, error_bars, time_series, vg_panels};
pub use locus::{LocusBranch, root_locus};
pub use map::{heatmap, scatter};
pub use wake::{WakeFigure, wake, wake_gif, wake_snapshots};

#[cfg(test)]
mod tests {
    use super::base::*;
    use super::map::*;
    use super::wake::*;
    use plotters::prelude::*;

    #[test]
    fn tick_labels_have_no_negative_zero_nor_a_trailing_point() {
        assert_eq!(tick_label(-1e-17, 1.0), "0");
        assert_eq!(tick_label(-0.0, 1.0), "0");
        assert_eq!(tick_label(-0.0004, 0.5), "0");
        assert_eq!(tick_label(300.0, 300.0), "300");
        assert_eq!(tick_label(10.0, 10.0), "10");
        assert_eq!(tick_label(2.1, 0.4), "2.1");
        assert_eq!(tick_label(2.15, 0.4), "2.15");
        assert_eq!(tick_label(-0.5, 2.6), "-0.5");
        assert_eq!(tick_label(1.5e-5, 4e-5), "1.50e-5");
    }

    #[test]
    fn the_legend_goes_to_the_emptiest_corner() {
        use SeriesLabelPosition::{LowerRight, UpperLeft};
        // Points fill the upper left and the upper right; the lower right is
        // empty.
        let mut pts: Vec<(f64, f64)> = (0..50).map(|k| (k as f64 / 100.0, 0.95)).collect();
        pts.extend((0..50).map(|k| (0.5 + k as f64 / 100.0, 0.9)));
        pts.push((0.1, 0.1));
        let (corner, under, best) = best_corner(&pts, (0.3, 0.2), UpperLeft);
        assert!(matches!(corner, LowerRight), "{corner:?}");
        assert_eq!((under, best), (0, 0));
        // Among equals the preferred corner.
        let (corner, ..) = best_corner(&[], (0.3, 0.2), UpperLeft);
        assert!(matches!(corner, UpperLeft));
    }

    #[test]
    fn to_scale_widens_the_shorter_range() {
        let (x, y) = to_scale((0.0, 8.0), (-1.0, 1.0), (800.0, 400.0));
        assert_eq!(x, (0.0, 8.0));
        assert!(((y.1 - y.0) - 4.0).abs() < 1e-12 && (y.0 + y.1).abs() < 1e-12);
        // The abscissa widened downstream only: it still starts at the
        // plate (it was widened about its centre, leaving -3.5..0 empty).
        let (x, _) = to_scale((0.0, 1.0), (0.0, 4.0), (800.0, 400.0));
        assert_eq!(x.0, 0.0);
        assert!(((x.1 - x.0) - 8.0).abs() < 1e-12);
    }

    /// Heat-map cells are centred on the grid values, two values too.
    #[test]
    fn heat_map_cells_are_centred_on_the_values() {
        assert_eq!(cell_edges(&[0.0, 6.0]), vec![-3.0, 3.0, 9.0]);
        let e = cell_edges(&[0.1, 0.2, 0.4]);
        assert!((e[0] - 0.05).abs() < 1e-12 && (e[3] - 0.5).abs() < 1e-12);
        for (k, v) in [0.1, 0.2, 0.4].iter().enumerate() {
            assert!(e[k] < *v && *v < e[k + 1]);
        }
        assert_eq!(cell_edges(&[2.0]), vec![1.5, 2.5]);
    }

    /// Where every corner of the frame holds data, the ordinate is raised
    /// so that the legend box sits above it; where a corner is empty, the
    /// range is kept.
    #[test]
    fn a_legend_gets_room_where_every_corner_holds_data() {
        let grid: Vec<(f64, f64)> = (0..=20)
            .flat_map(|i| (0..=20).map(move |j| (f64::from(i) / 20.0, f64::from(j) / 20.0)))
            .collect();
        let labels = ["one", "two", "three"];
        let ys = room_for_legend(&grid, (0.0, 1.0), (0.0, 1.0), &labels, (800, 300));
        assert!(ys.1 > 1.2, "{ys:?}");
        // Points (fractions of the raised frame) now leave the top corner free.
        let size = legend_size(&labels, (800, 300));
        let fr: Vec<(f64, f64)> = grid
            .iter()
            .map(|p| (p.0, (p.1 - ys.0) / (ys.1 - ys.0)))
            .collect();
        assert_eq!(best_corner(&fr, size, SeriesLabelPosition::UpperLeft).1, 0);
        let corner_free: Vec<(f64, f64)> = grid
            .iter()
            .copied()
            .filter(|p| p.0 > 0.5 || p.1 < 0.5)
            .collect();
        assert_eq!(
            room_for_legend(&corner_free, (0.0, 1.0), (0.0, 1.0), &labels, (800, 300)),
            (0.0, 1.0)
        );
    }
}
