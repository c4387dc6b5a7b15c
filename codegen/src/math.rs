//! Small 3-D vector and matrix types over any [`Scalar`], the rigid
//! transform over any scalar ([`Pose`]), and the constant rigid transforms
//! ([`Iso`]) that describe a model's geometry.

use crate::scalar::{exact_sin_cos, Scalar};

/// A 3-vector `(x, y, z)`.
#[derive(Clone, Debug, PartialEq)]
pub struct Vec3<S>(pub [S; 3]);

/// A 3×3 matrix, row-major: `m.0[row][col]`.
#[derive(Clone, Debug, PartialEq)]
pub struct Mat3<S>(pub [[S; 3]; 3]);

/// A symmetric 3×3 matrix stored as its six distinct entries
/// `[xx, xy, xz, yy, yz, zz]` (an inertia tensor).
#[derive(Clone, Debug, PartialEq)]
pub struct Sym3<S>(pub [S; 6]);

impl<S: Scalar> Vec3<S> {
    /// `(0, 0, 0)`.
    pub fn zero() -> Self {
        Vec3([S::zero(), S::zero(), S::zero()])
    }
    /// A constant vector.
    pub fn constant(v: [f64; 3]) -> Self {
        Vec3(v.map(S::from_f64))
    }
    /// `self + o`.
    pub fn add(&self, o: &Self) -> Self {
        let [a, b, c] = &self.0;
        let [x, y, z] = &o.0;
        Vec3([a.clone() + x.clone(), b.clone() + y.clone(), c.clone() + z.clone()])
    }
    /// `self - o`.
    pub fn sub(&self, o: &Self) -> Self {
        let [a, b, c] = &self.0;
        let [x, y, z] = &o.0;
        Vec3([a.clone() - x.clone(), b.clone() - y.clone(), c.clone() - z.clone()])
    }
    /// `s · self`.
    pub fn scale(&self, s: &S) -> Self {
        Vec3(self.0.clone().map(|x| s.clone() * x))
    }
    /// `self · o`.
    pub fn dot(&self, o: &Self) -> S {
        let [a, b, c] = &self.0;
        let [x, y, z] = &o.0;
        a.clone() * x.clone() + b.clone() * y.clone() + c.clone() * z.clone()
    }
    /// `self × o`.
    pub fn cross(&self, o: &Self) -> Self {
        let [a, b, c] = &self.0;
        let [x, y, z] = &o.0;
        Vec3([
            b.clone() * z.clone() - c.clone() * y.clone(),
            c.clone() * x.clone() - a.clone() * z.clone(),
            a.clone() * y.clone() - b.clone() * x.clone(),
        ])
    }
}

impl<S: Scalar> Mat3<S> {
    /// The identity.
    pub fn identity() -> Self {
        Mat3::constant(IDENTITY)
    }
    /// A constant matrix.
    pub fn constant(m: [[f64; 3]; 3]) -> Self {
        Mat3(m.map(|row| row.map(S::from_f64)))
    }
    /// `self · v`.
    pub fn mul_vec(&self, v: &Vec3<S>) -> Vec3<S> {
        Vec3(std::array::from_fn(|i| Vec3(self.0[i].clone()).dot(v)))
    }
    /// `selfᵀ · v`.
    pub fn tr_mul_vec(&self, v: &Vec3<S>) -> Vec3<S> {
        self.transpose().mul_vec(v)
    }
    /// `selfᵀ`.
    pub fn transpose(&self) -> Self {
        Mat3(std::array::from_fn(|i| std::array::from_fn(|j| self.0[j][i].clone())))
    }
    /// `self · o`.
    pub fn mul(&self, o: &Self) -> Self {
        let ot = o.transpose();
        Mat3(std::array::from_fn(|i| std::array::from_fn(|j| Vec3(self.0[i].clone()).dot(&Vec3(ot.0[j].clone())))))
    }

    /// Khalil's `U = [ω̇]× + [ω]×[ω]×` of a body turning at `w` (rad/s)
    /// with angular acceleration `wd` (rad/s²): `U p = ω̇ × p + ω × (ω × p)`
    /// is the acceleration (m/s²) of a point `p` fixed in the body relative
    /// to its origin's (Khalil & Dombre, *Modeling, Identification and
    /// Control of Robots*, ch. 9, the customised Newton–Euler). With
    /// `[ω]×[ω]× = ω ωᵀ − |ω|² E` its entries are the six products
    /// `ω_i ω_j` and `ω̇`, so one body's `U` serves every point of it: its
    /// children's origins in the forward pass and its first moment in the
    /// inertial force ([`crate::SpatialInertia::inertial_wrench`]).
    pub fn rigid_acceleration(w: &Vec3<S>, wd: &Vec3<S>) -> Self {
        let [x, y, z] = &w.0;
        let [a, b, c] = &wd.0;
        let (xx, yy, zz) = (x.clone() * x.clone(), y.clone() * y.clone(), z.clone() * z.clone());
        let (xy, xz, yz) = (x.clone() * y.clone(), x.clone() * z.clone(), y.clone() * z.clone());
        Mat3([
            [-(yy.clone() + zz.clone()), xy.clone() - c.clone(), xz.clone() + b.clone()],
            [xy + c.clone(), -(xx.clone() + zz), yz.clone() - a.clone()],
            [xz - b.clone(), yz + a.clone(), -(xx + yy)],
        ])
    }

    /// The rotation about a unit `axis` by the angle whose sine and cosine
    /// are `s` and `c`: exact coordinate rotations for `±x`, `±y`, `±z` (the
    /// common case, branching on the model's structure), Rodrigues' formula
    /// `R = c E + (1 − c) a aᵀ + s [a]×` otherwise.
    pub fn axis_angle(axis: [f64; 3], s: S, c: S) -> Self {
        let (o, z) = (S::one(), S::zero());
        if axis.iter().filter(|x| **x == 0.0).count() == 2 {
            let (k, sign) = axis.iter().enumerate().find(|(_, x)| **x != 0.0).map_or((2, 1.0), |(k, x)| (k, *x));
            let s = S::from_f64(sign) * s;
            return match k {
                0 => Mat3([[o, z.clone(), z.clone()], [z.clone(), c.clone(), -s.clone()], [z, s, c]]),
                1 => Mat3([[c.clone(), z.clone(), s.clone()], [z.clone(), o, z.clone()], [-s, z, c]]),
                _ => Mat3([[c.clone(), -s.clone(), z.clone()], [s, c, z.clone()], [z.clone(), z, o]]),
            };
        }
        let a = axis.map(S::from_f64);
        let t = S::one() - c.clone();
        let skew = [
            [z.clone(), -a[2].clone(), a[1].clone()],
            [a[2].clone(), z.clone(), -a[0].clone()],
            [-a[1].clone(), a[0].clone(), z],
        ];
        Mat3(std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                let diag = if i == j { c.clone() } else { S::zero() };
                diag + t.clone() * a[i].clone() * a[j].clone() + s.clone() * skew[i][j].clone()
            })
        }))
    }
}

/// Where entry `(i, j)` of a [`Sym3`] is stored.
const SYM3_INDEX: [[usize; 3]; 3] = [[0, 1, 2], [1, 3, 4], [2, 4, 5]];

impl<S: Scalar> Sym3<S> {
    /// A constant symmetric matrix `[xx, xy, xz, yy, yz, zz]`.
    pub fn constant(m: [f64; 6]) -> Self {
        Sym3(m.map(S::from_f64))
    }
    /// The zero matrix.
    pub fn zero() -> Self {
        Sym3::constant([0.0; 6])
    }
    fn at(&self, i: usize, j: usize) -> S {
        self.0[SYM3_INDEX[i][j]].clone()
    }
    /// `self · v`.
    pub fn mul_vec(&self, v: &Vec3<S>) -> Vec3<S> {
        Vec3(std::array::from_fn(|i| {
            self.at(i, 0) * v.0[0].clone() + self.at(i, 1) * v.0[1].clone() + self.at(i, 2) * v.0[2].clone()
        }))
    }
    /// `self + o`.
    pub fn add(&self, o: &Self) -> Self {
        Sym3(std::array::from_fn(|k| self.0[k].clone() + o.0[k].clone()))
    }
    /// `R · self · Rᵀ`: the tensor re-expressed in the parent frame,
    /// `I_parent = R I_child Rᵀ` for `v_parent = R v_child`.
    pub fn rotate(&self, r: &Mat3<S>) -> Self {
        // A = R·S (full), then only the six upper entries of A·Rᵀ.
        let a: [[S; 3]; 3] = std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                r.0[i][0].clone() * self.at(0, j)
                    + r.0[i][1].clone() * self.at(1, j)
                    + r.0[i][2].clone() * self.at(2, j)
            })
        });
        let e = |i: usize, j: usize| Vec3(a[i].clone()).dot(&Vec3(r.0[j].clone()));
        Sym3([e(0, 0), e(0, 1), e(0, 2), e(1, 1), e(1, 2), e(2, 2)])
    }
    /// `R · self · Rᵀ` for `R` the rotation about the coordinate axis `k`
    /// (0, 1, 2 for x, y, z) by the angle whose sine and cosine are `s` and
    /// `c`, touching only what the turn changes: with `(i, j)` the plane of
    /// the turn and `δ = S_ii − S_jj`,
    ///
    /// - `t = s² δ + 2sc S_ij`, `S'_ii = S_ii − t`, `S'_jj = S_jj + t`,
    /// - `S'_ij = sc δ + (1 − 2s²) S_ij`,
    /// - `S'_ik = c S_ik − s S_jk`, `S'_jk = s S_ik + c S_jk`, `S'_kk = S_kk`
    ///
    /// (`c² S_ii + s² S_jj − 2sc S_ij = S_ii − t`, and so on).
    pub fn rotate_about(&self, k: usize, s: &S, c: &S) -> Self {
        let (i, j) = ((k + 1) % 3, (k + 2) % 3);
        let (a, b, o) = (self.at(i, i), self.at(j, j), self.at(i, j));
        let delta = a.clone() - b.clone();
        let (ss, sc) = (s.clone() * s.clone(), s.clone() * c.clone());
        let two = S::from_f64(2.0);
        let t = ss.clone() * delta.clone() + two.clone() * sc.clone() * o.clone();
        let mut out = self.0.clone();
        out[SYM3_INDEX[i][i]] = a - t.clone();
        out[SYM3_INDEX[j][j]] = b + t;
        out[SYM3_INDEX[i][j]] = sc * delta + (S::one() - two * ss) * o;
        out[SYM3_INDEX[i][k]] = c.clone() * self.at(i, k) - s.clone() * self.at(j, k);
        out[SYM3_INDEX[j][k]] = s.clone() * self.at(i, k) + c.clone() * self.at(j, k);
        Sym3(out)
    }
    /// `m (|p|² E − p pᵀ) + 2 (p·h) E − (p hᵀ + h pᵀ)`: the change of a body's
    /// rotational inertia about a point when that point moves by `−p`
    /// (`h` is the first moment of mass about the old point, `m` the mass).
    ///
    /// Entry by entry, so that nothing is added only to be taken away again:
    /// `S_ii = Σ_{k≠i} (m p_k² + 2 p_k h_k)` and
    /// `S_ij = −(m p_i p_j + p_i h_j + h_i p_j)` for `i ≠ j`.
    pub fn shift(m: &S, p: &Vec3<S>, h: &Vec3<S>) -> Self {
        let (p, h) = (&p.0, &h.0);
        let e = |i: usize, j: usize| {
            if i == j {
                let term =
                    |k: usize| m.clone() * p[k].clone() * p[k].clone() + S::from_f64(2.0) * p[k].clone() * h[k].clone();
                let (a, b) = ((i + 1) % 3, (i + 2) % 3);
                term(a.min(b)) + term(a.max(b))
            } else {
                -(m.clone() * p[i].clone() * p[j].clone() + p[i].clone() * h[j].clone() + h[i].clone() * p[j].clone())
            }
        };
        Sym3([e(0, 0), e(0, 1), e(0, 2), e(1, 1), e(1, 2), e(2, 2)])
    }
}

/// A rigid transform over any scalar: `x_parent = rot · x_child + trans`.
#[derive(Clone, Debug)]
pub struct Pose<S> {
    /// Rotation; its columns are the child axes in the parent frame.
    pub rot: Mat3<S>,
    /// The child origin in the parent frame (m).
    pub trans: Vec3<S>,
}

impl<S: Scalar> Pose<S> {
    /// The identity.
    pub fn identity() -> Self {
        Pose { rot: Mat3::identity(), trans: Vec3::zero() }
    }
    /// A constant transform.
    pub fn constant(iso: &Iso) -> Self {
        Pose { rot: Mat3::constant(iso.rot), trans: Vec3::constant(iso.trans) }
    }
    /// `self · o`.
    pub fn then(&self, o: &Pose<S>) -> Pose<S> {
        Pose { rot: self.rot.mul(&o.rot), trans: self.rot.mul_vec(&o.trans).add(&self.trans) }
    }
    /// A wrench `(moment about the child origin, force)` in child axes,
    /// expressed about the parent origin in parent axes (Featherstone's
    /// `X*`): `f' = R f`, `n' = R n + p × f'`.
    pub fn wrench_to_parent(&self, moment: &Vec3<S>, force: &Vec3<S>) -> (Vec3<S>, Vec3<S>) {
        let f = self.rot.mul_vec(force);
        let n = self.rot.mul_vec(moment).add(&self.trans.cross(&f));
        (n, f)
    }
    /// The homogeneous 4×4 matrix, row-major.
    pub fn to_rows(&self) -> [[S; 4]; 4] {
        std::array::from_fn(|i| {
            if i < 3 {
                let r = &self.rot.0[i];
                [r[0].clone(), r[1].clone(), r[2].clone(), self.trans.0[i].clone()]
            } else {
                [S::zero(), S::zero(), S::zero(), S::one()]
            }
        })
    }
}

/// The 3×3 identity.
pub const IDENTITY: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// A constant rigid transform: `x_parent = rot · x_child + trans`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Iso {
    /// Rotation, row-major; its columns are the child axes in the parent frame.
    pub rot: [[f64; 3]; 3],
    /// Origin of the child frame in the parent frame (m).
    pub trans: [f64; 3],
}

impl Iso {
    /// The identity transform.
    pub const IDENTITY: Iso = Iso { rot: IDENTITY, trans: [0.0; 3] };

    /// A pure translation.
    pub fn translation(t: [f64; 3]) -> Self {
        Iso { rot: IDENTITY, trans: t }
    }
    /// `Rot_x(angle)`, exact at multiples of π/2.
    pub fn rot_x(angle: f64) -> Self {
        let (s, c) = exact_sin_cos(angle);
        Iso { rot: [[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]], trans: [0.0; 3] }
    }
    /// `Rot_y(angle)`, exact at multiples of π/2.
    pub fn rot_y(angle: f64) -> Self {
        let (s, c) = exact_sin_cos(angle);
        Iso { rot: [[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]], trans: [0.0; 3] }
    }
    /// `Rot_z(angle)`, exact at multiples of π/2.
    pub fn rot_z(angle: f64) -> Self {
        let (s, c) = exact_sin_cos(angle);
        Iso { rot: [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]], trans: [0.0; 3] }
    }
    /// URDF's `<origin xyz rpy>`: `Trans(xyz) · Rot_z(yaw) · Rot_y(pitch) · Rot_x(roll)`.
    pub fn from_xyz_rpy(xyz: [f64; 3], rpy: [f64; 3]) -> Self {
        Iso::translation(xyz).then(&Iso::rot_z(rpy[2])).then(&Iso::rot_y(rpy[1])).then(&Iso::rot_x(rpy[0]))
    }
    /// `self · o` (first `self`, then `o` in the moved frame).
    pub fn then(&self, o: &Iso) -> Iso {
        let rot = std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| self.rot[i][k] * o.rot[k][j]).sum()));
        let trans = std::array::from_fn(|i| self.trans[i] + (0..3).map(|k| self.rot[i][k] * o.trans[k]).sum::<f64>());
        Iso { rot, trans }
    }
    /// The rotation applied to a vector.
    pub fn rotate(&self, v: [f64; 3]) -> [f64; 3] {
        std::array::from_fn(|i| (0..3).map(|k| self.rot[i][k] * v[k]).sum())
    }
    /// The transform applied to a point.
    pub fn apply(&self, v: [f64; 3]) -> [f64; 3] {
        let r = self.rotate(v);
        std::array::from_fn(|i| r[i] + self.trans[i])
    }
}

/// `R I Rᵀ` for a constant rotation and symmetric tensor `[xx, xy, xz, yy, yz, zz]`.
pub fn rotate_inertia(rot: &[[f64; 3]; 3], i: [f64; 6]) -> [f64; 6] {
    Sym3::<f64>(i).rotate(&Mat3(*rot)).0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotate_inertia_matches_full_product() {
        let r = Iso::rot_x(0.3).then(&Iso::rot_z(-1.1)).rot;
        let i = [2.0, 0.1, -0.2, 3.0, 0.05, 4.0];
        let full = |i: [f64; 6]| [[i[0], i[1], i[2]], [i[1], i[3], i[4]], [i[2], i[4], i[5]]];
        let m = Mat3(r).mul(&Mat3(full(i))).mul(&Mat3(r).transpose());
        let got = full(rotate_inertia(&r, i));
        for a in 0..3 {
            for b in 0..3 {
                assert!((m.0[a][b] - got[a][b]).abs() < 1e-14);
            }
        }
    }

    #[test]
    fn rotate_about_is_the_full_product() {
        let i = Sym3([2.0, 0.1, -0.2, 3.0, 0.05, 4.0]);
        let (s, c) = (0.7f64.sin(), 0.7f64.cos());
        for k in 0..3 {
            let axis: [f64; 3] = std::array::from_fn(|j| if j == k { 1.0 } else { 0.0 });
            let want = i.rotate(&Mat3::axis_angle(axis, s, c));
            let got = i.rotate_about(k, &s, &c);
            for e in 0..6 {
                assert!((got.0[e] - want.0[e]).abs() < 1e-15, "axis {k}, entry {e}: {got:?} vs {want:?}");
            }
        }
    }

    #[test]
    fn rpy_is_the_urdf_closed_form() {
        // URDF: R = Rz(yaw) Ry(pitch) Rx(roll), written out independently.
        let (r, p, y) = (0.3f64, -1.1f64, 2.4f64);
        let (sr, cr, sp, cp, sy, cy) = (r.sin(), r.cos(), p.sin(), p.cos(), y.sin(), y.cos());
        let want = [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ];
        let got = Iso::from_xyz_rpy([0.1, 0.2, 0.3], [r, p, y]);
        for i in 0..3 {
            for j in 0..3 {
                assert!((got.rot[i][j] - want[i][j]).abs() < 1e-15, "({i}, {j})");
            }
        }
        assert_eq!(got.trans, [0.1, 0.2, 0.3]);
    }

    #[test]
    fn shift_is_parallel_axis_theorem() {
        // A point mass m at c (relative to the old point): its inertia about
        // the old point is m(|c|²E − c cᵀ); about a point at −p it is that
        // with c + p. shift() must give the difference.
        let m = 1.7;
        let c = Vec3([0.3, -0.2, 0.5]);
        let p = Vec3([-0.4, 0.1, 0.25]);
        let point = |c: &Vec3<f64>| Sym3::shift(&m, c, &Vec3::zero());
        let h = c.scale(&m);
        let expected = point(&c.add(&p));
        let got = point(&c).add(&Sym3::shift(&m, &p, &h));
        for k in 0..6 {
            assert!((expected.0[k] - got.0[k]).abs() < 1e-14, "{k}");
        }
    }
}
