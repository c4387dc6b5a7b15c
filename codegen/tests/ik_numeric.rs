//! Numeric inverse kinematics (`kanegen_codegen::ik::numeric`, the f64
//! reference over the recursive kinematics): round trips on the Panda and
//! the UR10, non-finite poses, and the kernel source compiled `no_std`
//! for a Cortex-M target in `f32` and `f64`.

use crate::common::reference_values::nan_max;
use kanegen_codegen::ik::kernel::DlsSettings;
use kanegen_codegen::ik::kernel::{IK_DUPLICATE, IK_OUTSIDE_LIMITS, IK_UNREACHABLE, IK_VALID};
use kanegen_codegen::ik::numeric::{finish, limits, nearest_of, revolute, solve_numeric};
use kanegen_codegen::rng::SplitMix64;
use kanegen_codegen::{algo, Config, MultiBody, Robot};
use std::path::PathBuf;

fn repo(path: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..").join(path)
}

fn panda() -> MultiBody {
    Config::from_file(repo("robots/panda.toml")).multibody().unwrap()
}

/// The largest |entry| of `FK(q) − pose` (m for the last column, unitless
/// rotation entries, i.e. rad for small errors).
fn pose_error(mb: &MultiBody, q: &[f64], pose: &[[f64; 4]; 4]) -> f64 {
    let t = algo::forward_kinematics(mb, q);
    (0..3).flat_map(|i| (0..4).map(move |j| (i, j))).map(|(i, j)| (t[i][j] - pose[i][j]).abs()).fold(0.0, nan_max)
}

/// A joint vector uniform within the limits.
fn draw(rng: &mut SplitMix64, lower: &[f64], upper: &[f64]) -> Vec<f64> {
    lower.iter().zip(upper).map(|(l, u)| rng.uniform(*l, *u)).collect()
}

struct Rates {
    converged: usize,
    draws: usize,
    worst_pose_error: f64,
    iterations: Vec<u32>,
}

/// `draws` round trips: q drawn within the limits, pose = FK(q), a seed
/// from `seed_of(q)`; counts the solutions converged to 1e-10 and checks
/// that each reproduces the pose and respects the limits.
fn round_trips(
    mb: &MultiBody,
    draws: usize,
    rng_seed: u64,
    seed_of: &dyn Fn(&mut SplitMix64, &[f64]) -> Vec<f64>,
) -> Rates {
    let (lower, upper) = limits(mb);
    let mut rng = SplitMix64::new(rng_seed);
    let settings = DlsSettings::DEFAULT;
    let mut rates = Rates { converged: 0, draws, worst_pose_error: 0.0, iterations: Vec::new() };
    for _ in 0..draws {
        let q = draw(&mut rng, &lower, &upper);
        let pose = algo::forward_kinematics(mb, &q);
        let seed = seed_of(&mut rng, &q);
        let s = solve_numeric(mb, &pose, &seed, &settings);
        assert!(s.q.iter().all(|x| x.is_finite()), "{:?}", s.q);
        for i in 0..q.len() {
            assert!(lower[i] <= s.q[i] && s.q[i] <= upper[i], "joint {i} = {} outside the limits", s.q[i]);
        }
        assert!(s.iterations <= settings.max_iterations);
        if s.converged {
            assert!(s.residual <= 1e-10, "{}", s.residual);
            let e = pose_error(mb, &s.q, &pose);
            assert!(e <= 1e-9, "converged with a pose error of {e:e}");
            rates.worst_pose_error = rates.worst_pose_error.max(e);
            rates.converged += 1;
            rates.iterations.push(s.iterations);
        }
    }
    rates.iterations.sort_unstable();
    rates
}

/// Seeds within ±0.5 rad of q, clamped into the limits.
fn near(mb: &MultiBody) -> impl Fn(&mut SplitMix64, &[f64]) -> Vec<f64> {
    let (lower, upper) = limits(mb);
    move |rng, q| (0..q.len()).map(|i| (q[i] + rng.uniform(-0.5, 0.5)).clamp(lower[i], upper[i])).collect()
}

fn report(robot: &str, what: &str, r: &Rates) -> f64 {
    let rate = r.converged as f64 / r.draws as f64;
    let median = r.iterations.get(r.iterations.len() / 2).copied().unwrap_or(0);
    let worst = r.iterations.last().copied().unwrap_or(0);
    println!(
        "{robot}, {what}: {}/{} converged ({:.1} %), iterations median {median}, worst {worst}, worst pose error {:.1e}",
        r.converged,
        r.draws,
        100.0 * rate,
        r.worst_pose_error
    );
    rate
}

#[test]
fn panda_converges_from_seeds_within_half_a_radian() {
    let mb = panda();
    let rate = report("panda", "seeds within 0.5 rad", &round_trips(&mb, 1000, 1, &near(&mb)));
    assert!(rate >= 0.995, "{rate}");
}

#[test]
fn panda_from_random_seeds() {
    let mb = panda();
    let (lower, upper) = limits(&mb);
    let random = move |rng: &mut SplitMix64, _: &[f64]| draw(rng, &lower, &upper);
    // Reported, not a target: from anywhere in the limits the Panda often
    // ends pressed against a limit in a local minimum (49.6 % converge).
    let rate = report("panda", "random seeds", &round_trips(&mb, 1000, 2, &random));
    assert!(rate >= 0.4, "{rate}");
}

#[test]
fn ur10_converges_from_seeds_within_half_a_radian() {
    let mb = Config::new(Robot::ur10()).multibody().unwrap();
    let rate = report("ur10", "seeds within 0.5 rad", &round_trips(&mb, 1000, 3, &near(&mb)));
    assert!(rate >= 0.995, "{rate}");
    let (lower, upper) = limits(&mb);
    let random = move |rng: &mut SplitMix64, _: &[f64]| draw(rng, &lower, &upper);
    let rate = report("ur10", "random seeds", &round_trips(&mb, 1000, 4, &random));
    assert!(rate >= 0.8, "{rate}");
}

#[test]
fn non_finite_poses_give_no_answer_and_a_non_finite_residual() {
    let mb = panda();
    let (lower, upper) = limits(&mb);
    let seed = vec![0.1, -0.3, 0.2, -1.5, 0.0, 1.2, 0.4];
    let good = algo::forward_kinematics(&mb, &[0.2, -0.2, 0.1, -1.6, 0.1, 1.3, 0.5]);
    for (i, j, value) in [(0, 3, f64::NAN), (2, 3, f64::INFINITY), (1, 1, f64::NAN), (0, 2, f64::NEG_INFINITY)] {
        let mut pose = good;
        pose[i][j] = value;
        let s = solve_numeric(&mb, &pose, &seed, &DlsSettings::DEFAULT);
        assert!(!s.converged && !s.residual.is_finite(), "pose[{i}][{j}] = {value}: {s:?}");
        assert_eq!((s.q.clone(), s.iterations), (seed.clone(), 0), "the seed comes back");
    }
    // A non-finite seed entry starts at 0, clamped (joint 4's limits are [−3.07, −0.07]).
    let mut bad_seed = seed.clone();
    bad_seed[0] = f64::NAN;
    bad_seed[3] = f64::INFINITY;
    let s = solve_numeric(&mb, &good, &bad_seed, &DlsSettings::DEFAULT);
    assert!(s.q.iter().enumerate().all(|(i, x)| x.is_finite() && lower[i] <= *x && *x <= upper[i]), "{s:?}");
    assert!(s.converged, "{s:?}");
}

#[test]
fn an_unreachable_pose_reports_its_residual_within_the_limits() {
    let mb = panda();
    let (lower, upper) = limits(&mb);
    let mut pose = algo::forward_kinematics(&mb, &[0.0, 0.0, 0.0, -1.5, 0.0, 1.5, 0.0]);
    pose[0][3] = 3.0; // the Panda reaches about 0.86 m from its shoulder
    let s = solve_numeric(&mb, &pose, &[0.0, 0.0, 0.0, -1.5, 0.0, 1.5, 0.0], &DlsSettings::DEFAULT);
    assert!(!s.converged && s.residual > 1.5 && s.residual.is_finite(), "{s:?}");
    assert!(s.q.iter().enumerate().all(|(i, x)| lower[i] <= *x && *x <= upper[i]), "{s:?}");
    assert!(pose_error(&mb, &s.q, &pose) > 1.0);
}

/// The kernel over `f32`, as a generated `f32` module includes it.
#[allow(dead_code)]
mod k32 {
    pub type Real = f32;
    fn sqrt(x: Real) -> Real {
        if x.is_nan() {
            x
        } else {
            x.max(0.0).sqrt()
        }
    }
    include!("../src/ik/kernel_body.rs");
}

#[test]
fn the_f32_kernel_converges_on_the_panda_to_its_tolerance() {
    let mb = panda();
    let (lower, upper) = limits(&mb);
    let (lo32, hi32): (Vec<f32>, Vec<f32>) = lower.iter().zip(&upper).map(|(l, u)| (*l as f32, *u as f32)).unzip();
    // Forward kinematics and the Jacobian in f64, rounded to f32.
    let fk = |q: &[f32], t: &mut [[f32; 4]; 4]| {
        let q64: Vec<f64> = q.iter().map(|x| *x as f64).collect();
        *t = algo::forward_kinematics(&mb, &q64).map(|row| row.map(|x| x as f32));
    };
    let jac = |q: &[f32], out: &mut [f32]| {
        let q64: Vec<f64> = q.iter().map(|x| *x as f64).collect();
        for (o, x) in out.iter_mut().zip(algo::jacobian(&mb, &q64).iter().flatten()) {
            *o = *x as f32;
        }
    };
    let mut rng = SplitMix64::new(6);
    let (mut converged, mut worst) = (0, 0.0f64);
    let draws = 300;
    for _ in 0..draws {
        let q = draw(&mut rng, &lower, &upper);
        let pose = algo::forward_kinematics(&mb, &q);
        let pose32 = pose.map(|row| row.map(|x| x as f32));
        let mut q32: Vec<f32> =
            (0..7).map(|i| (q[i] + rng.uniform(-0.5, 0.5)).clamp(lower[i], upper[i]) as f32).collect();
        let mut work = [0.0f32; 42];
        let settings = k32::DlsSettings::DEFAULT;
        let revolute = [true; 7];
        let r = k32::damped_least_squares(&fk, &jac, &pose32, &mut q32, &lo32, &hi32, &revolute, &mut work, &settings);
        assert_eq!(settings.tolerance, 1e-5);
        if r.converged {
            converged += 1;
            let q64: Vec<f64> = q32.iter().map(|x| *x as f64).collect();
            worst = worst.max(pose_error(&mb, &q64, &pose));
        }
    }
    println!("panda, f32 kernel: {converged}/{draws} converged to 1e-5, worst pose error {worst:.1e} (f64 FK)");
    assert!(converged as f64 >= 0.99 * draws as f64, "{converged}");
    assert!(worst <= 1e-4, "{worst}");
}

/// `kernel_body.rs` compiles `no_std` for a Cortex-M4F (`thumbv7em-none-eabihf`)
/// in `f64` and `f32`, without warnings, and the object calls nothing but
/// compiler built-ins (`__aeabi_*`): no libm, and no panic at all.
#[test]
fn the_kernel_compiles_no_std_without_a_panic_path() {
    let rustc = std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let sysroot = std::process::Command::new(&rustc).args(["--print", "sysroot"]).output().unwrap();
    let target = "thumbv7em-none-eabihf";
    let installed = PathBuf::from(String::from_utf8_lossy(&sysroot.stdout).trim()).join("lib/rustlib").join(target);
    if !installed.exists() {
        eprintln!("skipped: `rustup target add {target}` to run this check");
        return;
    }
    let body = repo("codegen/src/ik/kernel_body.rs");
    let mut source = String::from("#![no_std]\n");
    for t in ["f64", "f32"] {
        source += &format!(
            r#"
            pub mod k{t} {{
                pub type Real = {t};
                fn sqrt(x: Real) -> Real {{
                    if !(x > 0.0) {{ return if x != x {{ x }} else {{ 0.0 }}; }}
                    let mut y = if x > 1.0 {{ x }} else {{ 1.0 }};
                    for _ in 0..80 {{ y = 0.5 * (y + x / y); }}
                    y
                }}
                include!({body:?});
            }}
            #[no_mangle]
            pub fn dls_{t}(fk: &dyn Fn(&[{t}], &mut [[{t}; 4]; 4]), j: &dyn Fn(&[{t}], &mut [{t}]), pose: &[[{t}; 4]; 4],
                q: &mut [{t}; 7], lo: &[{t}; 7], hi: &[{t}; 7], rev: &[bool; 7], work: &mut [{t}; 42]) -> k{t}::DlsResult {{
                k{t}::damped_least_squares(fk, j, pose, q, lo, hi, rev, work, &k{t}::DlsSettings::DEFAULT)
            }}
            #[no_mangle]
            pub fn statuses_{t}(q: &mut [{t}; 48], reach: &[{t}; 8], lo: &[{t}; 6], hi: &[{t}; 6], rev: &[bool; 6], s: &mut [u8; 8]) {{
                k{t}::statuses(q, 6, reach, lo, hi, rev, k{t}::IK_DUPLICATE_TOLERANCE, s)
            }}
            #[no_mangle]
            pub fn nearest_{t}(q: &[{t}; 48], s: &[u8; 8], seed: &[{t}; 6], lo: &[{t}; 6], hi: &[{t}; 6], rev: &[bool; 6],
                out: &mut [{t}; 6]) -> bool {{
                k{t}::nearest(q, 6, s, seed, lo, hi, rev, out)
            }}
            "#
        );
    }
    let dir = std::env::temp_dir().join(format!("kanegen-ik-no-std-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(dir.join("lib.rs"), source).unwrap();
    let out = std::process::Command::new(&rustc)
        .args(["--edition", "2021", "-O", "--target", target, "--crate-type", "lib", "--emit=obj", "-D", "warnings"])
        .args(["-o", "kernel.o", "lib.rs"])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let nm = ["llvm-nm", "nm"]
        .iter()
        .find_map(|nm| std::process::Command::new(nm).args(["-u", "kernel.o"]).current_dir(&dir).output().ok());
    std::fs::remove_dir_all(&dir).unwrap();
    let Some(nm) = nm.filter(|o| o.status.success()) else {
        eprintln!("skipped the symbol check: no nm");
        return;
    };
    let undefined = String::from_utf8_lossy(&nm.stdout).to_string();
    let calls: Vec<&str> = undefined.split_whitespace().filter(|w| *w != "U" && !w.starts_with("__aeabi_")).collect();
    assert!(calls.is_empty(), "the no_std kernel calls {calls:?}");
    assert!(undefined.contains("__aeabi_dmul"), "the f64 code was not compiled: {undefined}");
}

#[test]
fn finish_and_nearest_of_over_the_ur10() {
    let mb = Config::new(Robot::ur10()).multibody().unwrap();
    let tau = std::f64::consts::TAU;
    let q = [0.3, -1.2, 2.0, -0.4, 1.1, 3.0];
    let mut twin = q;
    twin[0] -= tau; // the same solution one turn away: a duplicate
    let mut beyond = q;
    beyond[5] = 3.0 + 2.0 * tau; // two turns down into ±2π (3 + 2π is beyond): slot 0 again
    let mut raw: Vec<f64> = [q, twin, [0.0; 6], beyond, q, q, q, q].concat();
    raw.extend([1.0, 1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0]);
    let (slots, status) = finish(&mb, &raw);
    assert_eq!(status, [IK_VALID, IK_DUPLICATE, IK_UNREACHABLE, IK_DUPLICATE, 1, 1, 1, 1]);
    assert!((slots[3][5] - 3.0).abs() < 1e-14, "{:?}", slots[3]);
    assert_eq!(slots.len(), 8);
    // Near a seed of joint 1 at −6: the twin −5.98 rather than 0.3.
    let mut seed = q.to_vec();
    seed[0] = -6.0;
    let best = nearest_of(&mb, &slots, &status, &seed).unwrap();
    assert!((best[0] - (0.3 - tau)).abs() < 1e-14 && best[1..] == q[1..], "{best:?}");
    assert_eq!(nearest_of(&mb, &slots, &[IK_OUTSIDE_LIMITS; 8], &seed), None);
    // A slot of the wrong length counts as invalid.
    assert_eq!(nearest_of(&mb, &[vec![0.0; 5]], &[IK_VALID], &seed), None);
    // The gantry's three prismatic joints are never shifted; its revolute one is.
    let gantry = Config::from_file(repo("robots/gantry.toml")).multibody().unwrap();
    assert_eq!(revolute(&gantry), [false, false, false, true]);
}
