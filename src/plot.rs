//! Line charts for the experiments, drawn twice from one description: as SVG
//! (vector, for the web) and as PNG (with the DejaVu Sans font the repository
//! carries, registered with plotters' `ab_glyph` text renderer).

use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::FontStyle;
use std::path::Path;
use std::sync::OnceLock;

/// The embedded font (DejaVu Sans; licence in `assets/fonts/`).
static FONT: &[u8] = include_bytes!("../assets/fonts/DejaVuSans.ttf");

/// The family name the charts ask for.
const FAMILY: &str = "sans-serif";

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    /// A solid line, 2 px.
    Line,
    /// A thin solid line, 1 px (for dense, fast-changing data).
    Thin,
    /// A dashed line (limits).
    Dashed,
    /// A filled circle at each point.
    Marker,
}

/// Where a panel's legend goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Legend {
    /// Upper right corner.
    UpperRight,
    /// Lower right corner.
    LowerRight,
    /// Upper left corner.
    UpperLeft,
    /// Lower left corner.
    LowerLeft,
    /// Middle of the right edge.
    MiddleRight,
}

/// One line of a chart.
#[derive(Clone, Debug)]
pub struct Series {
    /// Legend entry.
    pub label: String,
    /// The points, in drawing order.
    pub points: Vec<(f64, f64)>,
    /// Index into the joint palette.
    pub color: usize,
    /// How the points are drawn.
    pub style: Style,
    /// Leave out of the legend (e.g. the second of a ±limit pair).
    pub hide_in_legend: bool,
}

impl Series {
    /// A solid line.
    pub fn line(label: impl Into<String>, points: Vec<(f64, f64)>, color: usize) -> Self {
        Series { label: label.into(), points, color, style: Style::Line, hide_in_legend: false }
    }

    /// The same series drawn in another style.
    pub fn styled(mut self, style: Style) -> Self {
        self.style = style;
        self
    }

    /// A circle marker at `p`.
    pub fn marker(label: impl Into<String>, p: (f64, f64), color: usize) -> Self {
        Series { label: label.into(), points: vec![p], color, style: Style::Marker, hide_in_legend: false }
    }

    /// A dashed horizontal line at `y` over `[x0, x1]`.
    pub fn hline(label: impl Into<String>, y: f64, x0: f64, x1: f64, color: usize, legend: bool) -> Self {
        Series {
            label: label.into(),
            points: vec![(x0, y), (x1, y)],
            color,
            style: Style::Dashed,
            hide_in_legend: !legend,
        }
    }
}

/// One chart panel: axes, labels and lines.
#[derive(Clone, Debug)]
pub struct Panel {
    /// Panel caption.
    pub title: String,
    /// X axis label, with its unit.
    pub x_label: String,
    /// Y axis label, with its unit.
    pub y_label: String,
    /// The lines.
    pub series: Vec<Series>,
    /// Equal scales on both axes (for paths in space).
    pub equal_aspect: bool,
    /// Where the legend goes.
    pub legend: Legend,
}

/// A picture: a title over a grid of panels.
#[derive(Clone, Debug)]
pub struct Figure {
    /// The title over all panels.
    pub title: String,
    /// Grid rows.
    pub rows: usize,
    /// Grid columns.
    pub cols: usize,
    /// The panels, row by row.
    pub panels: Vec<Panel>,
    /// Width and height in pixels.
    pub size: (u32, u32),
}

/// Why drawing failed.
#[derive(Debug, thiserror::Error)]
#[error("drawing {path}: {message}")]
pub struct PlotError {
    /// The picture being drawn.
    pub path: String,
    /// What went wrong.
    pub message: String,
}

/// A colour per joint (and two more), distinguishable in print.
fn palette(i: usize) -> RGBColor {
    const C: [RGBColor; 8] = [
        RGBColor(31, 119, 180),
        RGBColor(255, 127, 14),
        RGBColor(44, 160, 44),
        RGBColor(214, 39, 40),
        RGBColor(148, 103, 189),
        RGBColor(140, 86, 75),
        RGBColor(227, 119, 194),
        RGBColor(80, 80, 80),
    ];
    C[i % C.len()]
}

/// Registers the embedded font once; the bitmap backend cannot draw text
/// without one.
fn register_font() -> Result<(), String> {
    static DONE: OnceLock<Result<(), String>> = OnceLock::new();
    DONE.get_or_init(|| {
        plotters::style::register_font(FAMILY, FontStyle::Normal, FONT)
            .map_err(|_| "the embedded DejaVu Sans font does not parse".to_string())
    })
    .clone()
}

/// Writes `fig` as `stem.svg` and `stem.png` in `dir`. Returns both paths.
pub fn write(fig: &Figure, dir: &Path, stem: &str) -> Result<[std::path::PathBuf; 2], PlotError> {
    let svg = dir.join(format!("{stem}.svg"));
    let png = dir.join(format!("{stem}.png"));
    let err = |p: &Path| {
        let path = p.display().to_string();
        move |message: String| PlotError { path: path.clone(), message }
    };
    register_font().map_err(err(&png))?;
    {
        let root = SVGBackend::new(&svg, fig.size).into_drawing_area();
        draw(&root, fig).map_err(err(&svg))?;
        root.present().map_err(|e| err(&svg)(e.to_string()))?;
    }
    {
        let root = BitMapBackend::new(&png, fig.size).into_drawing_area();
        draw(&root, fig).map_err(err(&png))?;
        root.present().map_err(|e| err(&png)(e.to_string()))?;
    }
    Ok([svg, png])
}

/// The data range of a panel, padded by 5 % (and widened when flat).
fn range(panel: &Panel, axis: usize) -> (f64, f64) {
    let vals = panel.series.iter().flat_map(|s| s.points.iter().map(move |p| if axis == 0 { p.0 } else { p.1 }));
    let (lo, hi) = vals.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)));
    if !lo.is_finite() || !hi.is_finite() {
        return (0.0, 1.0);
    }
    let span = hi - lo;
    let pad = if span > 1e-9 * hi.abs().max(lo.abs()).max(1e-12) { 0.05 * span } else { 0.5 * hi.abs().max(1e-3) };
    // Time axes run exactly over the data; paths in space get a margin.
    if axis == 0 && span > 0.0 && !panel.equal_aspect {
        (lo, hi)
    } else {
        (lo - pad, hi + pad)
    }
}

fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, fig: &Figure) -> Result<(), String> {
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let inner = root.titled(&fig.title, (FAMILY, 26)).map_err(|e| e.to_string())?;
    let areas = inner.split_evenly((fig.rows, fig.cols));
    for (area, panel) in areas.iter().zip(&fig.panels) {
        draw_panel(area, panel).map_err(|e| e.to_string())?;
    }
    Ok(())
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let (mut x0, mut x1) = range(panel, 0);
    let (mut y0, mut y1) = range(panel, 1);
    if panel.equal_aspect {
        // Same metres per pixel on both axes.
        let (w, h) = area.dim_in_pixel();
        let (w, h) = ((w as f64 - 90.0).max(1.0), (h as f64 - 90.0).max(1.0));
        let s = ((x1 - x0) / w).max((y1 - y0) / h);
        let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
        (x0, x1) = (cx - s * w / 2.0, cx + s * w / 2.0);
        (y0, y1) = (cy - s * h / 2.0, cy + s * h / 2.0);
    }
    let mut chart = ChartBuilder::on(area)
        .caption(&panel.title, (FAMILY, 18))
        .margin(8)
        .x_label_area_size(40)
        .y_label_area_size(70)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    chart
        .configure_mesh()
        .x_desc(panel.x_label.as_str())
        .y_desc(panel.y_label.as_str())
        .label_style((FAMILY, 13))
        .axis_desc_style((FAMILY, 14))
        .light_line_style(RGBColor(242, 242, 242))
        .draw()?;
    for s in &panel.series {
        let color = palette(s.color);
        let pts = s.points.iter().copied();
        let drawn = match s.style {
            Style::Dashed => chart.draw_series(DashedLineSeries::new(pts, 8, 5, color.stroke_width(1)))?,
            Style::Line => chart.draw_series(LineSeries::new(pts, color.stroke_width(2)))?,
            Style::Thin => chart.draw_series(LineSeries::new(pts, color.stroke_width(1)))?,
            Style::Marker => chart.draw_series(pts.map(|p| Circle::new(p, 6, color.filled())))?,
        };
        if !s.hide_in_legend {
            if s.style == Style::Marker {
                drawn.label(s.label.as_str()).legend(move |(x, y)| Circle::new((x + 9, y), 5, color.filled()));
            } else {
                drawn
                    .label(s.label.as_str())
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], color.stroke_width(2)));
            }
        }
    }
    chart
        .configure_series_labels()
        .position(match panel.legend {
            Legend::UpperRight => SeriesLabelPosition::UpperRight,
            Legend::LowerRight => SeriesLabelPosition::LowerRight,
            Legend::UpperLeft => SeriesLabelPosition::UpperLeft,
            Legend::LowerLeft => SeriesLabelPosition::LowerLeft,
            Legend::MiddleRight => SeriesLabelPosition::MiddleRight,
        })
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(180, 180, 180))
        .label_font((FAMILY, 13))
        .draw()?;
    Ok(())
}
