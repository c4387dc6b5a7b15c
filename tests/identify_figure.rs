//! The picture `kanegen identify` writes (`<out stem>_fit.svg`), checked in
//! its SVG: per joint the measured torque drawn translucent over the
//! identified model (so that both stay visible), a residual panel beside
//! it with its RMS in the caption, the time axis labelled to its last tick,
//! and no Markdown in the captions.

use crate::common;

use common::svg::{color, polylines, texts};
use std::path::Path;
use std::process::Command;

#[test]
fn the_fit_figure_shows_measured_over_model_and_the_residuals() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("identify-figure-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    // 10 s at 1 kHz of a simulated, perturbed UR10 (it ends at 9.999 s).
    let data = dir.join("recorded.csv");
    let excitation = dir.join("excitation.csv");
    let ur10 = concat!(env!("CARGO_MANIFEST_DIR"), "/robots/ur10.toml");
    let run = |args: &[&str]| {
        let o = Command::new(env!("CARGO_BIN_EXE_kanegen")).args(args).output().unwrap();
        assert!(o.status.success(), "{args:?}: {}", String::from_utf8_lossy(&o.stderr));
    };
    run(&["excite", ur10, "--duration", "10", "--evaluations", "1", "--out", excitation.to_str().unwrap()]);
    run(&[
        "simulate-recording",
        ur10,
        "--trajectory",
        excitation.to_str().unwrap(),
        "--perturb",
        "20",
        "--friction",
        "3,5",
        "--out",
        data.to_str().unwrap(),
    ]);
    let out = dir.join("identified.toml");
    let o = Command::new(env!("CARGO_BIN_EXE_kanegen"))
        .args(["identify", ur10, "--data"])
        .arg(&data)
        .args(["--friction", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "identify: {}", String::from_utf8_lossy(&o.stderr));
    let svg = std::fs::read_to_string(dir.join("identified_fit.svg")).unwrap();
    let (texts, lines) = (texts(&svg), polylines(&svg));
    let all: Vec<&str> = texts.iter().map(|t| t.content.as_str()).collect();

    // Twelve panels: per joint the torques, then the residual.
    let names = ["base", "shoulder", "elbow", "wrist1", "wrist2", "wrist3"];
    for (j, name) in names.iter().enumerate() {
        let caption = format!("joint {} ({name})", j + 1);
        assert!(all.contains(&caption.as_str()), "no caption `{caption}` in {all:?}");
        let residual = format!("{caption}: residual, RMS ");
        assert_eq!(all.iter().filter(|t| t.starts_with(&residual) && t.ends_with(" N·m")).count(), 1, "{residual}");
    }
    assert!(all.iter().all(|t| !t.contains('`')), "Markdown in {all:?}");

    // The data (more than the axes' and grid's two points): per joint the
    // model (red, 2 px), then the measured torque over it (grey, 1 px,
    // translucent), and the residual (grey, 1 px, opaque).
    let data_lines: Vec<_> = lines.iter().filter(|l| l.points.len() > 100).collect();
    assert_eq!(data_lines.len(), 18, "{} data lines", data_lines.len());
    for j in 0..6 {
        let (model, measured, residual) = (data_lines[3 * j], data_lines[3 * j + 1], data_lines[3 * j + 2]);
        assert!(model.stroke == color(3) && model.width == 2.0 && model.opacity == 1.0, "joint {}: {model:?}", j + 1);
        assert!(measured.stroke == color(7) && measured.width == 1.0, "joint {}", j + 1);
        assert!(measured.opacity > 0.3 && measured.opacity < 0.8, "joint {}: opacity {}", j + 1, measured.opacity);
        assert!(residual.stroke == color(7) && residual.opacity == 1.0, "joint {}", j + 1);
        // Model and measured share the panel (same first x), the residual
        // is to the right of them.
        assert_eq!(model.points[0].0, measured.points[0].0, "joint {}", j + 1);
        assert!(residual.points[0].0 > model.points[0].0 + 500.0, "joint {}", j + 1);
    }

    // The time axes end on a labelled tick: 0…9.999 s is drawn to 10 s,
    // and every panel's last x label is "10".
    let x_labels = texts.iter().filter(|t| t.anchor == "middle" && !t.rotated);
    assert_eq!(x_labels.clone().filter(|t| t.content == "10").count(), 12);
    assert_eq!(x_labels.filter(|t| t.content == "8").count(), 12);
    std::fs::remove_dir_all(&dir).unwrap();
}
