//! A seeded, time-bounded mutation trial of a real URDF (`robots/ur10.urdf`,
//! given visuals, collisions and a material as real files have them), as
//! issue 26 ran it by hand: numbers replaced by NaN, ±inf, ±1e308 or
//! garbage; lines deleted, duplicated or swapped; tags and attributes
//! misspelt; the file truncated. Each mutant is generated into an empty
//! directory. No mutant may panic; a refusal must be a located [`LoadError`]
//! (a line number, always) and leave the directory empty; an acceptance
//! must write the whole file.
use kanegen_codegen::rng::SplitMix64;
use kanegen_codegen::{Config, Error, Function};
use std::path::Path;
use std::time::{Duration, Instant};

const UR10_URDF: &str = include_str!("../../robots/ur10.urdf");
/// Mutants tried, unless the time budget runs out first.
const CASES: usize = 300;
/// The time budget: the trial stops after it (300 mutants took 2.4–6.6 s in
/// release mode on the shared 2-core machine; debug builds are far slower).
const BUDGET: Duration = Duration::from_secs(20);
/// Fewer than this many mutants in the budget would make the trial a token
/// one (a debug build gets through fewer).
const AT_LEAST: usize = if cfg!(debug_assertions) { 5 } else { 40 };

/// The UR10 with what real URDFs also hold and the dynamics never use: a
/// `<material>` in `<robot>`, and a `<visual>` and a `<collision>` in every
/// link with inertia, so that mutants break those too.
fn with_geometry(urdf: &str) -> String {
    const GEOMETRY: &str = r#"</inertial>
    <visual>
      <origin xyz="0 0 0.05" rpy="0 0 1.5707963267948966"/>
      <geometry><mesh filename="package://ur_description/meshes/ur10/visual/link.dae" scale="1 1 1"/></geometry>
      <material name="grey"><color rgba="0.7 0.7 0.7 1"/></material>
    </visual>
    <collision>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.2"/></geometry>
    </collision>"#;
    let material = "<robot name=\"ur10\">\n  <material name=\"grey\"><color rgba=\"0.7 0.7 0.7 1\"/></material>";
    urdf.replace("</inertial>", GEOMETRY).replacen("<robot name=\"ur10\">", material, 1)
}

fn pick<'a, T>(rng: &mut SplitMix64, items: &'a [T]) -> &'a T {
    &items[(rng.next_u64() % items.len() as u64) as usize]
}

/// The byte ranges of the numbers inside attribute values.
fn numbers(text: &str) -> Vec<(usize, usize)> {
    let bytes = text.as_bytes();
    let mut out = Vec::new();
    let mut in_value = false;
    let mut i = 0;
    while i < bytes.len() {
        let b = bytes[i];
        if b == b'"' {
            in_value = !in_value;
        } else if in_value && (b.is_ascii_digit() || b == b'-') {
            let start = i;
            while i < bytes.len() && (bytes[i].is_ascii_alphanumeric() || b"-+.".contains(&bytes[i])) {
                i += 1;
            }
            out.push((start, i));
            continue;
        }
        i += 1;
    }
    out
}

/// One random mutation of `text`, and what it was.
fn mutate(rng: &mut SplitMix64, text: &str) -> (String, String) {
    let lines: Vec<&str> = text.lines().collect();
    let line = |rng: &mut SplitMix64| (rng.next_u64() % lines.len() as u64) as usize;
    let join = |l: Vec<&str>| l.join("\n") + "\n";
    match rng.next_u64() % 8 {
        0 | 1 => {
            let spans = numbers(text);
            let (a, b) = *pick(rng, &spans);
            let with = *pick(
                rng,
                &["NaN", "nan", "inf", "-inf", "1e308", "-1e308", "1e39", "abc", "1.2.3", "", "0x10", "1,5"],
            );
            (format!("{}{with}{}", &text[..a], &text[b..]), format!("number at byte {a} replaced by `{with}`"))
        }
        2 => {
            let k = line(rng);
            let mut l = lines.clone();
            l.remove(k);
            (join(l), format!("line {} deleted", k + 1))
        }
        3 => {
            let k = line(rng);
            let mut l = lines.clone();
            l.insert(k, lines[k]);
            (join(l), format!("line {} duplicated", k + 1))
        }
        4 => {
            let (a, b) = (line(rng), line(rng));
            let mut l = lines.clone();
            l.swap(a, b);
            (join(l), format!("lines {} and {} swapped", a + 1, b + 1))
        }
        5 | 6 => {
            // A letter of a tag or attribute name changed, doubled or dropped.
            let names: Vec<usize> = text
                .match_indices(['<', ' '])
                .map(|(i, _)| i + 1)
                .filter(|&i| text.as_bytes().get(i).is_some_and(|b| b.is_ascii_lowercase()))
                .collect();
            let at = *pick(rng, &names) + (rng.next_u64() % 3) as usize;
            let at = if text.as_bytes()[at].is_ascii_alphabetic() { at } else { at - 1 };
            let edit = match rng.next_u64() % 3 {
                0 => format!("{}x{}", &text[..at], &text[at + 1..]),
                1 => format!("{}{}{}", &text[..at], &text[at..at + 1], &text[at..]),
                _ => format!("{}{}", &text[..at], &text[at + 1..]),
            };
            (edit, format!("name misspelt at byte {at}"))
        }
        _ => {
            let at = (rng.next_u64() % text.len() as u64) as usize;
            (text[..at].to_string(), format!("truncated at byte {at}"))
        }
    }
}

fn files_in(dir: &Path) -> Vec<String> {
    std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().file_name().to_string_lossy().into_owned()).collect()
}

#[test]
fn mutated_ur10_urdfs_are_refused_with_a_line_or_generated_whole() {
    let root = std::env::temp_dir().join(format!("kanegen-mutations-{}", std::process::id()));
    let start = Instant::now();
    // Another seed explores further: KANEGEN_MUTATION_SEED=7 cargo test --release -p kanegen-codegen --test suite mutations::
    let seed = std::env::var("KANEGEN_MUTATION_SEED").ok().and_then(|s| s.parse().ok()).unwrap_or(26);
    let mut rng = SplitMix64::new(seed);
    let (mut refused, mut accepted, mut ran) = (0, 0, 0);
    let original = with_geometry(UR10_URDF);
    // Unmutated, the file generates, without a warning.
    std::fs::create_dir_all(&root).unwrap();
    let file = root.join("ur10.urdf");
    std::fs::write(&file, &original).unwrap();
    assert_eq!(Config::from_file(&file).warnings(), []);
    assert_eq!(Config::from_file(&file).multibody().unwrap().dof(), 6);
    for case in 0..CASES {
        if start.elapsed() > BUDGET {
            break;
        }
        let (text, what) = mutate(&mut rng, &original);
        let dir = root.join(format!("case{case}"));
        let out = dir.join("out");
        std::fs::create_dir_all(&out).unwrap();
        let file = dir.join("ur10.urdf");
        std::fs::write(&file, &text).unwrap();
        let functions = [Function::ForwardKinematics, Function::Torques, Function::ForwardDynamics];
        let result = std::panic::catch_unwind(|| {
            // No tip named: a mutant with a second moving leaf is refused at
            // that leaf's line, like every other refusal.
            let config = Config::from_file(&file).functions(&functions).x4(false);
            (config.warnings(), config.write_to_dir(&out))
        });
        let Ok((_warnings, result)) = result else { panic!("case {case} ({what}) panicked") };
        match result {
            Err(Error::Load(e)) => {
                assert!(e.line.is_some(), "case {case} ({what}): refused without a line: {e}");
                assert!(e.file.ends_with("ur10.urdf"), "case {case} ({what}): {e}");
                assert!(files_in(&out).is_empty(), "case {case} ({what}): a refusal left {:?}", files_in(&out));
                refused += 1;
            }
            Err(e) => panic!("case {case} ({what}): refused without naming the file and line: {e}"),
            Ok(paths) => {
                assert_eq!(paths.len(), 1, "case {case} ({what})");
                let code = std::fs::read_to_string(&paths[0]).unwrap();
                assert!(code.contains("pub fn forward_dynamics(") && code.ends_with("}\n"), "case {case} ({what})");
                assert_eq!(files_in(&out).len(), 1, "case {case} ({what}): no temporary file left");
                accepted += 1;
            }
        }
        ran += 1;
        std::fs::remove_dir_all(&dir).unwrap();
    }
    let _ = std::fs::remove_dir_all(&root);
    eprintln!(
        "seed {seed}: {ran} mutants in {:.1} s: {refused} refused, {accepted} generated",
        start.elapsed().as_secs_f64()
    );
    assert!(ran >= AT_LEAST, "only {ran} mutants ran in {BUDGET:?}");
    // Both outcomes occur, so neither check is idle.
    assert!(refused >= ran / 5 && accepted >= ran / 10, "{refused} refused, {accepted} accepted of {ran}");
}
