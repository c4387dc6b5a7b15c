//! Drawing a [`Figure`] on a plotters backend: the title, then per panel
//! its caption and note, the axes with the ticks of [`ticks`], the lines
//! and the legend (placed by [`legend`] for [`Legend::Best`]).

use super::{font, font_px, legend, palette, ticks, Figure, Legend, Panel, Scale, Style, DASHES};
use plotters::coord::ranged1d::{DefaultFormatting, KeyPointHint, Ranged};
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Draws `fig` on `root`.
pub(super) fn draw<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, fig: &Figure) -> Result<(), String> {
    root.fill(&WHITE).map_err(|e| e.to_string())?;
    let inner = root.margin(8, 0, 0, 0).titled(&fig.title, font(font_px::TITLE)).map_err(|e| e.to_string())?;
    let areas = inner.split_evenly((fig.rows, fig.cols));
    for (area, panel) in areas.iter().zip(&fig.panels) {
        draw_panel(area, panel).map_err(|e| e.to_string())?;
    }
    Ok(())
}

/// Most labelled ticks on the x and the y axis.
pub(super) const MAX_TICKS: (usize, usize) = (8, 8);

/// Space around a panel's chart (px).
const MARGIN: u32 = 10;

/// The ticks of a drawn range on an axis of `scale`.
fn axis_ticks((lo, hi): (f64, f64), scale: Scale, max: usize) -> ticks::Ticks {
    match scale {
        Scale::Linear => ticks::linear(lo, hi, max),
        Scale::Log => ticks::log(lo, hi, max),
        Scale::SymLog(k) => ticks::symlog(lo, hi, k, max),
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
            Style::Faint => chart.draw_series(LineSeries::new(pts, color.mix(0.55).stroke_width(1)))?,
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
            Style::Line | Style::Thin | Style::Faint => {
                drawn.legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 30, y)], color.stroke_width(3)))
            }
        };
    }
    // No legend box for a panel whose series are all unlabelled.
    if panel.series.iter().all(|s| s.hide_in_legend) {
        return Ok(());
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
