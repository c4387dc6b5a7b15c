//! Reading the SVG pictures that `kanegen paper` and `kanegen identify`
//! write (plotters' SVG backend): their texts, polylines and circles
//! (`tests/paper_figures.rs`, `tests/identify_figure.rs`).

/// A `<text>` element of the SVG.
#[derive(Debug)]
pub struct Text {
    pub x: f64,
    pub y: f64,
    pub size: f64,
    pub anchor: String,
    pub rotated: bool,
    pub content: String,
}

/// A `<polyline>` element of the SVG.
#[derive(Debug)]
pub struct Polyline {
    pub stroke: String,
    pub width: f64,
    pub points: Vec<(f64, f64)>,
    /// The `opacity` attribute (1 when absent).
    pub opacity: f64,
}

pub fn attr<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let start = tag.find(&format!(" {name}=\""))? + name.len() + 3;
    Some(&tag[start..start + tag[start..].find('"')?])
}

pub fn number(tag: &str, name: &str) -> f64 {
    attr(tag, name).unwrap_or_else(|| panic!("no {name} in {tag}")).parse().unwrap()
}

pub fn texts(svg: &str) -> Vec<Text> {
    svg.split("<text")
        .skip(1)
        .map(|chunk| {
            let (tag, rest) = chunk.split_once('>').unwrap();
            let content = rest.split("</text>").next().unwrap().trim();
            Text {
                x: number(tag, "x"),
                y: number(tag, "y"),
                size: number(tag, "font-size"),
                anchor: attr(tag, "text-anchor").unwrap_or("").to_string(),
                rotated: attr(tag, "transform").is_some(),
                content: content.replace("&lt;", "<").replace("&gt;", ">").replace("&amp;", "&"),
            }
        })
        .collect()
}

pub fn polylines(svg: &str) -> Vec<Polyline> {
    svg.split("<polyline")
        .skip(1)
        .map(|chunk| {
            let tag = chunk.split("/>").next().unwrap();
            let points = attr(tag, "points")
                .unwrap()
                .split_whitespace()
                .map(|p| {
                    let (x, y) = p.split_once(',').unwrap();
                    (x.parse().unwrap(), y.parse().unwrap())
                })
                .collect();
            Polyline {
                stroke: attr(tag, "stroke").unwrap().to_string(),
                width: number(tag, "stroke-width"),
                points,
                opacity: attr(tag, "opacity").map_or(1.0, |o| o.parse().unwrap()),
            }
        })
        .collect()
}

/// The SVG colour of palette entry `i` (the joints' colours, `src/plot.rs`).
pub fn color(i: usize) -> &'static str {
    ["#1F77B4", "#FF7F0E", "#2CA02C", "#D62728", "#9467BD", "#8C564B", "#E377C2", "#505050"][i]
}

/// A tick label's value: `−12.5` (with a true minus, U+2212) or `10⁻³`;
/// `None` for other text, a hyphen-minus included.
pub fn tick_value(s: &str) -> Option<f64> {
    if let Some(exp) = s.strip_prefix("10").filter(|e| !e.is_empty() && e.chars().all(|c| "⁻⁰¹²³⁴⁵⁶⁷⁸⁹".contains(c)))
    {
        let digits: String = exp
            .chars()
            .map(|c| match c {
                '⁻' => '-',
                c => char::from(b'0' + "⁰¹²³⁴⁵⁶⁷⁸⁹".chars().position(|d| d == c).unwrap() as u8),
            })
            .collect();
        return Some(10f64.powi(digits.parse().ok()?));
    }
    let plain = s.strip_prefix('\u{2212}').map(|a| format!("-{a}")).unwrap_or_else(|| s.to_string());
    (plain.chars().all(|c| c.is_ascii_digit() || c == '.' || c == '-') && !s.starts_with('-'))
        .then(|| plain.parse().ok())
        .flatten()
}

/// A filled `<circle>` of the SVG: centre (px) and fill colour.
#[derive(Debug)]
pub struct Circle {
    pub x: f64,
    pub y: f64,
    pub fill: String,
}

pub fn circles(svg: &str) -> Vec<Circle> {
    svg.split("<circle")
        .skip(1)
        .map(|chunk| {
            let tag = chunk.split("/>").next().unwrap();
            Circle { x: number(tag, "cx"), y: number(tag, "cy"), fill: attr(tag, "fill").unwrap_or("").to_string() }
        })
        .collect()
}
