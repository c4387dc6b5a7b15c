// The loops of inverse kinematics, written once over a scalar `Real` (f64
// or f32) and a square root `sqrt(x) = √max(x, 0)` that the including scope
// defines. This file holds items only: kanegen-codegen includes it in
// `ik::kernel` (`Real = f64`, the reference), and the printer copies it into
// every generated module (`Real = T`, `no_std`). It uses nothing of std, no
// allocation, and indexes only within lengths it has checked, so it never
// panics; angles are in rad, positions in m.

/// Slot status: a solution within the joint limits (`IkStatus::Valid`).
pub const IK_VALID: u8 = 0;
/// Slot status: the pose is out of reach on this branch (`IkStatus::Unreachable`).
pub const IK_UNREACHABLE: u8 = 1;
/// Slot status: some joint fits its limits by no multiple of 2π (`IkStatus::OutsideLimits`).
pub const IK_OUTSIDE_LIMITS: u8 = 2;
/// Slot status: the same angles as an earlier valid slot (`IkStatus::Duplicate`).
pub const IK_DUPLICATE: u8 = 3;
/// The number of solution slots of the closed-form solvers.
pub const IK_SLOTS: usize = 8;
/// The tolerance of [`IK_DUPLICATE`] (rad or m): 1e-7 for `f64`, 1e-3 for
/// `f32`, a few times √ε, since rounding splits a double root (a straight
/// elbow) into two branches about √ε apart.
pub const IK_DUPLICATE_TOLERANCE: Real = if Real::EPSILON > 1e-10 { 1e-3 } else { 1e-7 };

/// π (rad), rounded to `Real` (`core::f64::consts` would name the type;
/// for `f32` the digits beyond its precision round away).
#[allow(clippy::approx_constant, clippy::excessive_precision)]
const PI: Real = 3.141592653589793;
/// 2π (rad), one turn, rounded to `Real` (exactly twice [`PI`]).
#[allow(clippy::approx_constant, clippy::excessive_precision)]
const TAU: Real = 6.283185307179586;

/// `|x|`, by clearing the sign bit (so no float `abs` of std is needed).
fn abs(x: Real) -> Real {
    Real::from_bits(x.to_bits() << 1 >> 1)
}

/// `x` rounded toward zero to a whole number, through `i64`: saturating
/// beyond ±2⁶³, 0 for NaN (Rust's `as` casts never panic).
fn trunc(x: Real) -> Real {
    (x as i64) as Real
}

/// `x` rounded to the nearest whole number, halves away from zero.
fn round(x: Real) -> Real {
    trunc(if x < 0.0 { x - 0.5 } else { x + 0.5 })
}

/// The smallest whole number ≥ `x`.
fn ceil(x: Real) -> Real {
    trunc(x) + if trunc(x) < x { 1.0 } else { 0.0 }
}

/// `x` clamped into `[lower, upper]` (unchanged if NaN).
fn clamp(x: Real, lower: Real, upper: Real) -> Real {
    if x < lower {
        lower
    } else if x > upper {
        upper
    } else {
        x
    }
}

/// An angle (rad) wrapped into `[−π, π]`: `x − 2π·round(x / 2π)`, and `x`
/// itself when it is already there. NaN and ±∞ come back unchanged; so, in
/// effect, do angles beyond 2⁶³ turns, which hold no angle.
pub fn wrap_to_pi(x: Real) -> Real {
    if (-PI..=PI).contains(&x) {
        x
    } else {
        x - TAU * round(x / TAU)
    }
}

/// `(lower[i], upper[i])`, infinite where the slices are too short.
fn limits_of(lower: &[Real], upper: &[Real], i: usize) -> (Real, Real) {
    (lower.get(i).copied().unwrap_or(-Real::INFINITY), upper.get(i).copied().unwrap_or(Real::INFINITY))
}

/// One revolute angle `x` (rad) shifted by the multiple `2πm` of smallest
/// `|m|` that puts it in `[lower, upper]`, and `true`; or `x` wrapped into
/// `[−π, π]` and `false` if no multiple fits. Since the limits are an
/// interval, only one direction can help: up by `m = ⌈(lower − x)/2π⌉`
/// turns when `x < lower`, down by `⌈(x − upper)/2π⌉` when `x > upper`; the
/// neighbours `m − 1` and `m + 1` are tried too against rounding.
fn shift_angle(x: Real, lower: Real, upper: Real) -> (Real, bool) {
    let fits = |c: Real| lower <= c && c <= upper;
    if fits(x) {
        return (x, true);
    }
    // NaN takes neither branch; the turns are ≥ 1 since the gap is > 0.
    let (gap, direction) = if x < lower { (lower - x, 1.0) } else { (x - upper, -1.0) };
    let m = ceil(gap / TAU);
    for turns in [m - 1.0, m, m + 1.0] {
        let c = x + direction * TAU * turns;
        if turns >= 1.0 && fits(c) {
            return (c, true);
        }
    }
    (wrap_to_pi(x), false)
}

/// Shifts each revolute angle `q[i]` (rad) by the multiple of 2π nearest
/// zero that puts it in `[lower[i], upper[i]]`; an angle that no multiple
/// fits is wrapped into `[−π, π]` instead. Prismatic joints
/// (`revolute[i] == false`, or no flag given) are never moved. Limits may be
/// infinite; missing limits count as infinite.
///
/// Returns whether every joint ended within its limits (a NaN is not).
pub fn shift_into_limits(q: &mut [Real], lower: &[Real], upper: &[Real], revolute: &[bool]) -> bool {
    let mut inside = true;
    for (i, x) in q.iter_mut().enumerate() {
        let (lo, hi) = limits_of(lower, upper, i);
        inside &= shift_joint(x, lo, hi, revolute.get(i).copied().unwrap_or(false));
    }
    inside
}

/// One joint of [`shift_into_limits`]: a revolute `x` shifted in place
/// ([`shift_angle`]), a prismatic one left; whether it is within `[lo, hi]`.
fn shift_joint(x: &mut Real, lo: Real, hi: Real, revolute: bool) -> bool {
    if revolute {
        let (shifted, fits) = shift_angle(*x, lo, hi);
        *x = shifted;
        fits
    } else {
        lo <= *x && *x <= hi
    }
}

/// The index range of slot `k` of `n` values (slot-major), saturating.
fn slot_range(n: usize, k: usize) -> core::ops::Range<usize> {
    n.saturating_mul(k)..n.saturating_mul(k).saturating_add(n)
}

/// Slot `k` of `n` values of `q`, if `q` holds it.
fn slot(q: &[Real], n: usize, k: usize) -> Option<&[Real]> {
    q.get(slot_range(n, k))
}

/// Whether two slots hold the same joint values to `tolerance` (rad or m),
/// revolute differences taken modulo 2π (wrapped into `[−π, π]`).
fn same(a: &[Real], b: &[Real], revolute: &[bool], tolerance: Real) -> bool {
    a.iter().zip(b).enumerate().all(|(i, (x, y))| {
        let d = if revolute.get(i).copied().unwrap_or(false) { wrap_to_pi(*x - *y) } else { *x - *y };
        // False for NaN too.
        abs(d) <= tolerance
    })
}

/// [`same`], with a test without branches of the first two joints first
/// (where the slots of different branches mostly differ): a joint whose
/// difference is over `tolerance` but at most π (where the wrap changes
/// nothing), or over `tolerance` for a prismatic joint, tells the slots
/// apart. Only the pairs that neither tells apart go through [`same`].
fn same_of<const N: usize>(a: &[Real; N], b: &[Real; N], revolute: &[bool; N], tolerance: Real) -> bool {
    let mut apart = false;
    for i in 0..N.min(2) {
        let d = abs(a[i] - b[i]);
        apart |= (d > tolerance) & (!revolute[i] | (d <= PI));
    }
    !apart && same(a, b, revolute, tolerance)
}

/// The statuses of the [`IK_SLOTS`] solution slots of a closed-form solver.
///
/// `q` holds `8·n` joint values, slot-major (slot `k` is `q[k·n..(k+1)·n]`);
/// `reach[k]` is 1 if slot `k`'s branch reaches the pose and 0 if not. For
/// each slot, in place:
/// 1. a non-finite value is replaced by 0 and the slot is unreachable (so
///    every slot holds finite values);
/// 2. its angles are shifted into the limits ([`shift_into_limits`]);
/// 3. `status[k]` is [`IK_UNREACHABLE`] if `reach[k] < 0.5` (or NaN, or
///    missing, or step 1 replaced a value), else [`IK_OUTSIDE_LIMITS`] if
///    some joint fits no multiple of 2π, else [`IK_VALID`];
/// 4. a valid slot whose values equal an earlier valid slot's to
///    `tolerance` (rad or m; revolute differences modulo 2π) becomes
///    [`IK_DUPLICATE`] — only the later one.
///
/// Slots that `q` does not hold whole are unreachable; statuses beyond
/// `status.len()` are not written.
#[allow(clippy::too_many_arguments)]
pub fn statuses(
    q: &mut [Real],
    n: usize,
    reach: &[Real],
    lower: &[Real],
    upper: &[Real],
    revolute: &[bool],
    tolerance: Real,
    status: &mut [u8],
) {
    let mut codes = [IK_UNREACHABLE; IK_SLOTS];
    let whole = q.len().checked_div(n).map_or(IK_SLOTS, |w| IK_SLOTS.min(w));
    for (k, code) in codes.iter_mut().enumerate().take(whole) {
        let Some(values) = q.get_mut(slot_range(n, k)) else { break };
        let finite = make_finite(values);
        let inside = shift_into_limits(values, lower, upper, revolute);
        *code = code_of(reach.get(k).is_some_and(|r| *r >= 0.5) && finite, inside);
    }
    for k in 1..whole {
        if codes[k] != IK_VALID {
            continue;
        }
        let Some(a) = slot(q, n, k) else { break };
        for j in 0..k {
            if codes[j] == IK_VALID && slot(q, n, j).is_some_and(|b| same(a, b, revolute, tolerance)) {
                codes[k] = IK_DUPLICATE;
                break;
            }
        }
    }
    for (st, code) in status.iter_mut().zip(codes) {
        *st = code;
    }
}

/// [`statuses`] of `N` joints held in arrays: the same shifts and statuses,
/// value for value, over loops whose lengths the compiler knows (no index
/// checks, unrolled), which is what the generated modules call.
pub fn statuses_of<const N: usize>(
    q: &mut [[Real; N]; IK_SLOTS],
    reach: &[Real; IK_SLOTS],
    lower: &[Real; N],
    upper: &[Real; N],
    revolute: &[bool; N],
    tolerance: Real,
) -> [u8; IK_SLOTS] {
    let mut codes = [IK_UNREACHABLE; IK_SLOTS];
    for (k, code) in codes.iter_mut().enumerate() {
        let values = &mut q[k];
        // The common case first, tested without branches: every value finite
        // and within its limits, where steps 1 and 2 change nothing (a value
        // within finite limits is finite; `0·x` is 0 only for a finite x).
        let mut fits = true;
        for i in 0..N {
            let x = values[i];
            let bounded = lower[i] > -Real::INFINITY && upper[i] < Real::INFINITY;
            fits &= (lower[i] <= x) & (x <= upper[i]) & (bounded | (x * 0.0 == 0.0));
        }
        *code = if fits {
            code_of(reach[k] >= 0.5, true)
        } else {
            let finite = make_finite(values);
            let mut inside = true;
            for i in 0..N {
                inside &= shift_joint(&mut values[i], lower[i], upper[i], revolute[i]);
            }
            code_of(reach[k] >= 0.5 && finite, inside)
        };
    }
    for k in 1..IK_SLOTS {
        if codes[k] == IK_VALID && (0..k).any(|j| codes[j] == IK_VALID && same_of(&q[k], &q[j], revolute, tolerance)) {
            codes[k] = IK_DUPLICATE;
        }
    }
    codes
}

/// Step 1 of [`statuses`]: whether every value is finite; if not, the
/// non-finite ones are replaced by 0.
fn make_finite(values: &mut [Real]) -> bool {
    // `0·x` is 0 for a finite x, NaN for ±∞ and NaN: one sum tells.
    let finite = values.iter().fold(0.0, |acc, x| acc + *x * 0.0) == 0.0;
    if !finite {
        for x in values.iter_mut().filter(|x| !x.is_finite()) {
            *x = 0.0;
        }
    }
    finite
}

/// Step 3 of [`statuses`]: the status of a slot that reaches the pose with
/// finite values (`reached`) and ends `inside` its limits.
fn code_of(reached: bool, inside: bool) -> u8 {
    match (reached, inside) {
        (false, _) => IK_UNREACHABLE,
        (true, true) => IK_VALID,
        (true, false) => IK_OUTSIDE_LIMITS,
    }
}

/// The value `x + 2πm` (revolute joints) nearest `seed` among those in
/// `[lower, upper]`; `x` itself for a prismatic joint, a non-finite seed, or
/// when no shift fits. The seed is clamped into the limits first: a fitting
/// value nearest the clamped seed is nearest the seed too, and it is within
/// one turn of `round((seed − x)/2π)`.
///
/// The common case first: an `x` within the limits and at most 3 rad from
/// the clamped seed is the answer, since every other turn of it is at least
/// 2π − 3 > 3 away (for `|x| ≤ 10⁴`, where rounding is far below the gap).
fn near_seed(x: Real, seed: Real, lower: Real, upper: Real, revolute: bool) -> Real {
    if is_own_turn(x, seed, lower, upper, revolute) {
        return x;
    }
    nearest_turn(x, clamp(seed, lower, upper), lower, upper)
}

/// Whether `x` is [`near_seed`]'s answer without the search: a prismatic
/// joint, a non-finite seed, or the common case. Tested without branches
/// (`&`, `|`), so that [`nearest_of`] tests all the joints of a slot at once.
fn is_own_turn(x: Real, seed: Real, lower: Real, upper: Real, revolute: bool) -> bool {
    let near = (lower <= x) & (x <= upper) & (abs(x - clamp(seed, lower, upper)) <= 3.0) & (abs(x) <= 1e4);
    !revolute | !seed.is_finite() | near
}

/// The search of [`near_seed`]: of `x` and its turns `x + 2πm` for the
/// three `m` around `round((target − x)/2π)`, the one in `[lower, upper]`
/// nearest `target` (`x` itself, if within, on a tie; `x` if none is within).
fn nearest_turn(x: Real, target: Real, lower: Real, upper: Real) -> Real {
    let m = round((target - x) / TAU);
    let mut best = x;
    let mut best_distance = if lower <= x && x <= upper { abs(x - target) } else { Real::INFINITY };
    for turns in [m - 1.0, m, m + 1.0] {
        let c = x + TAU * turns;
        if lower <= c && c <= upper && abs(c - target) < best_distance {
            best = c;
            best_distance = abs(c - target);
        }
    }
    best
}

/// The valid slot nearest `seed`, written to `out`; returns `true`.
///
/// Each revolute angle of each valid slot (`status[k] == IK_VALID`; `q` as
/// in [`statuses`]) is first shifted by the multiple of 2π that brings it
/// nearest `seed[i]` while staying within `[lower[i], upper[i]]` (the UR's
/// ±2π: with limits ±2π an angle has two representatives); then the slot of
/// least `Σᵢ (qᵢ − seedᵢ)²` (rad², m²) wins, the earliest on a tie (and the
/// earliest valid slot if the seed holds NaN). With no valid slot, `out` is
/// the seed and the result `false`. `out` gets `min(n, out.len())` values.
#[allow(clippy::too_many_arguments)]
pub fn nearest(
    q: &[Real],
    n: usize,
    status: &[u8],
    seed: &[Real],
    lower: &[Real],
    upper: &[Real],
    revolute: &[bool],
    out: &mut [Real],
) -> bool {
    // Joint i's value x moved nearest the seed, and the seed (x if missing).
    let candidate = |i: usize, x: Real| {
        let (lo, hi) = limits_of(lower, upper, i);
        let s = seed.get(i).copied().unwrap_or(x);
        (near_seed(x, s, lo, hi, revolute.get(i).copied().unwrap_or(false)), s)
    };
    let mut best: Option<(usize, Real)> = None;
    for k in 0..IK_SLOTS {
        let (Some(values), Some(&IK_VALID)) = (slot(q, n, k), status.get(k)) else { continue };
        let mut distance = 0.0;
        for (i, x) in values.iter().enumerate() {
            let (c, s) = candidate(i, *x);
            distance += (c - s) * (c - s);
        }
        if best.is_none_or(|(_, d)| distance < d) {
            best = Some((k, distance));
        }
    }
    match best.and_then(|(k, _)| slot(q, n, k)) {
        Some(values) => {
            for (i, (o, x)) in out.iter_mut().zip(values).enumerate() {
                *o = candidate(i, *x).0;
            }
            true
        }
        None => {
            for (o, s) in out.iter_mut().zip(seed) {
                *o = *s;
            }
            false
        }
    }
}

/// [`nearest`] of `N` joints held in arrays, which the generated modules
/// call: the same slot and values, bit for bit, over loops of known length
/// (no index checks), each slot's shifted values kept rather than computed
/// again for the winner. `(seed, false)` with no valid slot.
pub fn nearest_of<const N: usize>(
    q: &[[Real; N]; IK_SLOTS],
    status: &[u8; IK_SLOTS],
    seed: &[Real; N],
    lower: &[Real; N],
    upper: &[Real; N],
    revolute: &[bool; N],
) -> ([Real; N], bool) {
    let mut best: Option<(Real, [Real; N])> = None;
    for k in 0..IK_SLOTS {
        if status[k] != IK_VALID {
            continue;
        }
        // The common case first, tested without branches: every value is
        // its own nearest turn.
        let mut moved = q[k];
        let mut own = [true; N];
        let mut kept = true;
        for i in 0..N {
            own[i] = is_own_turn(moved[i], seed[i], lower[i], upper[i], revolute[i]);
            kept &= own[i];
        }
        if !kept {
            for i in 0..N {
                if !own[i] {
                    moved[i] = nearest_turn(moved[i], clamp(seed[i], lower[i], upper[i]), lower[i], upper[i]);
                }
            }
        }
        let mut distance = 0.0;
        for i in 0..N {
            distance += (moved[i] - seed[i]) * (moved[i] - seed[i]);
        }
        if best.is_none_or(|(d, _)| distance < d) {
            best = Some((distance, moved));
        }
    }
    match best {
        Some((_, moved)) => (moved, true),
        None => (*seed, false),
    }
}

/// The default [`DlsSettings::tolerance`]: 1e-10 (m, and rad × the length
/// scale) for `f64`; 1e-5 for `f32`, whose forward kinematics rounds at
/// about 1e-7 m on a 1 m arm.
pub const DLS_TOLERANCE: Real = if Real::EPSILON > 1e-10 { 1e-5 } else { 1e-10 };

/// The settings of [`damped_least_squares`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DlsSettings {
    /// The most steps (each one forward kinematics, one Jacobian and a 6×6
    /// Cholesky solve); the default is 100.
    pub max_iterations: u32,
    /// Converged when the weighted residual `‖e‖` is at most this (m; the
    /// default is [`DLS_TOLERANCE`]).
    pub tolerance: Real,
    /// `L` (m/rad): a rotation error of 1 rad weighs as much as a position
    /// error of `L` m; the default is 1 (so the residual is in m and rad).
    pub length_scale: Real,
    /// `λ₀²` (m²), the damping floor: `λ² = ‖e‖² + λ₀²` (the default 1e-9).
    pub damping: Real,
}

impl DlsSettings {
    /// 100 steps, [`DLS_TOLERANCE`], `L` = 1 m/rad, `λ₀²` = 1e-9 m².
    pub const DEFAULT: DlsSettings =
        DlsSettings { max_iterations: 100, tolerance: DLS_TOLERANCE, length_scale: 1.0, damping: 1e-9 };
}

impl Default for DlsSettings {
    fn default() -> Self {
        DlsSettings::DEFAULT
    }
}

/// What [`damped_least_squares`] reached.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DlsResult {
    /// Whether the residual reached the tolerance.
    pub converged: bool,
    /// The weighted residual `‖e‖` at the returned q (m); NaN or ∞ if the
    /// pose (or the forward kinematics) is not finite.
    pub residual: Real,
    /// The steps taken.
    pub iterations: u32,
}

/// The weighted pose error `e = [p* − p; L·ω]` (m) of the tip pose `t`
/// against the target `target` (both row-major 4×4, base frame), and the
/// squared residual `‖p* − p‖² + L²·½‖R*Rᵀ − I‖²_F` (m²).
///
/// `ω` is the rotation taking `R` to `R*`, `R*Rᵀ = Rot(a, θ)`, as
/// `2 sin(θ/2)·a` (rad, θ to third order): `v/cos(θ/2)` with
/// `v = vee(R*Rᵀ − R Rᵀ*)/2 = sin θ·a` for θ ≤ 120°, and beyond, where `v`
/// vanishes at θ = π, the axis from the symmetric part
/// `(R*Rᵀ + RR*ᵀ)/2 = cos θ·I + (1 − cos θ)·aaᵀ` (its column of largest
/// diagonal, signed along `v`) with `2 sin(θ/2) = √(3 − tr R*Rᵀ)`. For a
/// rotation `½‖R*Rᵀ − I‖²_F = 4 sin²(θ/2) = ‖ω‖²`, computed without the
/// cancellation of `3 − tr` at small θ; a target `R*` that is not
/// orthonormal is used as given and then no `R` brings it to zero.
fn pose_error(target: &[[Real; 4]; 4], t: &[[Real; 4]; 4], length_scale: Real) -> ([Real; 6], Real) {
    let mut r = [[0.0; 3]; 3];
    let mut e = [0.0; 6];
    let (mut position, mut defect) = (0.0, 0.0);
    for i in 0..3 {
        for j in 0..3 {
            r[i][j] = target[i][0] * t[j][0] + target[i][1] * t[j][1] + target[i][2] * t[j][2];
            let d = if i == j { r[i][j] - 1.0 } else { r[i][j] };
            defect += d * d;
        }
        e[i] = target[i][3] - t[i][3];
        position += e[i] * e[i];
    }
    let v = [0.5 * (r[2][1] - r[1][2]), 0.5 * (r[0][2] - r[2][0]), 0.5 * (r[1][0] - r[0][1])];
    let trace = r[0][0] + r[1][1] + r[2][2];
    let cos_half = 0.5 * sqrt(1.0 + trace);
    let omega = if cos_half >= 0.5 {
        [v[0] / cos_half, v[1] / cos_half, v[2] / cos_half]
    } else {
        let c = 0.5 * (trace - 1.0);
        let k = if r[0][0] >= r[1][1] && r[0][0] >= r[2][2] { 0 } else if r[1][1] >= r[2][2] { 1 } else { 2 };
        let mut column = [0.5 * (r[0][k] + r[k][0]), 0.5 * (r[1][k] + r[k][1]), 0.5 * (r[2][k] + r[k][2])];
        column[k] -= c;
        let norm = sqrt(column[0] * column[0] + column[1] * column[1] + column[2] * column[2]);
        let along = column[0] * v[0] + column[1] * v[1] + column[2] * v[2];
        let gain = if norm > 0.0 { sqrt(3.0 - trace) / norm } else { 0.0 };
        let gain = if along < 0.0 { -gain } else { gain };
        [column[0] * gain, column[1] * gain, column[2] * gain]
    };
    for i in 0..3 {
        e[i + 3] = length_scale * omega[i];
    }
    (e, position + length_scale * length_scale * 0.5 * defect)
}

/// Solves `A y = b` for a symmetric positive definite 6×6 `A` (its lower
/// triangle is read) by Cholesky, `A = LLᵀ` (Golub and Van Loan, §4.2);
/// `None` if a pivot is not positive (or NaN).
fn cholesky_solve(a: &[[Real; 6]; 6], b: &[Real; 6]) -> Option<[Real; 6]> {
    let mut l = [[0.0; 6]; 6];
    for j in 0..6 {
        let mut d = a[j][j];
        for k in 0..j {
            d -= l[j][k] * l[j][k];
        }
        if d <= 0.0 || d.is_nan() {
            return None;
        }
        l[j][j] = sqrt(d);
        for i in j + 1..6 {
            let mut s = a[i][j];
            for k in 0..j {
                s -= l[i][k] * l[j][k];
            }
            l[i][j] = s / l[j][j];
        }
    }
    let mut y = [0.0; 6];
    for i in 0..6 {
        let mut s = b[i];
        for k in 0..i {
            s -= l[i][k] * y[k];
        }
        y[i] = s / l[i][i];
    }
    for i in (0..6).rev() {
        let mut s = y[i];
        for k in i + 1..6 {
            s -= l[k][i] * y[k];
        }
        y[i] = s / l[i][i];
    }
    Some(y)
}

/// `j[k]`, read without a panic path (0 beyond the end, which the callers
/// never reach: `k < 6·n = j.len()`), so the compiled kernel has none.
fn at(j: &[Real], k: usize) -> Real {
    j.get(k).copied().unwrap_or(0.0)
}

/// `Δqᵢ = Σ_r J[r][i]·y[r]`, joint i's share of the step `Jᵀy` (`J` row-major, 6·n).
fn step(j: &[Real], n: usize, i: usize, y: &[Real; 6]) -> Real {
    let mut d = 0.0;
    for r in 0..6 {
        d += at(j, r * n + i) * y[r];
    }
    d
}

/// Numeric inverse kinematics by damped least squares (Levenberg–Marquardt):
/// joint values `q` (rad or m; the seed in, the answer out) within
/// `[lower, upper]` that put the tip at `pose` (row-major 4×4, base frame).
///
/// Each step, from the error `e = [p* − p; L·ω]` (m; `pose_error`) and the
/// Jacobian `J` that `jacobian` writes into `work` (row-major, `6·n`, rows
/// `[v; ω]` at the tip origin in base axes; its ω rows are scaled by `L`), is
///
/// `Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ e`,  `λ² = ‖e‖² + λ₀²`:
///
/// the damped least-squares step (Wampler, IEEE T-SMC 16(1), 1986; Buss,
/// *Introduction to inverse kinematics with Jacobian transpose, pseudoinverse
/// and damped least squares methods*, 2004) with Sugihara's damping, large
/// far from the pose and `λ₀²` near it, where the convergence becomes
/// Gauss–Newton's (*Solvability-unconcerned inverse kinematics by the
/// Levenberg–Marquardt method*, IEEE T-RO 27(5), 2011). The 6×6 system is
/// solved by Cholesky (positive definite since `λ² > 0`). A joint at a limit
/// that the step would push beyond it is frozen (its column zeroed) and the
/// step solved again. Then `q ← q + Δq` clamped into the limits; a revolute
/// angle that leaves them but fits shifted by 2π (limits wider than a turn,
/// as the UR's ±2π) is shifted instead. Every iterate respects the limits.
/// The redundancy of an arm of more than six joints is resolved toward the
/// seed by the step itself, the least-norm change of q for its error
/// reduction (it minimises `‖JΔq − e‖² + λ²‖Δq‖²`); no null-space term.
///
/// It stops when `‖e‖ ≤ tolerance` (converged), after `max_iterations`
/// steps, when no joint can move, or when the residual or a step is not
/// finite (a NaN or infinite pose): `q` is then the last, finite iterate and the residual NaN or ∞,
/// never a finite-looking number. A non-finite seed entry starts at 0
/// (clamped). `work` needs `6·n` values, else no step is taken; missing
/// limits are infinite, missing `revolute` flags false.
#[allow(clippy::too_many_arguments, clippy::type_complexity)]
pub fn damped_least_squares(
    forward_kinematics: &dyn Fn(&[Real], &mut [[Real; 4]; 4]),
    jacobian: &dyn Fn(&[Real], &mut [Real]),
    pose: &[[Real; 4]; 4],
    q: &mut [Real],
    lower: &[Real],
    upper: &[Real],
    revolute: &[bool],
    work: &mut [Real],
    settings: &DlsSettings,
) -> DlsResult {
    let n = q.len();
    let positive = |x: Real| x > 0.0 && x.is_finite();
    let scale = if positive(settings.length_scale) { settings.length_scale } else { 1.0 };
    let damping = if positive(settings.damping) { settings.damping } else { DlsSettings::DEFAULT.damping };
    for (i, x) in q.iter_mut().enumerate() {
        let (lo, hi) = limits_of(lower, upper, i);
        *x = clamp(if x.is_finite() { *x } else { 0.0 }, lo, hi);
    }
    let mut jac = work.get_mut(..n.saturating_mul(6));
    let mut t = [[0.0; 4]; 4];
    let mut iterations = 0;
    loop {
        forward_kinematics(q, &mut t);
        let (e, r2) = pose_error(pose, &t, scale);
        let residual = if r2.is_nan() { r2 } else { sqrt(r2) };
        let result = DlsResult { converged: residual <= settings.tolerance, residual, iterations };
        if result.converged || !residual.is_finite() || iterations >= settings.max_iterations {
            return result;
        }
        let Some(j) = jac.as_deref_mut() else { return result };
        jacobian(q, j);
        for x in j.iter_mut().skip(3 * n) {
            *x *= scale;
        }
        // A joint at a limit that the step pushes out (and no turn brings
        // back) is frozen, its column zeroed, and the step solved again.
        let mut y = [0.0; 6];
        for _ in 0..=n {
            let mut a = [[0.0; 6]; 6];
            for r in 0..6 {
                for c in 0..=r {
                    let mut s = 0.0;
                    for i in 0..n {
                        s += at(j, r * n + i) * at(j, c * n + i);
                    }
                    a[r][c] = s;
                }
                a[r][r] += r2 + damping;
            }
            let Some(solved) = cholesky_solve(&a, &e) else { return result };
            y = solved;
            let mut frozen = false;
            for i in 0..n {
                let (lo, hi) = limits_of(lower, upper, i);
                let d = step(j, n, i, &y);
                let wraps = revolute.get(i).copied().unwrap_or(false) && shift_angle(q[i] + d, lo, hi).1;
                if ((q[i] <= lo && d < 0.0) || (q[i] >= hi && d > 0.0)) && !wraps {
                    for r in 0..6 {
                        if let Some(x) = j.get_mut(r * n + i) {
                            *x = 0.0;
                        }
                    }
                    frozen = true;
                }
            }
            if !frozen {
                break;
            }
        }
        // No finite step, or none at all (every joint frozen): stop here.
        if !(0..n).all(|i| step(j, n, i, &y).is_finite()) || (0..n).all(|i| step(j, n, i, &y) == 0.0) {
            return result;
        }
        for i in 0..n {
            let (lo, hi) = limits_of(lower, upper, i);
            let x = q[i] + step(j, n, i, &y);
            let (shifted, fits) = shift_angle(x, lo, hi);
            q[i] = if fits && revolute.get(i).copied().unwrap_or(false) { shifted } else { clamp(x, lo, hi) };
        }
        iterations += 1;
    }
}
