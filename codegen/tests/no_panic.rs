//! Malformed robot files give errors, never panics: random text, and the
//! shipped robot files with random bytes deleted or replaced.
use kanegen_codegen::description::Options;
use kanegen_codegen::load::{parse_toml, parse_urdf};
use proptest::prelude::*;
use std::path::Path;

const UR10_TOML: &str = include_str!("../../robots/ur10.toml");
const UR10_URDF: &str = include_str!("../../robots/ur10.urdf");
const HAND: &str = include_str!("../../robots/two_finger_hand.toml");

/// `text` with the byte range `at..at + len` replaced by `with` (kept valid UTF-8).
fn mutate(text: &str, at: usize, len: usize, with: &str) -> String {
    let mut start = at % text.len();
    while !text.is_char_boundary(start) {
        start -= 1;
    }
    let mut end = (start + len).min(text.len());
    while !text.is_char_boundary(end) {
        end += 1;
    }
    format!("{}{}{}", &text[..start], with, &text[end..])
}

fn reduce_toml(text: &str) {
    if let Ok(d) = parse_toml(text, Path::new("fuzz.toml")) {
        let _ = d.multibody(&Options::default());
        let _ = d.multibody(&Options {
            tip: Some("left_tip".into()),
            lock: vec![("wrist".into(), 0.5)],
            floating_base: false,
        });
    }
}

fn reduce_urdf(text: &str) {
    if let Ok(d) = parse_urdf(text, Path::new("fuzz.urdf")) {
        let _ = d.multibody(&Options::default());
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn random_text(text in ".{0,400}") {
        reduce_toml(&text);
        reduce_urdf(&text);
    }

    #[test]
    fn mutated_robot_files(at in any::<usize>(), len in 0usize..40, with in "[-=\\[\\]{}\"<>/a-z0-9.,# \n]{0,8}") {
        reduce_toml(&mutate(UR10_TOML, at, len, &with));
        reduce_toml(&mutate(HAND, at, len, &with));
        reduce_urdf(&mutate(UR10_URDF, at, len, &with));
    }
}
