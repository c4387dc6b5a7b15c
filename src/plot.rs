//! Line charts for the experiments, drawn twice from one description: as SVG
//! (vector, for the web) and as PNG (with the DejaVu Sans font the repository
//! carries, registered with plotters' `ab_glyph` text renderer).

use plotters::prelude::*;
use plotters::style::FontStyle;
use std::path::Path;
use std::sync::OnceLock;

/// The embedded font (DejaVu Sans; licence in `assets/fonts/`).
static FONT: &[u8] = include_bytes!("../assets/fonts/DejaVuSans.ttf");

/// The family name the charts ask for.
const FAMILY: &str = "sans-serif";

mod draw;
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

/// The size to ask plotters for to get at least `px` CSS pixels: its SVG
/// backend writes `font-size = size / 1.24`, and the mesh rounds the size
/// down to whole pixels, so it is rounded up here.
fn font(px: f64) -> (&'static str, f64) {
    (FAMILY, (px * 1.24).ceil())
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
    /// A thin solid line, 1 px, at 55 % opacity (data drawn over a model
    /// line that must stay visible under it).
    Faint,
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
    /// Symmetric logarithmic with the linear part `|y| ≤ c = 10ᵏ` (`k` the
    /// field): drawn as `y / c` there and as `sign(y) (1 + log₁₀(|y| / c))`
    /// beyond, so that values of different decades, zero and negative ones
    /// included, are all visible ([`symlog`]); ticks at 0 and ±10ᵉ, e ≥ k.
    SymLog(i32),
}

/// `y` on a symmetric log axis with the linear part `|y| ≤ 10ᵏ`
/// ([`Scale::SymLog`]): continuous and increasing, `±10ᵉ ↦ ±(1 + e − k)`.
pub fn symlog(y: f64, k: i32) -> f64 {
    let c = 10f64.powi(k);
    if y.abs() <= c {
        y / c
    } else {
        y.signum() * (1.0 + (y.abs() / c).log10())
    }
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

    /// With a symmetric logarithmic y axis, linear for `|y| ≤ 10ᵏ`
    /// ([`Scale::SymLog`]).
    pub fn with_symlog_y(mut self, k: i32) -> Self {
        self.y_scale = Scale::SymLog(k);
        self
    }

    /// The points as drawn: `(x, log₁₀ y)` on a log axis (points with
    /// y ≤ 0 left out), `(x, symlog(y))` on a symmetric log axis
    /// ([`symlog`]), else as given.
    pub fn drawn_points<'a>(&self, s: &'a Series) -> impl Iterator<Item = (f64, f64)> + 'a {
        let scale = self.y_scale;
        s.points.iter().filter(move |p| scale != Scale::Log || p.1 > 0.0).map(move |p| match scale {
            Scale::Linear => *p,
            Scale::Log => (p.0, p.1.log10()),
            Scale::SymLog(k) => (p.0, symlog(p.1, k)),
        })
    }

    /// The axis range drawn (in drawn coordinates, so `log₁₀ y` on a log
    /// axis): the data's range over all series, the y axis padded by 5 %
    /// of it, the x axis exact but for an end within 2 % of the span of the
    /// next tick, which is moved onto it so that the last tick is labelled
    /// (a 0…9.999 s record is drawn over 0…10 s); paths in space
    /// (`equal_aspect`) are padded on both axes. A flat range is widened by
    /// half its value (or ±0.5e-3).
    pub fn range(&self, axis: usize) -> (f64, f64) {
        let vals =
            self.series.iter().flat_map(|s| self.drawn_points(s).map(move |p| if axis == 0 { p.0 } else { p.1 }));
        let (lo, hi) = vals.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)));
        if !lo.is_finite() || !hi.is_finite() {
            return (0.0, 1.0);
        }
        let span = hi - lo;
        let pad = if span > 1e-9 * hi.abs().max(lo.abs()).max(1e-12) { 0.05 * span } else { 0.5 * hi.abs().max(1e-3) };
        // Time axes run over the data, to the ticks next to its ends when
        // they are near; paths in space get a margin.
        if axis == 0 && span > 0.0 && !self.equal_aspect {
            let step = ticks::nice_step(span, draw::MAX_TICKS.0);
            let (a, b) = ((lo / step).floor() * step, (hi / step).ceil() * step);
            let near = |gap: f64| gap <= 0.02 * span;
            (if near(lo - a) { a } else { lo }, if near(b - hi) { b } else { hi })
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
    // Neither file is written in part: the SVG is drawn into memory and
    // written atomically, the PNG drawn to a temporary file beside it and
    // renamed (removed on failure).
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, fig.size).into_drawing_area();
        draw::draw(&root, fig).map_err(err(&svg))?;
        root.present().map_err(|e| err(&svg)(e.to_string()))?;
    }
    crate::codegen::write_atomic(&svg, text.as_bytes()).map_err(|e| err(&svg)(e.to_string()))?;
    let tmp = dir.join(format!(".{stem}.tmp-{}.png", std::process::id()));
    let drawn = (|| {
        let root = BitMapBackend::new(&tmp, fig.size).into_drawing_area();
        draw::draw(&root, fig)?;
        root.present().map_err(|e| e.to_string())
    })()
    .and_then(|()| std::fs::rename(&tmp, &png).map_err(|e| e.to_string()));
    if let Err(e) = drawn {
        let _ = std::fs::remove_file(&tmp);
        return Err(err(&png)(e));
    }
    Ok([svg, png])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_panel_spans_its_data_padded_on_y_only() {
        let p = Panel::new("p", "t (s)", "v", vec![Series::line("a", vec![(0.0, -1.0), (6.0, 3.0)], 0)]);
        assert_eq!(p.range(0), (0.0, 6.0));
        assert_eq!(p.range(1), (-1.2, 3.2));
        // Flat data get ±half their value.
        let flat = Panel::new("p", "t", "v", vec![Series::line("a", vec![(0.0, 2.0), (1.0, 2.0)], 0)]);
        assert_eq!(flat.range(1), (1.0, 3.0));
    }

    #[test]
    fn a_log_panel_spans_the_decades_of_its_positive_data() {
        let pts = vec![(0.0, 0.0), (1.0, 1.0), (2.0, 1e4), (3.0, -5.0)];
        let p = Panel::new("p", "t (s)", "v", vec![Series::line("a", pts, 0)]).with_log_y();
        assert_eq!(p.drawn_points(&p.series[0]).collect::<Vec<_>>(), [(1.0, 0.0), (2.0, 4.0)]);
        assert_eq!(p.range(1), (-0.2, 4.2));
        assert_eq!(p.range(0), (1.0, 2.0));
    }

    #[test]
    fn a_time_axis_ends_on_its_last_tick_when_the_data_end_near_it() {
        let line = |t1: f64| Panel::new("p", "t (s)", "v", vec![Series::line("a", vec![(0.0, 0.0), (t1, 1.0)], 0)]);
        // 10,000 samples at 1 kHz end at 9.999 s: drawn to 10 (step 2).
        assert_eq!(line(9.999).range(0), (0.0, 10.0));
        assert_eq!(line(6.0).range(0), (0.0, 6.0));
        // 9.5 s is 0.5 s (5.3 %) short of the tick: kept.
        assert_eq!(line(9.5).range(0), (0.0, 9.5));
    }

    #[test]
    fn a_symlog_axis_is_linear_near_zero_and_logarithmic_beyond() {
        assert_eq!(symlog(0.0, 0), 0.0);
        assert_eq!(symlog(0.5, 0), 0.5);
        assert_eq!(symlog(-1.0, 0), -1.0);
        assert!((symlog(50.0, 0) - (1.0 + 50f64.log10())).abs() < 1e-15);
        assert!((symlog(-1000.0, -1) + 5.0).abs() < 1e-15);
        // Continuous at the threshold and increasing.
        assert!((symlog(1.0 + 1e-12, 0) - 1.0).abs() < 1e-11);
        let ys: Vec<f64> = (-300..=300).map(|i| symlog(f64::from(i) * 0.37, 0)).collect();
        assert!(ys.windows(2).all(|w| w[0] < w[1]));
        let p = Panel::new("p", "t", "v", vec![Series::line("a", vec![(0.0, 0.0), (1.0, 50.0)], 0)]).with_symlog_y(0);
        assert_eq!(p.drawn_points(&p.series[0]).count(), 2, "0 is drawn on a symlog axis");
    }
}
