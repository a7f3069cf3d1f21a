//! SVG plots of sweeps (plotters, SVG backend; text is left to the viewer's fonts, so no
//! font library is needed).

use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::prelude::*;

/// A two-dimensional plot of named curves.
#[derive(Clone, Debug, Default)]
pub struct Plot {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub x_log: bool,
    pub y_log: bool,
    pub curves: Vec<Curve>,
}

/// One curve: computed values are usually [`CurveStyle::Markers`] or [`CurveStyle::Line`],
/// asymptotes [`CurveStyle::Dashed`].
#[derive(Clone, Debug)]
pub struct Curve {
    pub label: String,
    pub points: Vec<(f64, f64)>,
    pub style: CurveStyle,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CurveStyle {
    Line,
    Dashed,
    Markers,
}

/// Why a plot could not be drawn.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    #[error("nothing to plot: no finite point{} in any curve", if *.0 { " with positive coordinates on the logarithmic axes" } else { "" })]
    NoData(bool),
    #[error("drawing the plot failed: {0}")]
    Drawing(String),
}

/// A curve's colour index, the curve, and its drawable points.
type Drawable<'a> = (usize, &'a Curve, Vec<(f64, f64)>);

const PALETTE: [RGBColor; 6] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
];

impl Plot {
    /// The plot as an SVG document. Points that are not finite, or not positive on a
    /// logarithmic axis, are left out rather than drawn wrongly.
    pub fn to_svg(&self) -> Result<String, PlotError> {
        let curves: Vec<Drawable> = self
            .curves
            .iter()
            .enumerate()
            .map(|(i, c)| {
                (
                    i,
                    c,
                    c.points
                        .iter()
                        .copied()
                        .filter(|&p| self.drawable(p))
                        .collect(),
                )
            })
            .collect();
        let all = curves.iter().flat_map(|(_, _, p)| p.iter().copied());
        let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
        for (x, y) in all {
            (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
        }
        if x0 > x1 {
            return Err(PlotError::NoData(self.x_log || self.y_log));
        }
        let (x0, x1) = pad(x0, x1, self.x_log);
        let (y0, y1) = pad(y0, y1, self.y_log);
        let mut svg = String::new();
        let result = match (self.x_log, self.y_log) {
            (false, false) => self.draw(&mut svg, &curves, x0..x1, y0..y1),
            (true, false) => self.draw(&mut svg, &curves, (x0..x1).log_scale(), y0..y1),
            (false, true) => self.draw(&mut svg, &curves, x0..x1, (y0..y1).log_scale()),
            (true, true) => self.draw(
                &mut svg,
                &curves,
                (x0..x1).log_scale(),
                (y0..y1).log_scale(),
            ),
        };
        result.map_err(|e| PlotError::Drawing(e.to_string()))?;
        Ok(svg)
    }

    fn drawable(&self, (x, y): (f64, f64)) -> bool {
        x.is_finite() && y.is_finite() && (!self.x_log || x > 0.0) && (!self.y_log || y > 0.0)
    }

    fn draw<X, Y>(
        &self,
        svg: &mut String,
        curves: &[Drawable],
        x: X,
        y: Y,
    ) -> Result<(), Box<dyn std::error::Error>>
    where
        X: AsRangedCoord<Value = f64>,
        Y: AsRangedCoord<Value = f64>,
        X::CoordDescType: ValueFormatter<f64>,
        Y::CoordDescType: ValueFormatter<f64>,
    {
        let root = SVGBackend::with_string(svg, (900, 560)).into_drawing_area();
        root.fill(&WHITE)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(&self.title, ("sans-serif", 22))
            .margin(16)
            .x_label_area_size(48)
            .y_label_area_size(80)
            .build_cartesian_2d(x, y)?;
        chart
            .configure_mesh()
            .x_desc(self.x_label.as_str())
            .y_desc(self.y_label.as_str())
            .x_label_formatter(&|v| format!("{v:.3e}"))
            .y_label_formatter(&|v| format!("{v:.3e}"))
            .draw()?;
        for (i, curve, points) in curves {
            let color = PALETTE[i % PALETTE.len()];
            let legend = move |(x, y): (i32, i32)| {
                PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
            };
            match curve.style {
                CurveStyle::Line => chart
                    .draw_series(LineSeries::new(points.clone(), color.stroke_width(2)))?
                    .label(curve.label.as_str())
                    .legend(legend),
                CurveStyle::Dashed => chart
                    .draw_series(DashedLineSeries::new(
                        points.clone(),
                        8,
                        5,
                        color.stroke_width(1),
                    ))?
                    .label(curve.label.as_str())
                    .legend(legend),
                CurveStyle::Markers => chart
                    .draw_series(points.iter().map(|&p| Circle::new(p, 3, color.filled())))?
                    .label(curve.label.as_str())
                    .legend(move |(x, y)| Circle::new((x + 10, y), 3, color.filled())),
            };
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .position(SeriesLabelPosition::UpperRight)
            .draw()?;
        root.present()?;
        Ok(())
    }
}

/// A little room around the data; a degenerate range is widened so the axis exists.
fn pad(lo: f64, hi: f64, log: bool) -> (f64, f64) {
    if log {
        let (a, b) = (lo.ln(), hi.ln());
        let m = if b > a { 0.04 * (b - a) } else { 1.0 };
        ((a - m).exp(), (b + m).exp())
    } else {
        let m = if hi > lo {
            0.04 * (hi - lo)
        } else {
            lo.abs().max(1.0) * 0.1
        };
        (lo - m, hi + m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample(x_log: bool, y_log: bool) -> Plot {
        Plot {
            title: "C(ζ)".into(),
            x_label: "ζ".into(),
            y_label: "C".into(),
            x_log,
            y_log,
            curves: vec![
                Curve {
                    label: "computed".into(),
                    points: (1..20).map(|i| (i as f64, 1.0 / i as f64)).collect(),
                    style: CurveStyle::Markers,
                },
                Curve {
                    label: "asymptote".into(),
                    points: vec![(1.0, 1.0), (f64::NAN, 2.0), (19.0, 1.0 / 19.0)],
                    style: CurveStyle::Dashed,
                },
            ],
        }
    }

    #[test]
    fn every_axis_kind_draws_an_svg_with_its_labels() {
        for (xl, yl) in [(false, false), (true, false), (false, true), (true, true)] {
            let svg = sample(xl, yl).to_svg().unwrap();
            assert!(svg.starts_with("<svg"), "{svg:.80}");
            assert!(svg.contains("asymptote") && svg.contains("C(ζ)"));
        }
    }

    #[test]
    fn no_drawable_point_is_an_error_not_an_empty_plot() {
        let mut p = sample(true, true);
        for c in &mut p.curves {
            c.points = vec![(-1.0, 1.0), (f64::INFINITY, 2.0)];
        }
        assert!(matches!(p.to_svg(), Err(PlotError::NoData(true))));
    }
}
