//! SVG plots of sweeps (plotters, SVG backend; text is left to the viewer's fonts, so no
//! font library is needed).

use plotters::coord::ranged1d::{AsRangedCoord, ValueFormatter};
use plotters::element::DashedPathElement;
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

/// A curve's index (its colour and dash), the curve, and its drawable points.
type Drawable<'a> = (usize, &'a Curve, Vec<(f64, f64)>);

/// Ten colours a reader can tell apart (Tableau 10); beyond ten curves the dash pattern or
/// marker shape changes too, so that no two curves of one plot look alike.
const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
    RGBColor(23, 190, 207),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
];

/// Dash length and gap (pixels) of the dashed curves, by how many times the palette has
/// been used up.
const DASHES: [(i32, i32); 3] = [(8, 5), (3, 3), (14, 4)];
/// Marker shapes (circle, triangle, cross), likewise by palette round.
const MARKERS: usize = 3;

/// Size of the SVG, and the width of the legend panel on its right: the legend sits beside
/// the data, never over it.
const SIZE: (u32, u32) = (1000, 560);
const LEGEND_WIDTH: u32 = 290;
/// Characters of a legend label per line before it wraps.
const LEGEND_CHARS: usize = 36;

/// How curve `i` is drawn: its colour, and which variant of its style.
fn look(i: usize) -> (RGBColor, usize) {
    (PALETTE[i % PALETTE.len()], i / PALETTE.len())
}

/// A tick label that reads like a number a person would write: `0.1`, `250`, `1e-5`,
/// `2.5e7`, never `1.000e-1` or `0.000e0`. Ticks come from floating-point steps, so they are
/// rounded to six significant digits first (0.30000000000000004 is the tick 0.3).
pub fn tick_label(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return if v.is_finite() {
            "0".into()
        } else {
            format!("{v}")
        };
    }
    let rounded: f64 = format!("{v:.5e}").parse().unwrap_or(v);
    let a = rounded.abs();
    if (1e-3..1e5).contains(&a) {
        format!("{rounded}")
    } else {
        let s = format!("{rounded:e}");
        s.replace("e+", "e")
    }
}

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
        let (xm, ym) = (
            AxisMap::new(x0, x1, self.x_log),
            AxisMap::new(y0, y1, self.y_log),
        );
        let curves: Vec<Drawable> = curves
            .into_iter()
            .map(|(i, c, p)| {
                let p = p.into_iter().map(|(x, y)| (xm.forward(x), ym.forward(y)));
                (i, c, p.collect())
            })
            .collect();
        let (x0, x1) = pad(xm.forward(x0), xm.forward(x1), xm.native_log());
        let (y0, y1) = pad(ym.forward(y0), ym.forward(y1), ym.native_log());
        let (x_label, y_label) = (|v: &f64| xm.label(*v), |v: &f64| ym.label(*v));
        let labels: TickLabels = (&x_label, &y_label);
        let mut svg = String::new();
        let result = match (xm.native_log(), ym.native_log()) {
            (false, false) => self.draw(&mut svg, &curves, x0..x1, y0..y1, labels),
            (true, false) => self.draw(&mut svg, &curves, (x0..x1).log_scale(), y0..y1, labels),
            (false, true) => self.draw(&mut svg, &curves, x0..x1, (y0..y1).log_scale(), labels),
            (true, true) => self.draw(
                &mut svg,
                &curves,
                (x0..x1).log_scale(),
                (y0..y1).log_scale(),
                labels,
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
        (x_label, y_label): TickLabels,
    ) -> Result<(), Box<dyn std::error::Error + '_>>
    where
        X: AsRangedCoord<Value = f64>,
        Y: AsRangedCoord<Value = f64>,
        X::CoordDescType: ValueFormatter<f64>,
        Y::CoordDescType: ValueFormatter<f64>,
    {
        let root = SVGBackend::with_string(svg, SIZE).into_drawing_area();
        root.fill(&WHITE)?;
        let (plot_area, legend_area) = root.split_horizontally(SIZE.0 - LEGEND_WIDTH);
        let mut chart = ChartBuilder::on(&plot_area)
            .caption(&self.title, ("sans-serif", 22))
            .margin(16)
            .x_label_area_size(48)
            .y_label_area_size(80)
            .build_cartesian_2d(x, y)?;
        chart
            .configure_mesh()
            .x_desc(self.x_label.as_str())
            .y_desc(self.y_label.as_str())
            .x_label_formatter(x_label)
            .y_label_formatter(y_label)
            .draw()?;
        for &(i, curve, ref points) in curves {
            let (color, variant) = look(i);
            match curve.style {
                CurveStyle::Line if variant == 0 => {
                    chart.draw_series(LineSeries::new(points.clone(), color.stroke_width(2)))?;
                }
                CurveStyle::Line | CurveStyle::Dashed => {
                    let (dash, gap, width) = dashes(curve.style, variant);
                    chart.draw_series(DashedLineSeries::new(
                        points.clone(),
                        dash,
                        gap,
                        color.stroke_width(width),
                    ))?;
                }
                CurveStyle::Markers => {
                    let filled = color.filled();
                    let _ = match variant % MARKERS {
                        0 => {
                            chart.draw_series(points.iter().map(|&p| Circle::new(p, 3, filled)))?
                        }
                        1 => chart.draw_series(
                            points.iter().map(|&p| TriangleMarker::new(p, 4, filled)),
                        )?,
                        _ => chart.draw_series(
                            points
                                .iter()
                                .map(|&p| Cross::new(p, 4, color.stroke_width(2))),
                        )?,
                    };
                }
            }
        }
        self.draw_legend(&legend_area, curves)?;
        root.present()?;
        Ok(())
    }

    /// The legend in its own panel: a sample of each curve's line, dashes or marker, drawn
    /// exactly as the curve is, and its label wrapped to the panel.
    fn draw_legend<DB: DrawingBackend>(
        &self,
        area: &DrawingArea<DB, plotters::coord::Shift>,
        curves: &[Drawable],
    ) -> Result<(), Box<dyn std::error::Error>>
    where
        DB::ErrorType: 'static,
    {
        let font = ("sans-serif", 14).into_font().color(&BLACK);
        let mut y = 60;
        for &(i, curve, _) in curves {
            let (color, variant) = look(i);
            let (x0, x1, ym) = (10, 46, y + 7);
            match curve.style {
                CurveStyle::Line if variant == 0 => {
                    area.draw(&PathElement::new(
                        vec![(x0, ym), (x1, ym)],
                        color.stroke_width(2),
                    ))?;
                }
                CurveStyle::Line | CurveStyle::Dashed => {
                    let (dash, gap, width) = dashes(curve.style, variant);
                    area.draw(&DashedPathElement::new(
                        vec![(x0, ym), (x1, ym)],
                        dash,
                        gap,
                        color.stroke_width(width),
                    ))?;
                }
                CurveStyle::Markers => {
                    let (p, filled) = ((x0 + 18, ym), color.filled());
                    match variant % MARKERS {
                        0 => area.draw(&Circle::new(p, 3, filled))?,
                        1 => area.draw(&TriangleMarker::new(p, 4, filled))?,
                        _ => area.draw(&Cross::new(p, 4, color.stroke_width(2)))?,
                    }
                }
            }
            for line in wrap(&curve.label, LEGEND_CHARS) {
                area.draw(&Text::new(line, (x1 + 8, y), font.clone()))?;
                y += 18;
            }
            y += 6;
        }
        Ok(())
    }
}

/// Dash, gap and stroke width of a dashed curve: asymptotes (`Dashed`) are thin and cycle
/// through the patterns; a `Line` curve past the palette's first round is told apart by its
/// dashes (the first round is solid, drawn apart).
fn dashes(style: CurveStyle, variant: usize) -> (i32, i32, u32) {
    match style {
        CurveStyle::Dashed => {
            let (d, g) = DASHES[variant % DASHES.len()];
            (d, g, 1)
        }
        _ => {
            let (d, g) = DASHES[variant.saturating_sub(1) % DASHES.len()];
            (d, g, 2)
        }
    }
}

/// Splits a label at spaces into lines of at most `width` characters (a longer word keeps
/// its own line).
fn wrap(label: &str, width: usize) -> Vec<String> {
    let mut lines = vec![String::new()];
    for word in label.split_whitespace() {
        let last = lines.last_mut().expect("one line at least");
        if !last.is_empty() && last.chars().count() + 1 + word.chars().count() > width {
            lines.push(word.to_string());
        } else {
            if !last.is_empty() {
                last.push(' ');
            }
            last.push_str(word);
        }
    }
    lines
}

/// The tick-label formatters of the two axes.
type TickLabels<'a> = (&'a dyn Fn(&f64) -> String, &'a dyn Fn(&f64) -> String);

/// How an axis's values are drawn. plotters' own logarithmic axis needs a finite ratio of
/// its ends and its linear axis a finite span (beyond them its tick search never ends), so a
/// log axis over more than 250 decades, or reaching below 1e-300 or above 1e300, is drawn as the decimal exponent on a linear axis, and
/// a linear axis wider than the largest `f64` at a quarter scale; the tick labels show the
/// values themselves either way.
#[derive(Clone, Copy, Debug, PartialEq)]
enum AxisMap {
    Native { log: bool },
    Exponent,
    Scaled(f64),
}

impl AxisMap {
    fn new(lo: f64, hi: f64, log: bool) -> AxisMap {
        let ratio_finite_and_modest = (hi / lo).is_finite() && hi / lo <= 1e250;
        if log && (!ratio_finite_and_modest || lo < 1e-300 || hi > 1e300) {
            AxisMap::Exponent
        } else if !log && !(hi - lo).is_finite() {
            AxisMap::Scaled(0.25)
        } else {
            AxisMap::Native { log }
        }
    }
    fn native_log(self) -> bool {
        self == AxisMap::Native { log: true }
    }
    fn forward(self, v: f64) -> f64 {
        match self {
            AxisMap::Native { .. } => v,
            AxisMap::Exponent => v.log10(),
            AxisMap::Scaled(s) => v * s,
        }
    }
    fn label(self, v: f64) -> String {
        match self {
            AxisMap::Native { .. } => tick_label(v),
            AxisMap::Exponent => tick_label(10f64.powf(v)),
            AxisMap::Scaled(s) => tick_label(v / s),
        }
    }
}

/// A little room around the data; a degenerate range is widened so the axis exists. The
/// padded ends never leave the finite positive (log) or finite (linear) numbers: a range from
/// 5e-324 or to 1.7e308 keeps its own end there, since an end at 0 or ∞ would never finish
/// drawing.
fn pad(lo: f64, hi: f64, log: bool) -> (f64, f64) {
    let keep = |padded: f64, end: f64, ok: fn(f64) -> bool| if ok(padded) { padded } else { end };
    if log {
        let (a, b) = (lo.ln(), hi.ln());
        let m = if b > a { 0.04 * (b - a) } else { 1.0 };
        let positive = |v: f64| v.is_normal() && v > 0.0;
        let (l, h) = (
            keep((a - m).exp(), lo, positive),
            keep((b + m).exp(), hi, positive),
        );
        if l < h {
            (l, h)
        } else {
            // A single point at the very end of the numbers: widen towards the inside.
            (lo.min(hi / 10.0), hi.max(lo * 10.0))
        }
    } else {
        let span = hi - lo;
        let m = if span > 0.0 && span.is_finite() {
            0.04 * span
        } else if span > 0.0 {
            0.0
        } else {
            lo.abs().max(1.0) * 0.1
        };
        let finite = |v: f64| v.is_finite();
        (keep(lo - m, lo, finite), keep(hi + m, hi, finite))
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

    #[test]
    fn tick_labels_read_like_numbers() {
        for (v, want) in [
            (0.0, "0"),
            (0.1, "0.1"),
            (0.30000000000000004, "0.3"),
            (250.0, "250"),
            (-1.5, "-1.5"),
            (1e-5, "1e-5"),
            (2.5e7, "2.5e7"),
            (1.0e-3, "0.001"),
        ] {
            assert_eq!(tick_label(v), want, "tick at {v}");
        }
    }

    #[test]
    fn no_two_curves_look_alike() {
        let looks: Vec<_> = (0..30).map(look).collect();
        for i in 0..looks.len() {
            for j in 0..i {
                assert_ne!(looks[i], looks[j], "curves {i} and {j}");
            }
        }
    }

    #[test]
    fn the_legend_stands_beside_the_data_and_dashes_are_dashed_in_it() {
        let svg = sample(false, false).to_svg().unwrap();
        let plot_right = (SIZE.0 - LEGEND_WIDTH) as f64;
        // Every legend label is drawn in the panel right of the plotting area.
        for label in ["computed", "asymptote"] {
            let at = svg.find(label).expect(label);
            let tag = &svg[svg[..at].rfind("<text").unwrap()..at];
            let x: f64 = tag
                .split("x=\"")
                .nth(1)
                .unwrap()
                .split('"')
                .next()
                .unwrap()
                .parse()
                .unwrap();
            assert!(
                x > plot_right,
                "{label} at x = {x}, inside the plot (< {plot_right})"
            );
        }
        // The dashed asymptote's legend sample is several short segments, not one line.
        let dashed_pieces = svg.matches("<polyline").count() + svg.matches("<line").count();
        assert!(dashed_pieces > 4, "{dashed_pieces} line elements");
    }

    #[test]
    fn ranges_at_the_ends_of_the_numbers_draw_and_finish() {
        // Once the padded end underflowed to 0 (or overflowed to ∞) and drawing never ended.
        let cases = [
            (true, vec![(5e-324, 1.0), (1e300, 2.0)]),
            (true, vec![(1e-300, 1.0), (1.0, 2.0)]),
            (true, vec![(1.0, 1.0), (f64::MAX, 2.0)]),
            (true, vec![(f64::MAX, 1.0)]),
            (true, vec![(5e-324, 1.0)]),
            (false, vec![(-f64::MAX, 1.0), (f64::MAX, 2.0)]),
        ];
        for (x_log, points) in cases {
            let plot = Plot {
                title: "t".into(),
                x_label: "x".into(),
                y_label: "y".into(),
                x_log,
                y_log: false,
                curves: vec![Curve {
                    label: "c".into(),
                    points: points.clone(),
                    style: CurveStyle::Markers,
                }],
            };
            let (tx, rx) = std::sync::mpsc::channel();
            std::thread::spawn(move || {
                let _ = tx.send(plot.to_svg().map(|s| s.len()));
            });
            let drawn = rx
                .recv_timeout(std::time::Duration::from_secs(20))
                .unwrap_or_else(|_| panic!("{points:?}: drawing did not finish in 20 s"));
            assert!(drawn.is_ok(), "{points:?}: {drawn:?}");
        }
    }
}
