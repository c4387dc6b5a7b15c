//! Round trips of the closed-form inverse kinematics (`ik::closed_form`) on
//! the UR10 (TOML and URDF), the Unitree Z1 and the Kinova j2s6s200, over
//! `f64`: FK(IK(FK(q))) against FK(q), q among the reached slots, and
//! poses drawn on purpose at singularities. Seeded; the number of draws is
//! 2·10⁴ per arm in release builds, 10³ in debug builds, and `IK_DRAWS`
//! sets it (`IK_DRAWS=100000 cargo test --release -p kanegen-codegen --test
//! ik_round_trip -- --nocapture` is the 10⁵ run, about 25 s); `--nocapture`
//! prints the worst and median errors.

use crate::common::reference_values::nan_max;
use kanegen_codegen::algo::{forward_kinematics, jacobian};
use kanegen_codegen::ik::{classify, closed_form, subproblems, Geometry, Solver, SLOTS};
use kanegen_codegen::rng::SplitMix64;
use kanegen_codegen::{Config, MultiBody};
use std::f64::consts::PI;

/// FK(IK(FK(q))) against FK(q), every entry (m; rotation entries).
const POSE_TOLERANCE: f64 = 1e-12;
/// q against the nearest reached slot, modulo 2π (rad).
const Q_TOLERANCE: f64 = 1e-9;
/// "Away from singularities": σ_min/σ_max of J (position rows over the
/// reach) and |sin| of the elbow and wrist angles at least this.
const AWAY: f64 = 1e-3;
/// At a singularity: every reached slot reproduces the pose to this.
const SINGULAR_POSE_TOLERANCE: f64 = 1e-9;
/// The Kinova file as written rounds π/2 to `1.57079632679` (4.9e-12 rad
/// off) and π to `3.14159265359` (2.1e-13). Loaded as written
/// (`exact_angles`; by default the loader snaps them), the solver solves
/// the exact arm those stand for (the classification snaps them), so forward kinematics
/// of the file as written misses by that rounding times the lengths, ~1e-11,
/// and q by that over the conditioning (≥ 1e-3 here).
const ROUNDED_FILE_POSE_TOLERANCE: f64 = 1e-10;
/// q of the Kinova file as written, for the same reason (rad).
const ROUNDED_FILE_Q_TOLERANCE: f64 = 1e-7;

fn robot(file: &str) -> String {
    format!("{}/../robots/{file}", env!("CARGO_MANIFEST_DIR"))
}

/// The arms, and the pose and q tolerances of each round trip.
fn arms() -> Vec<(&'static str, MultiBody, [f64; 2])> {
    let load = |file: &str, tip: &str| Config::from_file(robot(file)).tip(tip);
    let kinova = std::fs::read_to_string(robot("j2s6s200.urdf")).unwrap();
    let exact = kinova.replace("1.57079632679", "1.5707963267948966").replace("3.14159265359", "3.141592653589793");
    static CALLS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let call = CALLS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let file = std::env::temp_dir().join(format!("kanegen-ik-exact-{}-{call}.urdf", std::process::id()));
    std::fs::write(&file, exact).unwrap();
    let kinova_exact = Config::from_file(&file).tip("j2s6s200_end_effector").multibody().unwrap();
    std::fs::remove_file(&file).ok();
    vec![
        ("ur10.toml", Config::from_file(robot("ur10.toml")).multibody().unwrap(), [POSE_TOLERANCE, Q_TOLERANCE]),
        ("ur10.urdf", load("ur10.urdf", "tool0").multibody().unwrap(), [POSE_TOLERANCE, Q_TOLERANCE]),
        (
            "z1.urdf",
            load("z1.urdf", "gripperTip").lock("jointGripper", 0.0).multibody().unwrap(),
            [POSE_TOLERANCE, Q_TOLERANCE],
        ),
        ("j2s6s200.urdf, exact angles", kinova_exact, [POSE_TOLERANCE, Q_TOLERANCE]),
        (
            "j2s6s200.urdf as written",
            load("j2s6s200.urdf", "j2s6s200_end_effector").exact_angles(true).multibody().unwrap(),
            [ROUNDED_FILE_POSE_TOLERANCE, ROUNDED_FILE_Q_TOLERANCE],
        ),
    ]
}

fn draws() -> usize {
    let default = if cfg!(debug_assertions) { 1_000 } else { 20_000 };
    std::env::var("IK_DRAWS").ok().and_then(|s| s.parse().ok()).unwrap_or(default)
}

fn flat(m: [[f64; 4]; 4]) -> Vec<f64> {
    m.iter().flatten().copied().collect()
}

fn pose_error(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, nan_max)
}

fn angle_distance(a: f64, b: f64) -> f64 {
    ((a - b + PI).rem_euclid(2.0 * PI) - PI).abs()
}

fn q_distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| angle_distance(*x, *y)).fold(0.0, nan_max)
}

/// Each joint's range to draw from: its limits, or ±π where they are wider
/// than a turn (or absent).
fn ranges(mb: &MultiBody) -> Vec<[f64; 2]> {
    mb.bodies
        .iter()
        .map(|b| match b.limits.position {
            Some([lo, hi]) if hi - lo < 2.0 * PI => [lo, hi],
            _ => [-PI, PI],
        })
        .collect()
}

/// The eigenvalues of a symmetric matrix, by cyclic Jacobi rotations.
fn eigenvalues(mut a: Vec<Vec<f64>>) -> Vec<f64> {
    let n = a.len();
    for _ in 0..30 {
        let off: f64 = (0..n)
            .flat_map(|i| (0..n).filter(move |j| *j != i).map(move |j| (i, j)))
            .map(|(i, j)| a[i][j].powi(2))
            .sum();
        if off < 1e-30 {
            break;
        }
        for p in 0..n {
            for q in p + 1..n {
                if a[p][q] == 0.0 {
                    continue;
                }
                let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
                let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
                let t = if theta == 0.0 { 1.0 } else { t };
                let (c, s) = (1.0 / (t * t + 1.0).sqrt(), t / (t * t + 1.0).sqrt());
                for k in 0..n {
                    let (akp, akq) = (a[k][p], a[k][q]);
                    a[k][p] = c * akp - s * akq;
                    a[k][q] = s * akp + c * akq;
                }
                for k in 0..n {
                    let (apk, aqk) = (a[p][k], a[q][k]);
                    a[p][k] = c * apk - s * aqk;
                    a[q][k] = s * apk + c * aqk;
                }
            }
        }
    }
    (0..n).map(|i| a[i][i]).collect()
}

/// σ_min/σ_max of the Jacobian with its position rows divided by the reach.
fn conditioning(mb: &MultiBody, g: &Geometry, q: &[f64]) -> f64 {
    let mut j = jacobian(mb, q);
    for row in j.iter_mut().take(3) {
        row.iter_mut().for_each(|x| *x /= g.reach);
    }
    let n = q.len();
    let jtj: Vec<Vec<f64>> =
        (0..n).map(|a| (0..n).map(|b| (0..6).map(|r| j[r][a] * j[r][b]).sum()).collect()).collect();
    let ev = eigenvalues(jtj);
    let (lo, hi) = ev.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), x| (lo.min(*x), hi.max(*x)));
    (lo.max(0.0) / hi).sqrt()
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

#[test]
fn every_reached_slot_reproduces_the_pose_and_q_is_among_them() {
    let n = draws();
    for (name, mb, [tolerance, q_tolerance]) in arms() {
        let c = classify(&mb);
        let g = c.geometry().unwrap_or_else(|| panic!("{name}: {}", c.summary()));
        let range = ranges(&mb);
        let mut rng = SplitMix64::new(20);
        let (mut rejected, mut pose_errors, mut q_errors, mut reached) = (0usize, vec![], vec![], 0usize);
        let start = std::time::Instant::now();
        while pose_errors.len() < n {
            let q: Vec<f64> = range.iter().map(|[lo, hi]| rng.uniform(*lo, *hi)).collect();
            let sines = g.singularity_sines(&q).unwrap();
            if sines.iter().any(|s| *s < AWAY) || conditioning(&mb, g, &q) < AWAY {
                rejected += 1;
                continue;
            }
            let pose = flat(forward_kinematics(&mb, &q));
            let out = closed_form(g, &pose);
            let (mut worst, mut nearest) = (0.0f64, f64::INFINITY);
            for k in (0..SLOTS).filter(|k| out[6 * SLOTS + k] == 1.0) {
                reached += 1;
                let qk = &out[6 * k..6 * k + 6];
                let err = pose_error(&flat(forward_kinematics(&mb, qk)), &pose);
                assert!(err <= tolerance, "{name}: q = {q:?}, slot {k}: pose error {err:e}");
                worst = worst.max(err);
                nearest = nearest.min(q_distance(qk, &q));
            }
            assert!(nearest <= q_tolerance, "{name}: q = {q:?} is {nearest:e} from every reached slot");
            pose_errors.push(worst);
            q_errors.push(nearest);
        }
        eprintln!(
            "{name}: {} draws ({rejected} rejected near singularities), {:.2} reached slots a pose, \
             pose error worst {:.2e} median {:.2e}, q error worst {:.2e} median {:.2e}, {:.2} s",
            pose_errors.len(),
            reached as f64 / n as f64,
            pose_errors.iter().fold(0.0f64, |a, b| a.max(*b)),
            median(pose_errors.clone()),
            q_errors.iter().fold(0.0f64, |a, b| a.max(*b)),
            median(q_errors.clone()),
            start.elapsed().as_secs_f64()
        );
    }
}

/// q with the elbow straight (or folded): joint 3 turns link 3–4 onto the
/// direction of link 2–3, in the plane of the parallel axes.
fn straighten_elbow(g: &Geometry, q: &mut [f64], folded: bool) {
    use kanegen_codegen::ik::geometry::{perpendicular, scale};
    let (h2, h3) = (g.h(2), g.h(3));
    let a = perpendicular(g.link(3), h2);
    let b = perpendicular(g.link(4), h2);
    let target = if folded { scale(a, -1.0) } else { a };
    let theta3 = subproblems::sp1(h3, &kanegen_codegen::math::Vec3(b), &kanegen_codegen::math::Vec3(target));
    q[2] = theta3 - g.offsets[2];
}

/// q with the wrist singular (`rot(h_5, θ_5) h_6` on the triple's first
/// axis) plus `delta`.
fn singular_wrist(g: &Geometry, q: &mut [f64], delta: f64) {
    let first = if g.solver == Some(Solver::ThreeParallel) { g.h(2) } else { g.h(4) };
    let v = kanegen_codegen::math::Vec3;
    let pair = subproblems::sp4(&v(first), g.h(5), &v(g.h(6)), &1.0);
    q[4] = pair.pair.theta[0] - g.offsets[4] + delta;
}

/// q with the point joint 1 positions on the boundary of its reach (for
/// the UR family, at the distance of the shoulder offset from axis 1; on
/// axis 1 for an arm without one): joint 2 turns the planar arm onto h₁.
fn singular_shoulder(g: &Geometry, q: &mut [f64]) {
    use kanegen_codegen::ik::geometry::{add, mat_vec, perpendicular, rotation};
    let theta = |q: &[f64], i: usize| q[i - 1] + g.offsets[i - 1];
    let (h2, h3) = (g.h(2), g.h(3));
    let mut arm = add(g.link(3), mat_vec(&rotation(h3, theta(q, 3)), g.link(4)));
    if g.solver == Some(Solver::ThreeParallel) {
        let r34 = kanegen_codegen::ik::geometry::mat_mul(&rotation(h3, theta(q, 3)), &rotation(g.h(4), theta(q, 4)));
        arm = add(arm, mat_vec(&r34, g.link(5)));
    }
    let v = kanegen_codegen::math::Vec3;
    let theta2 = subproblems::sp1(h2, &v(perpendicular(arm, h2)), &v(g.h(1)));
    q[1] = theta2 - g.offsets[1];
}

#[test]
fn at_singularities_every_slot_is_finite_and_reproduces_the_pose_or_is_unreached() {
    for (name, mb, [tolerance, _]) in arms() {
        let g = classify(&mb).geometry().cloned().unwrap();
        let mut rng = SplitMix64::new(21);
        // (case, which bits of the slot two coinciding slots differ in): how often.
        let mut coincident = std::collections::BTreeMap::<(&str, usize), usize>::new();
        let mut worst = 0.0f64;
        for case in 0..6000 {
            let mut q = rng.vec(6, PI);
            let what = match case % 6 {
                0 => {
                    singular_wrist(&g, &mut q, 0.0);
                    "wrist singular"
                }
                1 => {
                    singular_wrist(&g, &mut q, 1e-9);
                    "wrist 1e-9 from singular"
                }
                2 => {
                    straighten_elbow(&g, &mut q, false);
                    "elbow straight"
                }
                3 => {
                    straighten_elbow(&g, &mut q, true);
                    "elbow folded"
                }
                4 => {
                    singular_shoulder(&g, &mut q);
                    "shoulder singular"
                }
                _ => {
                    singular_shoulder(&g, &mut q);
                    straighten_elbow(&g, &mut q, false);
                    singular_wrist(&g, &mut q, 0.0);
                    "all three"
                }
            };
            let pose = flat(forward_kinematics(&mb, &q));
            let out = closed_form(&g, &pose);
            assert!(out.iter().all(|x| x.is_finite()), "{name}, {what}: q = {q:?}: {out:?}");
            for k in (0..SLOTS).filter(|k| out[6 * SLOTS + k] == 1.0) {
                let qk = &out[6 * k..6 * k + 6];
                let err = pose_error(&flat(forward_kinematics(&mb, qk)), &pose);
                assert!(err <= SINGULAR_POSE_TOLERANCE.max(tolerance), "{name}, {what}: q = {q:?}, slot {k}: {err:e}");
                worst = worst.max(err);
                let twin = (0..k).find(|j| out[6 * SLOTS + j] == 1.0 && q_distance(&out[6 * j..6 * j + 6], qk) < 1e-6);
                if let Some(j) = twin {
                    *coincident.entry((what, j ^ k)).or_default() += 1;
                }
            }
        }
        eprintln!("{name}: singular poses, worst pose error {worst:.2e}; slots equal to a lower slot (to 1e-6), by (case, slot bits they differ in: 1 shoulder, 2 elbow, 4 wrist): {coincident:?}");
    }
}
