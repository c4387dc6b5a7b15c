//! Line charts for the experiments, drawn twice from one description: as SVG
//! (vector, for the web) and as PNG (with the DejaVu Sans font the repository
//! carries, registered with plotters' `ab_glyph` text renderer).

use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint, Ranged};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::FontStyle;
use std::path::Path;
use std::sync::OnceLock;

/// The embedded font (DejaVu Sans; licence in `assets/fonts/`).
static FONT: &[u8] = include_bytes!("../assets/fonts/DejaVuSans.ttf");

/// The family name the charts ask for.
const FAMILY: &str = "sans-serif";

pub mod legend;
pub mod ticks;

/// Font sizes in CSS pixels (the SVG's `font-size`; the PNG is drawn at
/// the same size). A 1400 px wide picture printed at a page width of
/// 17 cm has 82 px/cm, so the smallest, 20 px, is 2.4 mm (7 pt).
pub mod font_px {
    /// The figure's title.
    pub const TITLE: f64 = 30.0;
    /// A panel's caption.
    pub const CAPTION: f64 = 22.0;
    /// The note under a panel's caption, the legend entries and the tick labels.
    pub const SMALL: f64 = 20.0;
    /// The axis descriptions.
    pub const AXIS: f64 = 22.0;
}

/// The size to ask plotters for to get `px` CSS pixels: its SVG backend
/// writes `font-size = size / 1.24`.
fn font(px: f64) -> (&'static str, f64) {
    (FAMILY, px * 1.24)
}

/// The dash patterns of [`Style::Dashed`]: (dash, gap) in px.
pub const DASHES: [(u32, u32); 4] = [(14, 6), (4, 4), (26, 6), (8, 8)];

/// How a series is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    /// A solid line, 2 px.
    Line,
    /// A thin solid line, 1 px (for dense, fast-changing data).
    Thin,
    /// A dashed line, 2 px, with the pattern `DASHES[i % 4]` (limits).
    Dashed(usize),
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
    /// The corner or edge middle that hides the fewest drawn points
    /// ([`legend::best`]).
    Best,
}

/// How an axis maps values.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scale {
    /// Linear.
    Linear,
    /// Logarithmic, ticks at the decades; values ≤ 0 are left out.
    Log,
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

    /// A horizontal line at `y` over `[x0, x1]`, dashed with pattern `dash`.
    pub fn hline(label: impl Into<String>, y: f64, (x0, x1): (f64, f64), color: usize, dash: usize) -> Self {
        Series {
            label: label.into(),
            points: vec![(x0, y), (x1, y)],
            color,
            style: Style::Dashed(dash),
            hide_in_legend: false,
        }
    }

    /// The same series left out of the legend.
    pub fn unlabelled(mut self) -> Self {
        self.hide_in_legend = true;
        self
    }
}

/// One chart panel: axes, labels and lines.
#[derive(Clone, Debug)]
pub struct Panel {
    /// Panel caption.
    pub title: String,
    /// Smaller text under the caption (e.g. limits off the scale), one
    /// line per `\n`.
    pub note: Option<String>,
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
    /// The y axis' scale.
    pub y_scale: Scale,
}

impl Panel {
    /// A panel with linear axes, no note and the legend where it hides the
    /// least ([`Legend::Best`]).
    pub fn new(title: impl Into<String>, x_label: &str, y_label: &str, series: Vec<Series>) -> Self {
        Panel {
            title: title.into(),
            note: None,
            x_label: x_label.into(),
            y_label: y_label.into(),
            series,
            equal_aspect: false,
            legend: Legend::Best,
            y_scale: Scale::Linear,
        }
    }

    /// With a note under the caption.
    pub fn with_note(mut self, note: impl Into<String>) -> Self {
        self.note = Some(note.into());
        self
    }

    /// With the legend at `legend`.
    pub fn with_legend(mut self, legend: Legend) -> Self {
        self.legend = legend;
        self
    }

    /// With equal scales on both axes.
    pub fn with_equal_aspect(mut self) -> Self {
        self.equal_aspect = true;
        self
    }

    /// With a logarithmic y axis.
    pub fn with_log_y(mut self) -> Self {
        self.y_scale = Scale::Log;
        self
    }

    /// The points as drawn: `(x, log₁₀ y)` on a log axis (points with
    /// y ≤ 0 left out), else as given.
    pub fn drawn_points<'a>(&self, s: &'a Series) -> impl Iterator<Item = (f64, f64)> + 'a {
        let log = self.y_scale == Scale::Log;
        s.points.iter().filter(move |p| !log || p.1 > 0.0).map(move |p| if log { (p.0, p.1.log10()) } else { *p })
    }

    /// The axis range drawn (in drawn coordinates, so `log₁₀ y` on a log
    /// axis): the data's range over all series, the y axis padded by 5 %
    /// of it, the x axis exact (paths in space, `equal_aspect`, padded too);
    /// a flat range is widened by half its value (or ±0.5e-3).
    pub fn range(&self, axis: usize) -> (f64, f64) {
        let vals =
            self.series.iter().flat_map(|s| self.drawn_points(s).map(move |p| if axis == 0 { p.0 } else { p.1 }));
        let (lo, hi) = vals.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)));
        if !lo.is_finite() || !hi.is_finite() {
            return (0.0, 1.0);
        }
        let span = hi - lo;
        let pad = if span > 1e-9 * hi.abs().max(lo.abs()).max(1e-12) { 0.05 * span } else { 0.5 * hi.abs().max(1e-3) };
        // Time axes run exactly over the data; paths in space get a margin.
        if axis == 0 && span > 0.0 && !self.equal_aspect {
            (lo, hi)
        } else {
            (lo - pad, hi + pad)
        }
    }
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

fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, fig: &Figure) -> Result<(), String> {
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let inner = root.margin(8, 0, 0, 0).titled(&fig.title, font(font_px::TITLE)).map_err(|e| e.to_string())?;
    let areas = inner.split_evenly((fig.rows, fig.cols));
    for (area, panel) in areas.iter().zip(&fig.panels) {
        draw_panel(area, panel).map_err(|e| e.to_string())?;
    }
    Ok(())
}

/// Most labelled ticks on the x and the y axis.
const MAX_TICKS: (usize, usize) = (8, 8);

/// Space around a panel's chart (px).
const MARGIN: u32 = 10;

/// The ticks of a drawn range on an axis of `scale`.
fn axis_ticks((lo, hi): (f64, f64), scale: Scale, max: usize) -> ticks::Ticks {
    match scale {
        Scale::Linear => ticks::linear(lo, hi, max),
        Scale::Log => ticks::log(lo, hi, max),
    }
}

/// A linear axis with the ticks of [`ticks`]: the labelled ones for the
/// mesh's bold lines and labels, the minor ones for its light lines.
#[derive(Clone)]
struct TickedAxis {
    inner: RangedCoordf64,
    ticks: ticks::Ticks,
}

impl Ranged for TickedAxis {
    type FormatOption = DefaultFormatting;
    type ValueType = f64;

    fn map(&self, v: &f64, limit: (i32, i32)) -> i32 {
        self.inner.map(v, limit)
    }

    fn key_points<H: KeyPointHint>(&self, hint: H) -> Vec<f64> {
        if hint.weight().allow_light_points() {
            self.ticks.minor.clone()
        } else {
            self.ticks.major.clone()
        }
    }

    fn range(&self) -> std::ops::Range<f64> {
        self.inner.range()
    }
}

/// The label of the tick nearest `v`.
fn tick_label(t: &ticks::Ticks, v: f64) -> String {
    let i = (0..t.major.len()).min_by(|a, b| (t.major[*a] - v).abs().total_cmp(&(t.major[*b] - v).abs()));
    i.map(|i| t.labels[i].clone()).unwrap_or_default()
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    panel: &Panel,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let area = area.titled(&panel.title, font(font_px::CAPTION))?;
    let mut area = area;
    for line in panel.note.iter().flat_map(|n| n.lines()) {
        area = area.titled(line, font(font_px::SMALL))?;
    }
    let (mut x0, mut x1) = panel.range(0);
    let (mut y0, mut y1) = panel.range(1);
    let small = font(font_px::SMALL);
    let text = |s: &str, f: (&str, f64)| area.estimate_text_size(s, &f.into_text_style(&area));
    // Label areas: the widest y tick label (of the data's range) beside
    // the rotated y description; a tick label over the x description.
    let yt = axis_ticks((y0, y1), panel.y_scale, MAX_TICKS.1);
    let mut tick_w = 0;
    for l in &yt.labels {
        tick_w = tick_w.max(text(l, small)?.0);
    }
    let desc_h = text("Ag", font(font_px::AXIS))?.1;
    let y_area = tick_w + desc_h + 24;
    let x_area = text("0", small)?.1 + desc_h + 22;
    if panel.equal_aspect {
        // Same units per pixel on both axes.
        let (w, h) = area.dim_in_pixel();
        let w = (w as f64 - (y_area + 3 * MARGIN) as f64).max(1.0);
        let h = (h as f64 - (x_area + 2 * MARGIN) as f64).max(1.0);
        let s = ((x1 - x0) / w).max((y1 - y0) / h);
        let (cx, cy) = ((x0 + x1) / 2.0, (y0 + y1) / 2.0);
        (x0, x1) = (cx - s * w / 2.0, cx + s * w / 2.0);
        (y0, y1) = (cy - s * h / 2.0, cy + s * h / 2.0);
    }
    let xt = ticks::linear(x0, x1, MAX_TICKS.0);
    let yt = axis_ticks((y0, y1), panel.y_scale, MAX_TICKS.1);
    let mut chart = ChartBuilder::on(&area)
        .margin(MARGIN)
        .margin_right(2 * MARGIN)
        .x_label_area_size(x_area)
        .y_label_area_size(y_area)
        .build_cartesian_2d(
            TickedAxis { inner: (x0..x1).into(), ticks: xt.clone() },
            TickedAxis { inner: (y0..y1).into(), ticks: yt.clone() },
        )?;
    let (fx, fy) = (|v: &f64| tick_label(&xt, *v), |v: &f64| tick_label(&yt, *v));
    chart
        .configure_mesh()
        .x_desc(panel.x_label.as_str())
        .y_desc(panel.y_label.as_str())
        .x_label_formatter(&fx)
        .y_label_formatter(&fy)
        .label_style(small)
        .axis_desc_style(font(font_px::AXIS))
        .bold_line_style(RGBColor(205, 205, 205))
        .light_line_style(RGBColor(238, 238, 238))
        .draw()?;
    let base = chart.plotting_area().get_base_pixel();
    let mut pixels = Vec::new();
    for s in &panel.series {
        let color = palette(s.color);
        let pts: Vec<(f64, f64)> = panel.drawn_points(s).collect();
        pixels.push(pts.iter().map(|p| chart.backend_coord(p)).map(|(x, y)| (x - base.0, y - base.1)).collect());
        let pts = pts.into_iter();
        let drawn = match s.style {
            Style::Dashed(i) => {
                let (dash, gap) = DASHES[i % DASHES.len()];
                chart.draw_series(DashedLineSeries::new(pts, dash, gap, color.stroke_width(2)))?
            }
            Style::Line => chart.draw_series(LineSeries::new(pts, color.stroke_width(2)))?,
            Style::Thin => chart.draw_series(LineSeries::new(pts, color.stroke_width(1)))?,
            Style::Marker => chart.draw_series(pts.map(|p| Circle::new(p, 6, color.filled())))?,
        };
        if s.hide_in_legend {
            continue;
        }
        let drawn = drawn.label(s.label.as_str());
        match s.style {
            Style::Marker => drawn.legend(move |(x, y)| Circle::new((x + 14, y), 6, color.filled())),
            Style::Dashed(i) => {
                // The pattern, scaled to fit twice into the 30 px sample.
                let (dash, gap) = DASHES[i % DASHES.len()];
                let k = 15.0 / f64::from(dash + gap);
                let (d, g) = ((f64::from(dash) * k).round() as i32, (f64::from(gap) * k).round() as i32);
                drawn.legend(move |(x, y)| {
                    let segs = [(x, x + d), (x + d + g, x + 2 * d + g)];
                    EmptyElement::at((0, 0))
                        + PathElement::new(vec![(segs[0].0, y), (segs[0].1, y)], color.stroke_width(2))
                        + PathElement::new(vec![(segs[1].0, y), (segs[1].1, y)], color.stroke_width(2))
                })
            }
            Style::Line | Style::Thin => {
                drawn.legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 30, y)], color.stroke_width(3)))
            }
        };
    }
    let position = match panel.legend {
        Legend::UpperRight => SeriesLabelPosition::UpperRight,
        Legend::LowerRight => SeriesLabelPosition::LowerRight,
        Legend::UpperLeft => SeriesLabelPosition::UpperLeft,
        Legend::LowerLeft => SeriesLabelPosition::LowerLeft,
        Legend::MiddleRight => SeriesLabelPosition::MiddleRight,
        Legend::Best => {
            // The box plotters draws: the labels, a 40 px sample column and
            // 10 px margins.
            let style = small.into_text_style(&area);
            let mut lines = MultiLineText::<(i32, i32), &str>::new((0, 0), &style);
            for s in panel.series.iter().filter(|s| !s.hide_in_legend) {
                lines.push_line(s.label.as_str());
            }
            let (w, h) = lines.estimate_dimension().unwrap_or((200, 100));
            let (pw, ph) = chart.plotting_area().dim_in_pixel();
            let boxes = legend::candidates((w + LEGEND_SAMPLE + 20, h + 20), (pw as i32, ph as i32));
            let r = legend::best(&boxes, &pixels).unwrap_or(boxes[0]);
            SeriesLabelPosition::Coordinate(r.x, r.y)
        }
    };
    chart
        .configure_series_labels()
        .position(position)
        .legend_area_size(LEGEND_SAMPLE)
        .background_style(WHITE.mix(0.85))
        .border_style(RGBColor(180, 180, 180))
        .label_font(small)
        .draw()?;
    Ok(())
}

/// Width of the legend's sample column (px): a 30 px line and a gap.
const LEGEND_SAMPLE: i32 = 40;
