//! Angles in description files: a number (rad) or a multiple of π.

use serde::Deserialize;

/// An angle: a number (rad) or a multiple of π written `"pi/2"`, `"-pi/4"`,
/// `"2*pi"`, `"3*pi/2"`.
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(untagged)]
pub(super) enum Angle {
    Number(f64),
    Text(String),
}

impl Default for Angle {
    fn default() -> Self {
        Angle::Number(0.0)
    }
}

impl Angle {
    pub(super) fn value(&self) -> Result<f64, String> {
        match self {
            Angle::Number(v) => Ok(*v),
            Angle::Text(t) => parse_angle(t).ok_or_else(|| {
                format!(
                    "`{t}` is not an angle: write a number (rad) or a multiple of pi such as \"pi/2\" or \"-3*pi/4\""
                )
            }),
        }
    }
}

/// Parses an angle written as a number (rad) or a multiple of π: `"pi/2"`,
/// `"-pi/4"`, `"2*pi"`, `"3*pi/2"`, `"0.25"`.
pub fn parse_angle(text: &str) -> Option<f64> {
    let t: String = text.chars().filter(|c| !c.is_whitespace()).collect();
    let (sign, t) = match t.strip_prefix('-') {
        Some(rest) => (-1.0, rest.to_string()),
        None => (1.0, t),
    };
    if let Ok(v) = t.parse::<f64>() {
        return Some(sign * v);
    }
    let (num, den) = match t.split_once('/') {
        Some((n, d)) => (n.to_string(), d.parse::<f64>().ok()?),
        None => (t, 1.0),
    };
    let factor = match num.as_str() {
        "pi" => 1.0,
        _ => num.strip_suffix("*pi")?.parse::<f64>().ok()?,
    };
    Some(sign * factor * std::f64::consts::PI / den)
}

#[cfg(test)]
mod tests {
    use super::parse_angle;
    use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

    #[test]
    fn angles_as_multiples_of_pi() {
        assert_eq!(parse_angle("pi/2"), Some(FRAC_PI_2));
        assert_eq!(parse_angle("-pi/2"), Some(-FRAC_PI_2));
        assert_eq!(parse_angle("pi"), Some(PI));
        assert_eq!(parse_angle("-3*pi/4"), Some(-3.0 * PI / 4.0));
        assert_eq!(parse_angle(" pi / 4 "), Some(FRAC_PI_4));
        assert_eq!(parse_angle("0.25"), Some(0.25));
        assert_eq!(parse_angle("tau"), None);
        assert_eq!(parse_angle("pi/x"), None);
    }
}
