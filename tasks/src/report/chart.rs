//! One chart as SVG, drawn with plotters' SVG backend (no fonts needed): curves with a
//! legend, axes labelled in units, and marked instants.

use plotters::prelude::*;

/// A curve: its legend label and its points, broken where a value is not finite.
pub struct Curve {
    /// Its name in the legend.
    pub label: String,
    /// (x, y) points in drawing order.
    pub points: Vec<(f64, f64)>,
    /// Whether it is drawn against the right axis.
    pub right: bool,
}

/// A vertical line at `x` with a label.
pub struct Mark {
    /// Where, in the horizontal axis's unit.
    pub x: f64,
    /// What happened there.
    pub label: String,
}

/// Everything one chart shows.
pub struct Chart {
    /// Its title.
    pub title: String,
    /// Horizontal axis label with unit.
    pub x_label: String,
    /// Vertical axis label with unit.
    pub y_label: String,
    /// The right axis's label with unit, for curves with `right` set.
    pub y_right_label: String,
    /// The curves.
    pub curves: Vec<Curve>,
    /// Marked instants.
    pub marks: Vec<Mark>,
    /// Dots instead of lines.
    pub points: bool,
}

/// Largest number of points a curve is drawn with: longer curves keep each bucket's
/// first, lowest and highest points, so peaks survive and the page stays small.
const MAX_DRAWN_POINTS: usize = 1500;

/// Width and height of a chart, px.
pub const SIZE: (u32, u32) = (720, 360);

impl Chart {
    /// How many finite points the chart draws.
    pub fn drawn_points(&self) -> usize {
        (self.curves.iter())
            .map(|c| c.points.iter().filter(|p| finite(**p)).count())
            .sum()
    }

    /// The chart as an SVG document, or why it could not be drawn.
    pub fn svg(&self) -> Result<String, String> {
        let ranges = self.ranges().ok_or("no finite data in the window")?;
        let mut svg = String::new();
        draw(self, &mut svg, ranges).map_err(|e| e.to_string())?;
        Ok(svg)
    }

    /// The x range of every curve, and the y ranges of the left and right curves (the
    /// right one, if no curve is on the right, the left's).
    fn ranges(&self) -> Option<Ranges> {
        let points = |right: Option<bool>| -> Vec<(f64, f64)> {
            (self.curves.iter())
                .filter(|c| right.is_none_or(|r| c.right == r))
                .flat_map(|c| c.points.iter().copied())
                .filter(|p| finite(*p))
                .collect()
        };
        let span = |values: &mut dyn Iterator<Item = f64>| {
            let (lo, hi) = values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                (lo.min(v), hi.max(v))
            });
            (lo <= hi).then(|| padded(lo, hi))
        };
        let x = span(&mut points(None).iter().map(|p| p.0))?;
        let left = span(&mut points(Some(false)).iter().map(|p| p.1));
        let right = span(&mut points(Some(true)).iter().map(|p| p.1));
        let left = left.or(right)?;
        Some(Ranges {
            x,
            left,
            right: right.unwrap_or(left),
        })
    }
}

/// The axes' extents.
struct Ranges {
    x: (f64, f64),
    left: (f64, f64),
    right: (f64, f64),
}

fn finite((x, y): (f64, f64)) -> bool {
    x.is_finite() && y.is_finite()
}

/// A range around `lo..hi` with 5 % margins (±1 around a single value, ±1 % of it if it
/// is large).
fn padded(lo: f64, hi: f64) -> (f64, f64) {
    let span = hi - lo;
    if span > 1e-12 * hi.abs().max(lo.abs()).max(1e-300) {
        (lo - 0.05 * span, hi + 0.05 * span)
    } else {
        let half = (0.01 * lo.abs()).max(1e-9);
        (lo - half, hi + half)
    }
}

/// The curve's runs of finite points, thinned to at most [`MAX_DRAWN_POINTS`] in all.
fn segments(points: &[(f64, f64)]) -> Vec<Vec<(f64, f64)>> {
    let bucket = points.len().div_ceil(MAX_DRAWN_POINTS / 3).max(1);
    let mut out: Vec<Vec<(f64, f64)>> = vec![Vec::new()];
    for chunk in points.chunks(bucket) {
        for &p in thin(chunk).iter() {
            match p {
                Some(p) => out.last_mut().map_or((), |s| s.push(p)),
                None if out.last().is_some_and(|s| !s.is_empty()) => out.push(Vec::new()),
                None => {}
            }
        }
    }
    out.retain(|s| !s.is_empty());
    out
}

/// A bucket's first, lowest and highest finite points in order, or a break (`None`) if
/// it has a missing value.
fn thin(chunk: &[(f64, f64)]) -> Vec<Option<(f64, f64)>> {
    if chunk.len() <= 3 {
        return chunk.iter().map(|&p| finite(p).then_some(p)).collect();
    }
    let mut kept: Vec<(usize, (f64, f64))> = Vec::with_capacity(3);
    let finite_pts = || chunk.iter().enumerate().filter(|(_, p)| finite(**p));
    if let Some((i, p)) = finite_pts().next() {
        kept.push((i, *p));
    }
    if let Some((i, p)) = finite_pts().min_by(|a, b| a.1.1.total_cmp(&b.1.1)) {
        kept.push((i, *p));
    }
    if let Some((i, p)) = finite_pts().max_by(|a, b| a.1.1.total_cmp(&b.1.1)) {
        kept.push((i, *p));
    }
    kept.sort_by_key(|(i, _)| *i);
    kept.dedup_by_key(|(i, _)| *i);
    let mut out: Vec<Option<(f64, f64)>> = kept.into_iter().map(|(_, p)| Some(p)).collect();
    if chunk.iter().any(|p| !finite(*p)) {
        out.push(None);
    }
    out
}

/// Curve colours: distinct on white and for most colour-blind readers (Okabe–Ito).
const COLOURS: [RGBColor; 7] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(0, 0, 0),
];

fn draw(chart: &Chart, svg: &mut String, ranges: Ranges) -> Result<(), Box<dyn std::error::Error>> {
    let ((x0, x1), (y0, y1), (r0, r1)) = (ranges.x, ranges.left, ranges.right);
    let has_right = chart.curves.iter().any(|c| c.right);
    let root = SVGBackend::with_string(svg, SIZE).into_drawing_area();
    root.fill(&WHITE)?;
    let mut plot = ChartBuilder::on(&root)
        .caption(&chart.title, ("sans-serif", 17))
        .margin(12)
        .x_label_area_size(42)
        .y_label_area_size(70)
        .right_y_label_area_size(if has_right { 70 } else { 0 })
        .build_cartesian_2d(x0..x1, y0..y1)?
        .set_secondary_coord(x0..x1, r0..r1);
    plot.configure_mesh()
        .x_desc(&chart.x_label)
        .y_desc(&chart.y_label)
        .label_style(("sans-serif", 12))
        .axis_desc_style(("sans-serif", 13))
        .light_line_style(RGBColor(235, 235, 235))
        .draw()?;
    if has_right {
        plot.configure_secondary_axes()
            .y_desc(&chart.y_right_label)
            .label_style(("sans-serif", 12))
            .axis_desc_style(("sans-serif", 13))
            .draw()?;
    }
    for (i, curve) in chart.curves.iter().enumerate() {
        let colour = COLOURS[i % COLOURS.len()];
        let style = ShapeStyle::from(&colour).stroke_width(2);
        let legend = move |(x, y): (i32, i32)| {
            PathElement::new(vec![(x, y), (x + 18, y)], colour.stroke_width(3))
        };
        let mut labelled = false;
        for segment in segments(&curve.points) {
            let dots = segment.iter().map(|&p| Circle::new(p, 2, colour.filled()));
            let annotation = match (chart.points, curve.right) {
                (true, false) => plot.draw_series(dots)?,
                (true, true) => plot.draw_secondary_series(dots)?,
                (false, false) => plot.draw_series(LineSeries::new(segment, style))?,
                (false, true) => plot.draw_secondary_series(LineSeries::new(segment, style))?,
            };
            if !labelled {
                annotation.label(&curve.label).legend(legend);
                labelled = true;
            }
        }
    }
    for mark in &chart.marks {
        if !(x0..=x1).contains(&mark.x) {
            continue;
        }
        let grey = RGBColor(110, 110, 110);
        plot.draw_series(std::iter::once(PathElement::new(
            vec![(mark.x, y0), (mark.x, y1)],
            grey.stroke_width(1),
        )))?;
        plot.draw_series(std::iter::once(Text::new(
            mark.label.clone(),
            (mark.x, y1),
            ("sans-serif", 11).into_font().color(&grey),
        )))?;
    }
    plot.configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(180, 180, 180))
        .label_font(("sans-serif", 12))
        .draw()?;
    root.present()?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thinning_keeps_peaks_and_breaks_at_missing_values() {
        let mut points: Vec<(f64, f64)> = (0..10_000).map(|i| (i as f64, 0.0)).collect();
        points[4321].1 = 7.0;
        points[6000].1 = f64::NAN;
        let segs = segments(&points);
        assert_eq!(segs.len(), 2, "one break at the missing value");
        let drawn: usize = segs.iter().map(Vec::len).sum();
        assert!(drawn <= MAX_DRAWN_POINTS, "{drawn} points drawn");
        assert!(segs[0].iter().any(|p| p.1 == 7.0), "the peak survives");
    }

    #[test]
    fn a_chart_draws_its_curves_legend_and_marks() {
        let chart = Chart {
            title: "t".into(),
            x_label: "time (s)".into(),
            y_label: "force (N)".into(),
            y_right_label: String::new(),
            curves: vec![Curve {
                label: "probe force".into(),
                points: (0..50).map(|i| (i as f64, (i as f64).sin())).collect(),
                right: false,
            }],
            marks: vec![Mark {
                x: 10.0,
                label: "Contact".into(),
            }],
            points: false,
        };
        let svg = chart.svg().unwrap();
        assert!(svg.starts_with("<svg"), "{}", &svg[..40]);
        for text in [
            "probe force",
            "Contact",
            "force (N)",
            "time (s)",
            "<polyline",
        ] {
            assert!(svg.contains(text), "{text} missing");
        }
        assert_eq!(chart.drawn_points(), 50);
    }

    #[test]
    fn a_chart_without_data_says_so() {
        let chart = Chart {
            title: "t".into(),
            x_label: "x".into(),
            y_label: "y".into(),
            y_right_label: String::new(),
            curves: vec![Curve {
                label: "c".into(),
                points: vec![(f64::NAN, 1.0)],
                right: false,
            }],
            marks: vec![],
            points: true,
        };
        assert_eq!(chart.svg().unwrap_err(), "no finite data in the window");
    }
}
