//! Unit tests of the kernel (`kernel_body.rs`) over `f64`, with hand-built
//! cases: the source's shape, angles shifted into limits, slot statuses,
//! the nearest slot, the pose error and the 6×6 solve.

use super::*;
use core::f64::consts::{PI as PI64, TAU as TAU64};

const BODY: &str = include_str!("kernel_body.rs");

#[test]
fn the_body_is_items_over_real_only() {
    let file = syn::parse_file(BODY).expect("kernel_body.rs parses");
    assert!(file.attrs.is_empty(), "inner attributes cannot be included");
    for item in &file.items {
        assert!(
            !matches!(item, syn::Item::Use(_) | syn::Item::Mod(_) | syn::Item::Macro(_)),
            "{}",
            quote::quote!(#item)
        );
    }
    let mut words = Vec::new();
    fn walk(tokens: proc_macro2::TokenStream, out: &mut Vec<String>) {
        for t in tokens {
            match t {
                proc_macro2::TokenTree::Ident(i) => out.push(i.to_string()),
                proc_macro2::TokenTree::Group(g) => walk(g.stream(), out),
                // Numbers (a suffix like `1.0f64`), not the strings of the docs.
                proc_macro2::TokenTree::Literal(l) if !l.to_string().starts_with('"') => out.push(l.to_string()),
                proc_macro2::TokenTree::Literal(_) => {}
                proc_macro2::TokenTree::Punct(_) => {}
            }
        }
    }
    walk(BODY.parse().unwrap(), &mut words);
    for word in &words {
        assert!(!word.contains("f64") && !word.contains("f32"), "`{word}` in kernel_body.rs: use Real");
        for banned in ["std", "alloc", "Vec", "Box", "unwrap", "expect", "panic", "unsafe", "sqrt_positive"] {
            assert_ne!(word, banned, "`{banned}` in kernel_body.rs");
        }
    }
    assert!(words.iter().filter(|w| *w == "Real").count() > 50);
}

#[test]
fn helpers_round_and_wrap() {
    assert_eq!((round(2.5), round(-2.5), round(0.49), round(-0.51)), (3.0, -3.0, 0.0, -1.0));
    assert_eq!((ceil(1.0), ceil(1.01), ceil(-0.5), ceil(1e-300)), (1.0, 2.0, 0.0, 1.0));
    assert_eq!((abs(-2.0), abs(3.0), abs(-0.0).to_bits()), (2.0, 3.0, 0));
    assert_eq!(wrap_to_pi(PI64), PI64);
    assert_eq!(wrap_to_pi(-PI64), -PI64);
    assert!((wrap_to_pi(7.0) - (7.0 - TAU64)).abs() < 1e-15);
    assert!((wrap_to_pi(-100.0) - (-100.0 + 16.0 * TAU64)).abs() < 1e-13);
    assert!(wrap_to_pi(f64::NAN).is_nan());
    assert_eq!(wrap_to_pi(f64::INFINITY), f64::INFINITY);
}

fn shifted(q: f64, lower: f64, upper: f64, revolute: bool) -> (f64, bool) {
    let mut x = [q];
    let inside = shift_into_limits(&mut x, &[lower], &[upper], &[revolute]);
    (x[0], inside)
}

#[test]
fn angles_shift_into_limits_by_the_turn_nearest_zero() {
    let ur = 2.0 * PI64;
    // Within ±2π: unchanged, even past π.
    assert_eq!(shifted(3.0, -ur, ur, true), (3.0, true));
    assert_eq!(shifted(-6.0, -ur, ur, true), (-6.0, true));
    let (x, inside) = shifted(7.0, -ur, ur, true);
    assert!(inside && (x - (7.0 - TAU64)).abs() < 1e-15, "{x}");
    // The Panda's joint 6, [−0.0175, 3.7525]: −2.6 fits one turn up.
    let (x, inside) = shifted(-2.6, -0.0175, 3.7525, true);
    assert!(inside && (x - (-2.6 + TAU64)).abs() < 1e-15, "{x}");
    // One turn down, not two, though two would land nearer zero.
    let (x, inside) = shifted(12.0, -10.0, 10.0, true);
    assert!(inside && (x - (12.0 - TAU64)).abs() < 1e-14, "{x}");
    // Three turns up into a narrow window.
    let (x, inside) = shifted(0.6 - 3.0 * TAU64, 0.5, 1.0, true);
    assert!(inside && (x - 0.6).abs() < 1e-14, "{x}");
    // No turn fits the Panda's joint 1 at 3.0 rad (3 − 2π < −2.8973): false, left in [−π, π].
    assert_eq!(shifted(3.0, -2.8973, 2.8973, true), (3.0, false));
    let (x, inside) = shifted(9.5, -2.8973, 2.8973, true);
    assert!(!inside && (x - (9.5 - 2.0 * TAU64)).abs() < 1e-14, "{x}");
    // Infinite and half-infinite limits.
    assert_eq!(shifted(100.0, f64::NEG_INFINITY, f64::INFINITY, true), (100.0, true));
    let (x, inside) = shifted(1.0, f64::NEG_INFINITY, -5.0, true);
    assert!(inside && (x - (1.0 - TAU64)).abs() < 1e-15, "{x}");
    // Prismatic joints are never shifted; outside their limits they are reported.
    assert_eq!(shifted(7.0, -1.0, 1.0, false), (7.0, false));
    assert_eq!(shifted(0.5, -1.0, 1.0, false), (0.5, true));
    // NaN is never inside; missing limits and flags: unlimited, prismatic.
    assert!(!shifted(f64::NAN, -1.0, 1.0, true).1);
    let mut q = [7.0, 8.0];
    assert!(shift_into_limits(&mut q, &[], &[], &[true]));
    assert_eq!(q, [7.0, 8.0]);
}

/// Two joints: joint 1 revolute within ±2π, joint 2 revolute within [−1, 1].
const LOWER: [f64; 2] = [-2.0 * PI64, -1.0];
const UPPER: [f64; 2] = [2.0 * PI64, 1.0];
const REVOLUTE: [bool; 2] = [true, true];

#[test]
fn statuses_mark_unreachable_outside_and_duplicate_slots() {
    let slots: [[f64; 2]; 8] = [
        [0.1, 0.2],
        [0.1 - TAU64, 0.2 + TAU64], // slot 0 modulo 2π: duplicate (after a shift of joint 2)
        [0.4, 0.5],                 // unreachable (reach 0), finite values kept
        [0.3, 2.0],                 // joint 2 fits no turn of [−1, 1]
        [f64::NAN, 0.1],            // NaN: unreachable, replaced by 0
        [0.3, 2.0],                 // equal to slot 3, but that is not valid: still outside
        [0.1, 0.2],                 // equal to slot 0 but unreachable: unreachable wins
        [0.1 + 1e-6, 0.2],          // 1e-6 from slot 0: a solution of its own
    ];
    let mut q: Vec<f64> = slots.iter().flatten().copied().collect();
    let reach = [1.0, 1.0, 0.0, 1.0, 1.0, 1.0, 0.0, 1.0];
    let mut status = [9u8; 8];
    statuses(&mut q, 2, &reach, &LOWER, &UPPER, &REVOLUTE, IK_DUPLICATE_TOLERANCE, &mut status);
    use super::{IK_DUPLICATE as D, IK_OUTSIDE_LIMITS as O, IK_UNREACHABLE as U, IK_VALID as V};
    assert_eq!(status, [V, D, U, O, U, O, U, V]);
    assert!(q.iter().all(|x| x.is_finite()));
    assert_eq!(&q[4..6], &[0.4, 0.5]);
    assert_eq!(&q[8..10], &[0.0, 0.1]);
    // The duplicate was shifted into the limits too: joint 2 down one turn.
    assert!((q[3] - 0.2).abs() < 1e-15 && (q[2] - (0.1 - TAU64)).abs() < 1e-15);
    // A wider tolerance merges slot 7 into slot 0.
    let mut q2: Vec<f64> = slots.iter().flatten().copied().collect();
    statuses(&mut q2, 2, &reach, &LOWER, &UPPER, &REVOLUTE, 1e-5, &mut status);
    assert_eq!(status[7], D);
}

/// `statuses_of` (arrays, what generated modules call) gives the values and
/// statuses of `statuses` (slices), bit for bit, on 20,000 random slot sets
/// built to hit every branch: values within, below and above the limits by
/// whole turns, NaN and ±∞, infinite limits, prismatic joints, and pairs of
/// slots equal or a turn apart up to a few tolerances, with differences near
/// ±π and ±2π.
#[test]
fn statuses_of_arrays_equal_statuses_of_slices() {
    const N: usize = 3;
    let mut rng = crate::rng::SplitMix64::new(11);
    let limit_sets: [([f64; N], [f64; N], [bool; N]); 3] = [
        ([-TAU64, -TAU64, -1.0], [TAU64, TAU64, 1.0], [true, true, false]),
        ([-1.0, f64::NEG_INFINITY, 0.0], [2.5, f64::INFINITY, 7.0], [true, true, true]),
        ([-PI64, -0.5, f64::NEG_INFINITY], [PI64, 0.5, f64::INFINITY], [true, false, false]),
    ];
    let (mut slots_apart, mut duplicates) = (0, 0);
    for case in 0..20_000 {
        let (lower, upper, revolute) = &limit_sets[case % 3];
        let tolerance = [IK_DUPLICATE_TOLERANCE, 1e-3, 0.5][case % 5 % 3];
        let mut q = [[0.0; N]; IK_SLOTS];
        for k in 0..IK_SLOTS {
            // Often an earlier slot, each value a whole number of turns and up
            // to a few tolerances off (or exactly equal).
            let like = (k > 0 && rng.next_u64() % 2 == 0).then(|| (rng.next_u64() % k as u64) as usize);
            for i in 0..N {
                q[k][i] = match (like, rng.next_u64() % 10) {
                    (Some(j), r) => {
                        let turns = [0.0, 0.0, 1.0, -1.0, 2.0][(rng.next_u64() % 5) as usize];
                        let off = if r < 5 { 0.0 } else { rng.uniform(-2.0, 2.0) * tolerance };
                        q[j][i] + turns * TAU64 + off
                    }
                    (None, 0..=3) => rng.uniform(-PI64, PI64),
                    (None, 4..=5) => rng.uniform(-4.0, 4.0) * TAU64 + rng.uniform(-PI64, PI64),
                    (None, 6..=7) => [PI64, -PI64, TAU64, -TAU64, 3.0 * PI64][(rng.next_u64() % 5) as usize],
                    (None, 8) => [f64::NAN, f64::INFINITY, f64::NEG_INFINITY][(rng.next_u64() % 3) as usize],
                    (None, _) => rng.uniform(-1e-7, 1e-7),
                };
            }
        }
        let reach: [f64; IK_SLOTS] =
            std::array::from_fn(|_| [1.0, 1.0, 1.0, 0.0, f64::NAN][(rng.next_u64() % 5) as usize]);
        let mut flat: Vec<f64> = q.iter().flatten().copied().collect();
        let mut expected = [9u8; IK_SLOTS];
        statuses(&mut flat, N, &reach, lower, upper, revolute, tolerance, &mut expected);
        let codes = statuses_of(&mut q, &reach, lower, upper, revolute, tolerance);
        assert_eq!(codes, expected, "case {case}");
        let bits: Vec<u64> = q.iter().flatten().map(|x| x.to_bits()).collect();
        assert_eq!(bits, flat.iter().map(|x| x.to_bits()).collect::<Vec<_>>(), "case {case}");
        slots_apart += codes.iter().filter(|c| **c == IK_VALID).count();
        duplicates += codes.iter().filter(|c| **c == IK_DUPLICATE).count();
    }
    // The cases reach both outcomes of the duplicate test often.
    assert!(slots_apart > 10_000 && duplicates > 1_000, "{slots_apart} valid, {duplicates} duplicates");
}

/// `nearest_of` (arrays) chooses the slot and the values `nearest`
/// (slices) does, bit for bit, on 20,000 random slot sets: statuses of
/// every kind, seeds within and beyond the limits, NaN seeds, turns apart.
#[test]
fn nearest_of_arrays_equals_nearest_of_slices() {
    const N: usize = 3;
    let mut rng = crate::rng::SplitMix64::new(23);
    let limit_sets: [([f64; N], [f64; N], [bool; N]); 3] = [
        ([-TAU64, -TAU64, -1.0], [TAU64, TAU64, 1.0], [true, true, false]),
        ([-1.0, f64::NEG_INFINITY, 0.0], [2.5, f64::INFINITY, 7.0], [true, true, true]),
        ([-PI64, -0.5, f64::NEG_INFINITY], [PI64, 0.5, f64::INFINITY], [true, false, false]),
    ];
    let (mut found, mut shifted) = (0, 0);
    for case in 0..20_000 {
        let (lower, upper, revolute) = &limit_sets[case % 3];
        let q: [[f64; N]; IK_SLOTS] = std::array::from_fn(|_| std::array::from_fn(|_| rng.uniform(-7.0, 7.0)));
        let status: [u8; IK_SLOTS] = std::array::from_fn(|_| (rng.next_u64() % 6).saturating_sub(2) as u8);
        let seed: [f64; N] = std::array::from_fn(|_| match rng.next_u64() % 8 {
            0 => f64::NAN,
            1 => rng.uniform(-30.0, 30.0),
            _ => rng.uniform(-7.0, 7.0),
        });
        let flat: Vec<f64> = q.iter().flatten().copied().collect();
        let mut out = [0.0; N];
        let expected = nearest(&flat, N, &status, &seed, lower, upper, revolute, &mut out);
        let (got, ok) = nearest_of(&q, &status, &seed, lower, upper, revolute);
        assert_eq!(ok, expected, "case {case}");
        assert_eq!(got.map(f64::to_bits), out.map(f64::to_bits), "case {case}");
        found += usize::from(ok);
        shifted += usize::from(ok && !q.iter().any(|slot| slot.map(f64::to_bits) == got.map(f64::to_bits)));
    }
    // Both outcomes, and answers that are a shifted slot rather than one as given.
    assert!(found > 15_000 && found < 20_000 && shifted > 1_000, "{found} found, {shifted} shifted");
}

/// `near_seed` with its common case taken first gives what the search over
/// the turns alone (`nearest_turn`, the function as it was) gives, bit for
/// bit, on 200,000 random angles, seeds and limits: within and beyond a
/// turn, huge, ±∞ limits.
#[test]
fn near_seed_common_case_equals_the_search() {
    let search = |x: f64, seed: f64, lower: f64, upper: f64, revolute: bool| {
        if !revolute || !seed.is_finite() {
            return x;
        }
        nearest_turn(x, clamp(seed, lower, upper), lower, upper)
    };
    let mut rng = crate::rng::SplitMix64::new(17);
    let mut fast = 0;
    for case in 0..200_000 {
        let scale = [1.0, 4.0, 20.0, 1e4, 1e9][case % 5];
        let x = rng.uniform(-scale, scale);
        let seed = match case % 7 {
            0 => x + rng.uniform(-3.2, 3.2),
            1 => x + [3.0, -3.0, PI64, -PI64][(rng.next_u64() % 4) as usize],
            2 => f64::NAN,
            _ => rng.uniform(-scale, scale),
        };
        let (lower, upper) = match case % 3 {
            0 => (-TAU64, TAU64),
            1 => (f64::NEG_INFINITY, f64::INFINITY),
            _ => {
                let a = rng.uniform(-10.0, 10.0);
                (a, a + rng.uniform(0.0, 8.0))
            }
        };
        let revolute = case % 11 != 0;
        let want = search(x, seed, lower, upper, revolute);
        let got = near_seed(x, seed, lower, upper, revolute);
        assert_eq!(got.to_bits(), want.to_bits(), "case {case}: x {x}, seed {seed}, [{lower}, {upper}]");
        fast += usize::from(got == x && seed.is_finite() && revolute && (x - clamp(seed, lower, upper)).abs() <= 3.0);
    }
    assert!(fast > 20_000, "the common case was taken {fast} times");
}

#[test]
fn statuses_of_prismatic_joints_and_short_inputs() {
    // One prismatic joint within [0, 7] m: 0.5 and 0.5 + 2π are different positions.
    let mut q = [0.5, 0.5 + TAU64, 0.5, 9.0, 0.0, 0.0, 0.0, 0.0];
    let mut status = [9u8; 8];
    statuses(&mut q, 1, &[1.0; 8], &[0.0], &[7.0], &[false], 1e-7, &mut status);
    assert_eq!(&status[..4], &[IK_VALID, IK_VALID, IK_DUPLICATE, IK_OUTSIDE_LIMITS]);
    assert_eq!(q[3], 9.0);
    // Three slots' worth of values and five reach flags: the rest are unreachable.
    let mut q = [0.1; 6];
    statuses(&mut q, 2, &[1.0, 0.0, 1.0, 1.0, 1.0], &LOWER, &UPPER, &REVOLUTE, 1e-7, &mut status);
    assert_eq!(status, [IK_VALID, IK_UNREACHABLE, IK_DUPLICATE, 1, 1, 1, 1, 1]);
    // A short status slice is written as far as it goes; n = 0 does not divide by zero.
    let mut short = [9u8; 3];
    statuses(&mut [], 0, &[1.0; 8], &[], &[], &[], 1e-7, &mut short);
    assert_eq!(short, [IK_VALID, IK_DUPLICATE, IK_DUPLICATE]);
}

#[test]
fn nearest_shifts_each_angle_toward_the_seed_within_the_limits() {
    // One joint within ±2π (the UR's): 3.0 has the twin 3 − 2π = −3.283.
    let q = [3.0, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    let status = [IK_VALID, IK_VALID, 1, 1, 1, 1, 1, 1];
    let (lo, hi) = ([-2.0 * PI64], [2.0 * PI64]);
    let mut out = [0.0];
    assert!(nearest(&q, 1, &status, &[-3.0], &lo, &hi, &[true], &mut out));
    assert!((out[0] - (3.0 - TAU64)).abs() < 1e-15, "{out:?}");
    assert!(nearest(&q, 1, &status, &[3.5], &lo, &hi, &[true], &mut out));
    assert_eq!(out, [3.0]);
    // Near 6.2, −1 + 2π = 5.283 beats 3.0.
    assert!(nearest(&q, 1, &status, &[6.2], &lo, &hi, &[true], &mut out));
    assert!((out[0] - (-1.0 + TAU64)).abs() < 1e-15, "{out:?}");
    // Within [−π, π] the twin of −3.1 (3.18) is outside: −3.1 stays, and 3.0 is nearer 3.1.
    let q = [-3.1, 2.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    assert!(nearest(&q, 1, &status, &[3.1], &[-PI64], &[PI64], &[true], &mut out));
    assert_eq!(out, [2.0]);
    assert!(nearest(&q, 1, &[IK_VALID, 1, 1, 1, 1, 1, 1, 1], &[3.1], &[-PI64], &[PI64], &[true], &mut out));
    assert_eq!(out, [-3.1]);
    // A seed far outside the limits: the representative nearest the limit.
    assert!(nearest(&[1.0; 8], 1, &status, &[100.0], &lo, &hi, &[true], &mut out));
    assert_eq!(out, [1.0]);
    // Prismatic: never shifted.
    assert!(nearest(&[3.0; 8], 1, &status, &[-3.0], &lo, &hi, &[false], &mut out));
    assert_eq!(out, [3.0]);
    // Duplicates, unreachable and outside slots are skipped; none valid: the seed, false.
    let none = [IK_DUPLICATE, IK_UNREACHABLE, IK_OUTSIDE_LIMITS, 1, 1, 1, 1, 1];
    assert!(!nearest(&[3.0; 8], 1, &none, &[0.25], &lo, &hi, &[true], &mut out));
    assert_eq!(out, [0.25]);
    // A NaN seed: the first valid slot, finite.
    assert!(nearest(&[-1.0, 3.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0], 1, &status, &[f64::NAN], &lo, &hi, &[true], &mut out));
    assert_eq!(out, [-1.0]);
}

#[test]
fn nearest_sums_over_joints() {
    // Two joints; slot 1 is nearer on joint 1 but farther in total.
    let q = [0.0, 0.0, 0.9, -1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    let status = [IK_VALID, IK_VALID, 1, 1, 1, 1, 1, 1];
    let mut out = [0.0; 2];
    assert!(nearest(&q, 2, &status, &[1.0, 0.1], &LOWER, &UPPER, &REVOLUTE, &mut out));
    assert_eq!(out, [0.0, 0.0]);
    assert!(nearest(&q, 2, &status, &[1.0, -0.6], &LOWER, &UPPER, &REVOLUTE, &mut out));
    assert_eq!(out, [0.9, -1.0]);
}

/// A pose: `Rot(axis, θ)` (unit axis) at the origin.
fn rotation(axis: [f64; 3], theta: f64) -> [[f64; 4]; 4] {
    let (s, c) = theta.sin_cos();
    let [x, y, z] = axis;
    let v = 1.0 - c;
    [
        [c + x * x * v, x * y * v - z * s, x * z * v + y * s, 0.0],
        [y * x * v + z * s, c + y * y * v, y * z * v - x * s, 0.0],
        [z * x * v - y * s, z * y * v + x * s, c + z * z * v, 0.0],
        [0.0, 0.0, 0.0, 1.0],
    ]
}

#[test]
fn pose_error_is_two_sin_half_theta_along_the_axis() {
    let identity = rotation([0.0, 0.0, 1.0], 0.0);
    let axis = [2.0 / 7.0, -3.0 / 7.0, 6.0 / 7.0];
    for theta in [1e-12, 1e-6, 0.3, 2.0, 2.2, 3.0, PI64 - 1e-9, PI64] {
        let (e, r2) = pose_error(&rotation(axis, theta), &identity, 2.0);
        let magnitude = 2.0 * (theta / 2.0).sin();
        for k in 0..3 {
            assert_eq!(e[k], 0.0);
            // The direction is ±axis at θ = π, else +axis; L = 2 m/rad scales it.
            let expected = 2.0 * magnitude * axis[k];
            let sign = if theta == PI64 { (e[3 + k] * expected).signum() } else { 1.0 };
            assert!((e[3 + k] - sign * expected).abs() <= 1e-12 * magnitude.max(1e-3), "θ {theta}: {e:?}");
        }
        assert!((r2.sqrt() - 2.0 * magnitude).abs() <= 1e-12 * magnitude.max(1e-3), "θ {theta}: {r2}");
    }
    // Position error, and a target rotation that is not orthonormal: never a zero residual.
    let mut target = identity;
    target[0][3] = 0.3;
    target[2][3] = -0.4;
    let (e, r2) = pose_error(&target, &identity, 1.0);
    assert_eq!((e, r2), ([0.3, 0.0, -0.4, 0.0, 0.0, 0.0], 0.25));
    target[1][1] = 1.1;
    assert!(pose_error(&target, &identity, 1.0).1 > 0.25);
}

#[test]
fn cholesky_solves_a_damped_normal_system() {
    let mut rng = crate::rng::SplitMix64::new(5);
    let j: Vec<[f64; 6]> = (0..7).map(|_| rng.vec6(1.0)).collect();
    let mut a = [[0.0; 6]; 6];
    for r in 0..6 {
        for c in 0..6 {
            a[r][c] = j.iter().map(|col| col[r] * col[c]).sum::<f64>() + if r == c { 1e-9 } else { 0.0 };
        }
    }
    let b = rng.vec6(1.0);
    let y = cholesky_solve(&a, &b).unwrap();
    for r in 0..6 {
        let ay: f64 = (0..6).map(|c| a[r][c] * y[c]).sum();
        assert!((ay - b[r]).abs() < 1e-12, "row {r}: {ay} vs {}", b[r]);
    }
    let mut singular = a;
    singular[5][5] = -1.0;
    assert!(cholesky_solve(&singular, &b).is_none());
    assert!(cholesky_solve(&[[f64::NAN; 6]; 6], &b).is_none());
}

#[test]
fn a_short_work_slice_takes_no_step() {
    let fk = |q: &[f64], t: &mut [[f64; 4]; 4]| {
        *t = rotation([0.0, 0.0, 1.0], 0.0);
        t[0][3] = q[0];
    };
    let jac = |_: &[f64], j: &mut [f64]| j.copy_from_slice(&[1.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    let mut pose = rotation([0.0, 0.0, 1.0], 0.0);
    pose[0][3] = 0.7;
    let (mut q, mut work) = ([0.0], [0.0; 5]);
    let r = damped_least_squares(&fk, &jac, &pose, &mut q, &[-1.0], &[1.0], &[false], &mut work, &DlsSettings::DEFAULT);
    assert!(!r.converged && (r.residual - 0.7).abs() < 1e-15 && r.iterations == 0 && q == [0.0], "{r:?}");
    // With room for J the one-joint slide converges; beyond its limit it stops at the limit.
    let mut work = [0.0; 6];
    let r = damped_least_squares(&fk, &jac, &pose, &mut q, &[-1.0], &[1.0], &[false], &mut work, &DlsSettings::DEFAULT);
    assert!(r.converged && (q[0] - 0.7).abs() <= 1e-10, "{r:?} {q:?}");
    pose[0][3] = 1.5;
    let r = damped_least_squares(&fk, &jac, &pose, &mut q, &[-1.0], &[1.0], &[false], &mut work, &DlsSettings::DEFAULT);
    assert!(!r.converged && q[0] == 1.0 && (r.residual - 0.5).abs() < 1e-12, "{r:?} {q:?}");
    assert!(r.iterations < 10, "stops once the joint is frozen at its limit: {r:?}");
}
