//! Line plots as SVG for the FROG reports (plotters' SVG backend; the text is left to the
//! SVG viewer's fonts, so no font is read here).

use crate::error::{Error, ErrorKind, Result};
use plotters::prelude::*;
use std::path::Path;

/// One named curve or set of points.
#[derive(Clone, Debug, PartialEq)]
pub struct Series {
    pub name: String,
    pub points: Vec<(f64, f64)>,
    pub style: Style,
}

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    Line,
    /// A dot per point.
    Points,
}

/// A plot's axes and title.
#[derive(Clone, Debug, PartialEq)]
pub struct Axes<'a> {
    pub title: &'a str,
    pub x: &'a str,
    pub y: &'a str,
}

/// Colours of successive series (colour-blind-safe, Okabe–Ito).
const COLOURS: [RGBColor; 6] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
];

/// Renders `series` on `axes` into an SVG document of 800 × 480 px.
pub fn line_svg(axes: &Axes, series: &[Series]) -> Result<String> {
    let finite = |v: f64| v.is_finite();
    let points = || series.iter().flat_map(|s| s.points.iter().copied());
    // The data's extent (an empty plot spans 0..1).
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for (x, y) in points().filter(|(x, y)| finite(*x) && finite(*y)) {
        (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
    }
    if x0 > x1 {
        (x0, x1, y0, y1) = (0.0, 1.0, 0.0, 1.0);
    }
    let (x1, y1) = (x1.max(x0 + 1e-9), y1.max(y0 + 1e-9));
    let pad = 0.05 * (y1 - y0);
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (800, 480)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_error)?;
        let mut chart = ChartBuilder::on(&root)
            .caption(axes.title, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(44)
            .y_label_area_size(60)
            .build_cartesian_2d(x0..x1, (y0 - pad)..(y1 + pad))
            .map_err(plot_error)?;
        chart
            .configure_mesh()
            .x_desc(axes.x)
            .y_desc(axes.y)
            .draw()
            .map_err(plot_error)?;
        for (i, s) in series
            .iter()
            .enumerate()
            .filter(|(_, s)| !s.points.is_empty())
        {
            let colour = COLOURS[i % COLOURS.len()];
            let line = s
                .points
                .iter()
                .copied()
                .filter(|(x, y)| finite(*x) && finite(*y));
            let drawn = match s.style {
                Style::Line => chart
                    .draw_series(LineSeries::new(line, colour.stroke_width(2)))
                    .map_err(plot_error)?,
                Style::Points => chart
                    .draw_series(line.map(|p| Circle::new(p, 3, colour.filled())))
                    .map_err(plot_error)?,
            };
            drawn
                .label(s.name.clone())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour));
        }
        if series.len() > 1 {
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.8))
                .border_style(BLACK)
                .draw()
                .map_err(plot_error)?;
        }
        root.present().map_err(plot_error)?;
    }
    Ok(svg)
}

/// Writes [`line_svg`] to `path`, atomically.
pub fn write_line_svg(path: &Path, axes: &Axes, series: &[Series]) -> Result<()> {
    let svg = line_svg(axes, series)?;
    crate::error::write_file(path, svg.as_bytes())
}

fn plot_error<E: std::error::Error + Send + Sync + 'static>(e: E) -> Error {
    Error::new(ErrorKind::Internal, format!("plotting: {e}"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_plot_has_its_labels_and_one_path_per_series() {
        let series = [
            Series {
                name: "hard".into(),
                points: vec![(0.0, 0.0), (1.0, 2.0), (2.0, f64::NAN), (3.0, 1.0)],
                style: Style::Line,
            },
            Series {
                name: "soft".into(),
                points: vec![(0.0, 0.0), (3.0, 0.5)],
                style: Style::Points,
            },
        ];
        let axes = Axes {
            title: "holding force",
            x: "extension (mm)",
            y: "force (N)",
        };
        let svg = line_svg(&axes, &series).unwrap();
        assert!(svg.starts_with("<svg"), "{}", &svg[..80]);
        for label in [
            "holding force",
            "extension (mm)",
            "force (N)",
            "hard",
            "soft",
        ] {
            assert!(svg.contains(label), "{label} missing");
        }
        assert!(svg.matches("<polyline").count() >= 1, "{svg}");
        assert!(svg.matches("<circle").count() >= 2, "{svg}");
    }
}
