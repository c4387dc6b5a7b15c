//! The pictures of `kanegen paper`, checked in their SVG: readable text and
//! clean tick labels without markup (all figures), Fig. 2's path with its
//! start and end marked, Fig. 3's torque panels scaled to their data with
//! the limits stated, Fig. 5 (A)'s wrists apart on a symmetric log axis
//! under their drawn velocity limit, and Fig. 5 (B) drawn so that each
//! joint can be told apart.
//!
//! The experiments run once in-process ([`paper::run`], about 3 s in a
//! release build); every test reads the files it wrote.

use crate::common;

use crate::common::nan_max;
use common::svg::{circles, color, polylines, texts, tick_value, Polyline, Text};
use kanegen::paper::{self, Report};
use kanegen::plot::{self, Style};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

struct Run {
    dir: PathBuf,
    report: Report,
}

fn run() -> &'static Run {
    static RUN: OnceLock<Run> = OnceLock::new();
    RUN.get_or_init(|| {
        let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("paper-figures-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let report = paper::run(&dir).unwrap();
        Run { dir, report }
    })
}

fn svg(stem: &str) -> String {
    std::fs::read_to_string(run().dir.join(format!("{stem}.svg"))).unwrap()
}

/// Which of the 2×2 panels a pixel lies in: (row, column). The panels
/// split the picture evenly below a title about 45 px high.
fn panel_of((x, y): (f64, f64), (w, h): (f64, f64)) -> (usize, usize) {
    (usize::from(y > 45.0 + (h - 45.0) / 2.0), usize::from(x > w / 2.0))
}

/// The y-axis tick labels per panel, top to bottom: (value, pixel y).
fn y_ticks(texts: &[Text], size: (f64, f64)) -> BTreeMap<(usize, usize), Vec<(String, f64)>> {
    let mut m: BTreeMap<_, Vec<_>> = BTreeMap::new();
    for t in texts.iter().filter(|t| t.anchor == "end" && !t.rotated) {
        m.entry(panel_of((t.x, t.y), size)).or_default().push((t.content.clone(), t.y));
    }
    m
}

/// The x-axis tick labels per panel, left to right.
fn x_ticks(texts: &[Text], size: (f64, f64)) -> BTreeMap<(usize, usize), Vec<String>> {
    let mut m: BTreeMap<_, Vec<_>> = BTreeMap::new();
    let numeric =
        |s: &str| s.starts_with(|c: char| c.is_ascii_digit() || c == '-' || c == '\u{2212}') && !s.contains(' ');
    for t in texts.iter().filter(|t| t.anchor == "middle" && !t.rotated && numeric(&t.content)) {
        m.entry(panel_of((t.x, t.y), size)).or_default().push(t.content.clone());
    }
    m
}

const FIGURES: [(&str, (f64, f64)); 3] =
    [("fig2_flange_path", (1400.0, 1050.0)), ("fig3_torques", (1500.0, 1050.0)), ("fig5_velocities", (1400.0, 1050.0))];

/// The smallest font size allowed (CSS px in the SVG; the PNG is drawn at
/// the same size): 20 px of a 1400 px wide picture printed 17 cm wide is
/// 2.4 mm, 7 pt.
const MIN_FONT_PX: f64 = 20.0;

#[test]
fn text_is_readable_at_page_width_and_tick_labels_are_clean_numbers() {
    for (stem, size) in FIGURES {
        let texts = texts(&svg(stem));
        assert!(texts.len() > 40, "{stem}: only {} texts", texts.len());
        for t in &texts {
            assert!(t.size >= MIN_FONT_PX, "{stem}: `{}` is {} px", t.content, t.size);
        }
        let (ys, xs) = (y_ticks(&texts, size), x_ticks(&texts, size));
        assert_eq!(ys.len(), 4, "{stem}: y tick labels in {} panels: {ys:?}", ys.len());
        assert_eq!(xs.len(), 4, "{stem}: x tick labels in {} panels: {xs:?}", xs.len());
        let axes = ys.values().map(|v| v.iter().map(|l| l.0.clone()).collect::<Vec<_>>()).chain(xs.values().cloned());
        for labels in axes {
            assert!(labels.len() >= 3, "{stem}: {labels:?}");
            for l in &labels {
                assert!(tick_value(l).is_some(), "{stem}: tick label `{l}` is not a number");
            }
            // All labels of an axis have as many decimals, and fewer would
            // not do: not every one ends in 0 ("0.0, 0.5, 1.0" is fine,
            // "0.0, 20000.0" is not).
            let decimals: Vec<usize> = labels.iter().map(|l| l.split_once('.').map_or(0, |(_, d)| d.len())).collect();
            assert!(decimals.iter().all(|d| *d == decimals[0]), "{stem}: {labels:?}");
            if decimals[0] > 0 {
                assert!(!labels.iter().all(|l| l.ends_with('0')), "{stem}: needless trailing zeros in {labels:?}");
            }
        }
    }
}

/// The y pixel extent of the polylines of the given colours and width 2
/// with all their points in `panel`.
fn curves<'a>(lines: &'a [Polyline], colours: &[&str], panel: (usize, usize), size: (f64, f64)) -> Vec<&'a Polyline> {
    lines
        .iter()
        .filter(|l| colours.contains(&l.stroke.as_str()) && l.width == 2.0 && l.points.len() > 100)
        .filter(|l| l.points.iter().all(|p| panel_of(*p, size) == panel))
        .collect()
}

#[test]
fn fig3_torque_panels_are_scaled_to_their_data_and_state_the_limits() {
    let size = FIGURES[1].1;
    let text = svg("fig3_torques");
    let (texts, lines) = (texts(&text), polylines(&text));
    let ys = y_ticks(&texts, size);
    let tau = &run().report.fig3.tau;
    for (panel, joints) in [((0, 0), 0..3), ((1, 0), 3..6)] {
        // The data's range and its pixel extent.
        let (lo, hi) = tau
            .iter()
            .flat_map(|t| t[joints.clone()].to_vec())
            .fold((f64::MAX, f64::MIN), |(lo, hi), v| (lo.min(v), hi.max(v)));
        let colours: Vec<&str> = joints.clone().map(color).collect();
        let drawn = curves(&lines, &colours, panel, size);
        assert_eq!(drawn.len(), 3, "panel {panel:?}: {} joint curves", drawn.len());
        let pys = drawn.iter().flat_map(|l| l.points.iter().map(|p| p.1));
        let (top, bottom) = pys.fold((f64::MAX, f64::MIN), |(a, b), y| (a.min(y), b.max(y)));
        // The axis: a linear map from the tick labels; its pixel extent from
        // the vertical axis line left of the curves.
        let ticks: Vec<(f64, f64)> = ys[&panel].iter().map(|(l, y)| (tick_value(l).unwrap(), *y)).collect();
        let ((v0, p0), (v1, p1)) = (ticks[0], ticks[ticks.len() - 1]);
        let px = |v: f64| p0 + (v - v0) * (p1 - p0) / (v1 - v0);
        assert!((px(hi) - top).abs() <= 2.0 && (px(lo) - bottom).abs() <= 2.0, "panel {panel:?}: tick labels off");
        let x_left = drawn[0].points[0].0;
        let axis = lines
            .iter()
            .filter(|l| l.stroke == "#000000" && l.points.len() == 2 && l.points[0].0 == l.points[1].0)
            .filter(|l| panel_of(l.points[0], size) == panel && l.points[0].0 < x_left && l.points[0].0 > x_left - 5.0)
            .map(|l| (l.points[1].1 - l.points[0].1).abs())
            .fold(0.0, nan_max);
        let fill = (bottom - top) / axis;
        eprintln!("panel {panel:?}: τ {lo:.3}…{hi:.3} N·m fills {:.1} % of the {axis} px axis", 100.0 * fill);
        // A limit line may shrink the data to 1/1.5 of the span, and the
        // range is padded by 5 % each side: at least 1/(1.5 · 1.1) = 61 %.
        assert!(fill >= 1.0 / (paper::LIMIT_LINE_FACTOR * 1.1), "panel {panel:?}: data fill {fill}");
        // Here every limit is far off the data (330, 150 and 56 N·m against
        // peaks of 73, 37 and 1.3 N·m): no limit line, the data fill the 91 %
        // inside the padding, and the note states the limits.
        assert!((fill - 1.0 / 1.1).abs() < 0.01, "panel {panel:?}: data fill {fill}");
    }
    let all: String = texts.iter().map(|t| t.content.as_str()).collect::<Vec<_>>().join("\n");
    for needle in [
        "limits off scale: ±330 N·m (joints 1, 2), ±150 N·m (joint 3)",
        "limits off scale: ±56 N·m (joints 4, 5, 6)",
        "largest |τ|/limit: 25 % (joint 3)",
        "largest |τ|/limit: 2 % (joint 4)",
    ] {
        assert!(all.contains(needle), "no `{needle}` in\n{all}");
    }
    assert!(!lines.iter().any(|l| l.points.len() == 2 && l.stroke == color(7)), "a grey limit dash is drawn");
}

#[test]
fn fig3_limit_lines_near_the_data_are_drawn_each_in_its_own_style() {
    // The lift's torques ×4: joint 2 peaks at 294 N·m, so its +330 N·m
    // limit is within 1.5× of the span of joints 1–3, and so is joint 3's
    // +150 (inside the data); the negative limits are not.
    let mut f = run().report.fig3.clone();
    for t in &mut f.tau {
        *t = t.map(|v| 4.0 * v);
    }
    let fig = f.figure();
    let a = &fig.panels[0];
    let limits: Vec<_> = a.series.iter().filter(|s| matches!(s.style, Style::Dashed(_))).collect();
    let described: Vec<_> = limits.iter().map(|s| (s.label.as_str(), s.points[0].1, s.style, s.color)).collect();
    assert_eq!(
        described,
        [
            ("+330 N·m limit (joints 1, 2)", 330.0, Style::Dashed(0), 7),
            ("+150 N·m limit (joint 3)", 150.0, Style::Dashed(1), 2)
        ]
    );
    let note = a.note.as_deref().unwrap();
    assert!(note.starts_with("limits off scale: −330 N·m (joints 1, 2), −150 N·m (joint 3)\n"), "{note}");
    // The y range: the data and the +330 line, padded by 5 %; the span at
    // most 1.5 × the data's (·1.1 for the padding).
    let (lo, hi) = a.range(1);
    let peak = f.peak_torques()[1];
    assert!(hi > 330.0 && hi < 330.0 + 0.05 * (330.0 - lo) + 1e-9, "{lo}…{hi}");
    assert!(hi - lo <= 1.1 * paper::LIMIT_LINE_FACTOR * (peak + 0.25), "{lo}…{hi}");

    // Drawn: the two limits' dashes differ in colour and length.
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("limit-lines-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    plot::write(&fig, &dir, "fig3_x4").unwrap();
    let lines = polylines(&std::fs::read_to_string(dir.join("fig3_x4.svg")).unwrap());
    let dash_lengths = |colour: &str| -> Vec<f64> {
        let mut v: Vec<f64> = lines
            .iter()
            .filter(|l| l.stroke == colour && l.points.len() == 2 && l.points[0].1 == l.points[1].1)
            .filter(|l| panel_of(l.points[0], (1500.0, 1050.0)) == (0, 0))
            .map(|l| (l.points[1].0 - l.points[0].0).abs())
            .collect();
        v.sort_by(f64::total_cmp);
        v
    };
    let (grey, green) = (dash_lengths(color(7)), dash_lengths(color(2)));
    // Over a 600 px wide panel: dozens of dashes, the median the pattern's dash.
    assert!(grey.len() > 25 && green.len() > 50, "{} grey, {} green dashes", grey.len(), green.len());
    let median = |v: &[f64]| v[v.len() / 2];
    assert_eq!((median(&grey), median(&green)), (f64::from(plot::DASHES[0].0), f64::from(plot::DASHES[1].0)));
}

#[test]
fn fig5_b_shows_each_joint_as_its_own_curve() {
    let size = FIGURES[2].1;
    let text = svg("fig5_velocities");
    let (texts, lines) = (texts(&text), polylines(&text));
    let ys = y_ticks(&texts, size);
    for (panel, joints) in [((1, 0), 0..3), ((1, 1), 3..6)] {
        // A log axis: powers of ten.
        assert!(ys[&panel].iter().all(|(l, _)| l.starts_with("10")), "{:?}", ys[&panel]);
        let mut means = Vec::new();
        for j in joints {
            let drawn = curves(&lines, &[color(j)], panel, size);
            assert_eq!(drawn.len(), 1, "joint {}: {} curves in panel {panel:?}", j + 1, drawn.len());
            // The mean height over the last two thirds (t ≥ 2 s): the
            // 1 kHz samples of the old picture put joints 1–3 (and 4, 5)
            // in one band around 0; the envelopes are apart.
            let p = &drawn[0].points;
            let tail = &p[p.len() / 3..];
            means.push((j + 1, tail.iter().map(|p| p.1).sum::<f64>() / tail.len() as f64));
        }
        eprintln!("panel {panel:?}: mean heights (px) {means:?}");
        for a in 0..3 {
            for b in a + 1..3 {
                assert!(
                    (means[a].1 - means[b].1).abs() >= 8.0,
                    "joints {} and {} overlap: {means:?}",
                    means[a].0,
                    means[b].0
                );
            }
        }
    }
    let all: String = texts.iter().map(|t| t.content.as_str()).collect::<Vec<_>>().join("\n");
    assert_eq!(all.matches("envelope: largest |dq/dt| per 50 ms over all 5 µs RK4 steps").count(), 2, "{all}");
}

#[test]
fn fig5_b_envelope_bounds_the_samples_and_follows_the_wrist() {
    let free = &run().report.fig5_free;
    let w = paper::ENVELOPE_WINDOW;
    for j in 0..6 {
        let e = free.speed_envelope(j, w);
        assert_eq!(e.len(), 2 * 6000 / w);
        // Each window's value is at least every sampled |q̇| in it (the
        // samples are RK4 states too), held over the window's 50 ms.
        for (n, pair) in e.chunks(2).enumerate() {
            let sampled = (n * w + 1..=(n + 1) * w).map(|k| free.qd[k][j].abs()).fold(0.0, nan_max);
            assert!(pair[0].1 >= sampled && pair[0].1 == pair[1].1, "joint {} window {n}", j + 1);
            assert_eq!((pair[0].0, pair[1].0), (paper::time(n * w), paper::time((n + 1) * w)));
        }
    }
    // Wrist 3 spins up almost steadily: its last window peaks within 0.5 %
    // of its last sample (87 371 rad/s).
    let last = free.speed_envelope(5, w).last().unwrap().1;
    let sample = free.qd[6000][5].abs();
    assert!(last >= sample && last < 1.005 * sample, "{last} vs {sample}");
}

#[test]
fn no_text_shows_markup() {
    // `τ_paper` showed its underscore; captions must not carry Markdown.
    for (stem, _) in FIGURES {
        for t in texts(&svg(stem)) {
            assert!(!t.content.contains(['_', '`']), "{stem}: `{}`", t.content);
        }
    }
}

#[test]
fn fig2_marks_the_start_and_the_end_of_the_path() {
    let size = FIGURES[0].1;
    let text = svg("fig2_flange_path");
    let (lines, dots) = (polylines(&text), circles(&text));
    let fig2 = &run().report.fig2;
    // The three projections: the path (joint colour 0, the longest line of
    // the panel), a green dot on its first point and a red one on its last.
    for panel in [(0, 0), (0, 1), (1, 0)] {
        let path = curves(&lines, &[color(0)], panel, size);
        assert_eq!(path.len(), 1, "panel {panel:?}");
        let (first, last) = (path[0].points[0], path[0].points[path[0].points.len() - 1]);
        for (end, fill) in [(first, color(2)), (last, color(3))] {
            let on = dots.iter().filter(|c| c.fill == fill && (c.x - end.0).abs() <= 1.5 && (c.y - end.1).abs() <= 1.5);
            assert_eq!(on.count(), 1, "panel {panel:?}: no {fill} dot at {end:?}");
        }
        // The two ends are apart (the path is 0.53 m long).
        assert!((first.0 - last.0).hypot(first.1 - last.1) > 20.0, "panel {panel:?}");
    }
    let all: String = texts(&text).iter().map(|t| t.content.as_str()).collect::<Vec<_>>().join("\n");
    assert_eq!(all.matches("end (t = 6 s)").count(), 3, "{all}");
    assert_eq!(fig2.t[fig2.t.len() - 1], 6.0);
}

#[test]
fn fig5_a_wrists_are_apart_on_a_symlog_axis_with_their_limit_drawn() {
    let size = FIGURES[2].1;
    let text = svg("fig5_velocities");
    let (texts, lines) = (texts(&text), polylines(&text));
    let panel = (0, 1);
    let ys = &y_ticks(&texts, size)[&panel];
    let labels: Vec<&str> = ys.iter().map(|(l, _)| l.as_str()).collect();
    assert_eq!(labels, ["0", "10⁻¹", "10⁰", "10¹"]);
    // Pixel y of a speed: linear in symlog(v) through the outer tick labels.
    let k = paper::WRIST_SYMLOG_DECADE;
    let at = |i: usize| (plot::symlog(tick_value(&ys[i].0).unwrap(), k), ys[i].1);
    let ((d0, p0), (d1, p1)) = (at(0), at(ys.len() - 1));
    let px = |v: f64| p0 + (plot::symlog(v, k) - d0) * (p1 - p0) / (d1 - d0);
    // Each wrist at its settled speed (the mean over t ≥ 2 s of the run's
    // samples: about 1, 5 and 50 rad/s).
    let damped = &run().report.fig5;
    let mut heights = Vec::new();
    for j in 3..6 {
        let drawn = curves(&lines, &[color(j)], panel, size);
        assert_eq!(drawn.len(), 1, "joint {}", j + 1);
        let tail = &drawn[0].points[drawn[0].points.len() / 3..];
        let mean_px = tail.iter().map(|p| p.1).sum::<f64>() / tail.len() as f64;
        let settled = damped.qd[2000..].iter().map(|v| v[j]).sum::<f64>() / (damped.qd.len() - 2000) as f64;
        eprintln!("joint {}: {settled:.3} rad/s drawn at {mean_px:.1} px (expected {:.1})", j + 1, px(settled));
        assert!((mean_px - px(settled)).abs() <= 3.0, "joint {}", j + 1);
        heights.push((format!("joint {}", j + 1), mean_px));
    }
    // The π rad/s limit (all three wrists'), grey dashes across the panel.
    let limit = std::f64::consts::PI;
    let dashes = lines
        .iter()
        .filter(|l| l.stroke == color(7) && l.points.len() == 2 && l.points[0].1 == l.points[1].1)
        .filter(|l| panel_of(l.points[0], size) == panel && (l.points[0].1 - px(limit)).abs() <= 1.5)
        .count();
    assert!(dashes > 20, "{dashes} dashes at π rad/s");
    heights.push(("the limit".into(), px(limit)));
    for a in 0..heights.len() {
        for b in a + 1..heights.len() {
            assert!(
                (heights[a].1 - heights[b].1).abs() >= 15.0,
                "{} and {} overlap: {heights:?}",
                heights[a].0,
                heights[b].0
            );
        }
    }
    let all: String = texts.iter().map(|t| t.content.as_str()).collect::<Vec<_>>().join("\n");
    for needle in [
        "joints 5, 6 exceed the π rad/s limit (peaks 5.1, 50.0 rad/s)",
        "π rad/s limit (joints 4, 5, 6)",
        "limits off scale: 2.094 rad/s (joints 1, 2), π rad/s (joint 3)",
    ] {
        assert!(all.contains(needle), "no `{needle}` in\n{all}");
    }
}
