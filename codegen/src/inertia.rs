//! Mass properties: a link's mass, centre of mass and inertia as
//! descriptions give them ([`Link`]), their one validator, and the spatial
//! inertia about a body origin ([`SpatialInertia`]) that the composite-body
//! recursions fold from child to parent.

use crate::math::{Mat3, Pose, Sym3, Vec3};
use crate::scalar::Scalar;
use core::f64::consts::PI;

/// The mass properties of a link.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Link {
    /// Mass (kg); zero for a massless frame such as a tool flange.
    pub mass: f64,
    /// Centre of mass (m), in the link's frame (for a D-H table, frame i:
    /// standard D-H puts it at the link's far end, modified D-H at joint i).
    pub com: [f64; 3],
    /// Inertia about the centre of mass (kg·m²), link-frame axes, as
    /// `[Ixx, Ixy, Ixz, Iyy, Iyz, Izz]` (the full symmetric tensor).
    pub inertia: [f64; 6],
}

/// What is physically impossible about a link's mass properties.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum LinkError {
    /// The mass is negative.
    #[error("mass must be ≥ 0 kg, got {0}")]
    NegativeMass(f64),
    /// The inertia tensor has a negative principal moment.
    #[error("inertia is not positive semi-definite (principal moments {0:?} kg·m²)")]
    NotPositiveSemiDefinite([f64; 3]),
    /// The principal moments break the triangle inequality `I1 + I2 ≥ I3`.
    #[error(
        "inertia breaks the triangle inequality (principal moments {0:?} kg·m²: \
         the two smaller must sum to at least the largest)"
    )]
    TriangleInequality([f64; 3]),
}

/// The principal moments (eigenvalues, ascending) of a symmetric 3×3 tensor
/// `[xx, xy, xz, yy, yz, zz]`, by the closed-form trigonometric method.
///
/// The tensor is first scaled by a power of two near its largest entry
/// (exact, so the moments are the same bit for bit where nothing
/// overflows), so that squaring entries as large as 1e308 cannot overflow.
pub fn principal_moments(i: [f64; 6]) -> [f64; 3] {
    let scale = power_of_two_scale(i);
    unscaled_moments(i.map(|v| v / scale)).map(|m| m * scale)
}

/// A power of two near the largest |entry| of `i` (1 for a zero or
/// non-finite tensor): dividing by it is exact.
fn power_of_two_scale(i: [f64; 6]) -> f64 {
    let max = i.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    if max == 0.0 || !max.is_finite() {
        return 1.0;
    }
    2f64.powi(max.log2().floor() as i32)
}

fn unscaled_moments(i: [f64; 6]) -> [f64; 3] {
    let [a, b, c, d, e, f] = i;
    let p1 = b * b + c * c + e * e;
    let q = (a + d + f) / 3.0;
    if p1 == 0.0 {
        let mut m = [a, d, f];
        m.sort_by(f64::total_cmp);
        return m;
    }
    let p2 = (a - q).powi(2) + (d - q).powi(2) + (f - q).powi(2) + 2.0 * p1;
    let p = (p2 / 6.0).sqrt();
    let (ba, bd, bf) = ((a - q) / p, (d - q) / p, (f - q) / p);
    let (bb, bc, be) = (b / p, c / p, e / p);
    let det = ba * (bd * bf - be * be) - bb * (bb * bf - be * bc) + bc * (bb * be - bd * bc);
    let phi = (det / 2.0).clamp(-1.0, 1.0).acos() / 3.0;
    let l3 = q + 2.0 * p * phi.cos();
    let l1 = q + 2.0 * p * (phi + 2.0 * PI / 3.0).cos();
    let l2 = 3.0 * q - l1 - l3;
    let mut m = [l1, l2, l3];
    m.sort_by(f64::total_cmp);
    m
}

impl Link {
    /// The numbers of the link with their field names (`link.mass`,
    /// `link.com[k]`, `link.inertia[k]`), for finiteness checks.
    pub(crate) fn numbers(&self) -> Vec<(String, f64)> {
        let mut numbers = vec![("link.mass".to_string(), self.mass)];
        numbers.extend(self.com.iter().enumerate().map(|(k, v)| (format!("link.com[{k}]"), *v)));
        numbers.extend(self.inertia.iter().enumerate().map(|(k, v)| (format!("link.inertia[{k}]"), *v)));
        numbers
    }

    /// The one validator of mass properties (the numbers must be finite):
    /// mass ≥ 0, inertia positive semi-definite and obeying the triangle
    /// inequality, each to a relative tolerance of `1e-9` of the largest
    /// principal moment. A massless link is allowed; one that leaves the
    /// mass matrix singular is caught by [`crate::check`].
    pub fn check(&self) -> Result<(), LinkError> {
        if self.mass < 0.0 {
            return Err(LinkError::NegativeMass(self.mass));
        }
        // Compared scaled (the moments of a tensor of 1e308 overflow), reported as given.
        let scale = power_of_two_scale(self.inertia);
        let m = principal_moments(self.inertia.map(|v| v / scale));
        let tol = 1e-9 * m[2].abs().max(f64::MIN_POSITIVE);
        if m[0] < -tol {
            return Err(LinkError::NotPositiveSemiDefinite(m.map(|x| x * scale)));
        }
        if m[0] + m[1] < m[2] - tol {
            return Err(LinkError::TriangleInequality(m.map(|x| x * scale)));
        }
        Ok(())
    }

    /// The same mass properties in a parent frame, `x_parent = rot · x + trans`:
    /// the centre of mass moves, the inertia turns (`R I Rᵀ`).
    pub fn transformed(&self, rot: &[[f64; 3]; 3], trans: [f64; 3]) -> Link {
        let iso = crate::math::Iso { rot: *rot, trans };
        Link { mass: self.mass, com: iso.apply(self.com), inertia: crate::math::rotate_inertia(rot, self.inertia) }
    }

    /// Two rigid links (mass properties in one frame) as one: masses add,
    /// the centre of mass is the weighted mean, and both inertias move to it
    /// by the parallel-axis theorem. Two massless links keep the first's
    /// centre of mass, and their inertias add.
    pub fn merged(&self, other: &Link) -> Link {
        let total = self.mass + other.mass;
        if total <= 0.0 {
            return Link {
                mass: total,
                com: self.com,
                inertia: std::array::from_fn(|k| self.inertia[k] + other.inertia[k]),
            };
        }
        let c: [f64; 3] = std::array::from_fn(|k| (self.mass * self.com[k] + other.mass * other.com[k]) / total);
        let shift = |m: f64, p: [f64; 3]| {
            let d = Vec3(std::array::from_fn(|k| p[k] - c[k]));
            Sym3::<f64>::shift(&m, &d, &Vec3::zero()).0
        };
        let (a, b) = (shift(self.mass, self.com), shift(other.mass, other.com));
        Link { mass: total, com: c, inertia: std::array::from_fn(|k| self.inertia[k] + a[k] + other.inertia[k] + b[k]) }
    }

    /// The body's inertial wrench by Newton's and Euler's equations (the
    /// paper's eq. 11): `f = m v̇_c` and `n_c = I_c ω̇ + ω × (I_c ω)` about
    /// the centre of mass, for angular velocity `w`, angular acceleration
    /// `wd` and centre-of-mass acceleration `vcd`. Returns `(f, n_c)`.
    pub fn newton_euler<S: Scalar>(&self, w: &Vec3<S>, wd: &Vec3<S>, vcd: &Vec3<S>) -> (Vec3<S>, Vec3<S>) {
        let f = vcd.scale(&S::from_f64(self.mass));
        let inertia = Sym3::constant(self.inertia);
        let n = inertia.mul_vec(wd).add(&w.cross(&inertia.mul_vec(w)));
        (f, n)
    }

    /// The spatial inertia about the link frame's origin.
    pub fn spatial_inertia<S: Scalar>(&self) -> SpatialInertia<S> {
        let m = S::from_f64(self.mass);
        let c = Vec3::constant(self.com);
        SpatialInertia {
            inertia: Sym3::constant(self.inertia).add(&Sym3::shift(&m, &c, &Vec3::zero())),
            first_moment: c.scale(&m),
            mass: m,
        }
    }
}

/// A rigid body's spatial inertia about a frame's origin (Featherstone
/// eq. 2.63, Pinocchio's `Inertia`), in that frame's axes: mass `m`, first
/// moment `h = m c`, and rotational inertia `I_o = I_c + m(|c|²E − c cᵀ)`.
///
/// It is linear in its ten numbers, the standard inertial parameters
/// `[m, h_x, h_y, h_z, I_xx, I_xy, I_xz, I_yy, I_yz, I_zz]`
/// ([`SpatialInertia::from_parameters`], [`crate::parameters`]).
#[derive(Clone, Debug, PartialEq)]
pub struct SpatialInertia<S> {
    /// Mass `m` (kg).
    pub mass: S,
    /// First moment of mass `h = m c` (kg·m).
    pub first_moment: Vec3<S>,
    /// Rotational inertia about the origin `I_o` (kg·m²).
    pub inertia: Sym3<S>,
}

impl<S: Scalar> SpatialInertia<S> {
    /// The inertia of the ten standard parameters
    /// `[m, m c_x, m c_y, m c_z, I_xx, I_xy, I_xz, I_yy, I_yz, I_zz]`
    /// (first moment and inertia about the frame's origin).
    pub fn from_parameters(p: &[S]) -> SpatialInertia<S> {
        SpatialInertia {
            mass: p[0].clone(),
            first_moment: Vec3([p[1].clone(), p[2].clone(), p[3].clone()]),
            inertia: Sym3(std::array::from_fn(|k| p[4 + k].clone())),
        }
    }

    /// The ten standard parameters, the inverse of [`SpatialInertia::from_parameters`].
    pub fn parameters(&self) -> [S; 10] {
        let (h, i) = (&self.first_moment.0, &self.inertia.0);
        [
            self.mass.clone(),
            h[0].clone(),
            h[1].clone(),
            h[2].clone(),
            i[0].clone(),
            i[1].clone(),
            i[2].clone(),
            i[3].clone(),
            i[4].clone(),
            i[5].clone(),
        ]
    }

    /// The same body's inertia about the parent frame's origin, in parent
    /// axes, for the child frame at `x` (`Xᵀ I X` in Featherstone's
    /// notation): `h' = R h + m p` and
    /// `I' = R I_o Rᵀ + m(|p|²E − p pᵀ) + 2(p·Rh)E − (p (Rh)ᵀ + Rh pᵀ)`.
    pub fn to_parent(&self, x: &Pose<S>) -> SpatialInertia<S> {
        let (r, p) = (&x.rot, &x.trans);
        let rh = r.mul_vec(&self.first_moment);
        let inertia = self.inertia.rotate(r).add(&Sym3::shift(&self.mass, p, &rh));
        SpatialInertia { first_moment: rh.add(&p.scale(&self.mass)), inertia, mass: self.mass.clone() }
    }

    /// The body's inertial wrench about its origin from the *origin's*
    /// motion, by Newton's and Euler's equations in the first moments
    /// (Khalil & Dombre, *Modeling, Identification and Control of Robots*,
    /// ch. 9, the customised Newton–Euler): for angular velocity `ω`, angular acceleration
    /// `ω̇` and classical acceleration of the origin `v̇` (m/s², gravity
    /// included),
    ///
    /// - `f = m v̇ + ω̇ × h + ω × (ω × h)` (N),
    /// - `n = I_o ω̇ + ω × (I_o ω) + h × v̇` (N·m, about the origin).
    ///
    /// It equals `f = m v̇_c`, `n = I_c ω̇ + ω × (I_c ω) + c × f` (the
    /// centre-of-mass form of [`Link::newton_euler`]) without computing the
    /// centre of mass's acceleration. `ω̇ × h + ω × (ω × h)` is `U h`, with
    /// the `U` the forward pass already formed for the body's children
    /// ([`Mat3::rigid_acceleration`]). Returns `(n, f)`.
    pub fn inertial_wrench(&self, w: &Vec3<S>, wd: &Vec3<S>, vd: &Vec3<S>) -> (Vec3<S>, Vec3<S>) {
        let h = &self.first_moment;
        let f = vd.scale(&self.mass).add(&Mat3::rigid_acceleration(w, wd).mul_vec(h));
        let n = self.inertia.mul_vec(wd).add(&w.cross(&self.inertia.mul_vec(w))).add(&h.cross(vd));
        (n, f)
    }

    /// The same body's inertia in the frame turned by `R`, about the same
    /// origin: `h' = R h`, `I' = R I_o Rᵀ` ([`Sym3::rotate_about`] for `R`
    /// the rotation about the coordinate axis `k` by the angle with sine `s`
    /// and cosine `c`).
    pub fn rotated_about(&self, k: usize, s: &S, c: &S) -> SpatialInertia<S> {
        let r = Mat3::axis_angle(std::array::from_fn(|i| if i == k { 1.0 } else { 0.0 }), s.clone(), c.clone());
        SpatialInertia {
            mass: self.mass.clone(),
            first_moment: r.mul_vec(&self.first_moment),
            inertia: self.inertia.rotate_about(k, s, c),
        }
    }

    /// The inertia of two bodies about one origin: every part adds.
    pub fn add(&self, o: &SpatialInertia<S>) -> SpatialInertia<S> {
        SpatialInertia {
            inertia: self.inertia.add(&o.inertia),
            first_moment: self.first_moment.add(&o.first_moment),
            mass: self.mass.clone() + o.mass.clone(),
        }
    }

    /// The momentum `I v` of the twist `(ω, v)` (angular velocity, velocity
    /// of the origin) as `(moment about the origin, force)`:
    /// `n = I_o ω + h × v`, `f = m v + ω × h`.
    pub fn apply(&self, w: &Vec3<S>, v: &Vec3<S>) -> (Vec3<S>, Vec3<S>) {
        let n = self.inertia.mul_vec(w).add(&self.first_moment.cross(v));
        let f = v.scale(&self.mass).add(&w.cross(&self.first_moment));
        (n, f)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{rotate_inertia, Iso};

    #[test]
    fn principal_moments_of_known_tensor() {
        // Diagonal in a rotated frame: moments 1, 2, 3.
        let r = Iso::rot_z(0.4).then(&Iso::rot_x(-0.9)).rot;
        let i = rotate_inertia(&r, [1.0, 0.0, 0.0, 2.0, 0.0, 3.0]);
        let m = principal_moments(i);
        for (got, want) in m.iter().zip([1.0, 2.0, 3.0]) {
            assert!((got - want).abs() < 1e-12, "{m:?}");
        }
    }

    #[test]
    fn scaling_keeps_the_moments_and_survives_overflow() {
        // The power-of-two scaling is exact: the UR10's moments are unchanged bit for bit.
        for link in crate::Robot::ur10().joints.iter().map(|j| j.link) {
            assert_eq!(principal_moments(link.inertia), unscaled_moments(link.inertia));
        }
        // Unscaled, squaring 1e308 overflows to inf and the test is lost.
        let huge = [0.01, 1e308, 0.0, 0.01, 0.0, 0.01];
        assert!(unscaled_moments(huge).iter().any(|m| !m.is_finite()));
        let ok = Link { mass: 1.0, com: [0.0; 3], inertia: huge };
        assert!(matches!(ok.check(), Err(LinkError::NotPositiveSemiDefinite(_))), "{:?}", ok.check());
        // A large but possible tensor passes, and a large rod breaks the triangle inequality.
        let big = Link { inertia: [1e300, 0.0, 0.0, 1e300, 0.0, 1e300], ..ok };
        assert_eq!(big.check(), Ok(()));
        let rod = Link { inertia: [1e300, 0.0, 0.0, 1e300, 0.0, 1e301], ..ok };
        assert!(matches!(rod.check(), Err(LinkError::TriangleInequality(_))));
    }

    #[test]
    fn one_rule_for_mass_properties() {
        let ok = Link { mass: 1.0, com: [0.0; 3], inertia: [1.0, 0.0, 0.0, 1.0, 0.0, 1.0] };
        assert_eq!(ok.check(), Ok(()));
        assert_eq!(Link::default().check(), Ok(()), "a massless frame is allowed");
        assert!(matches!(Link { mass: -1.0, ..ok }.check(), Err(LinkError::NegativeMass(_))));
        let flat = Link { inertia: [-1.0, 0.0, 0.0, 1.0, 0.0, 1.0], ..ok };
        assert!(matches!(flat.check(), Err(LinkError::NotPositiveSemiDefinite(_))));
        let rod = Link { inertia: [0.1, 0.0, 0.0, 0.1, 0.0, 1.0], ..ok };
        assert!(matches!(rod.check(), Err(LinkError::TriangleInequality(_))));
    }

    #[test]
    fn merged_point_masses_keep_mass_centre_and_inertia() {
        // Two 1 kg point masses at ±x: 2 kg at the origin, Iyy = Izz = 2 kg·m².
        let a = Link { mass: 1.0, com: [1.0, 0.0, 0.0], inertia: [0.0; 6] };
        let b = Link { com: [-1.0, 0.0, 0.0], ..a };
        let m = a.merged(&b);
        assert_eq!((m.mass, m.com), (2.0, [0.0; 3]));
        assert_eq!(m.inertia, [0.0, 0.0, 0.0, 2.0, 0.0, 2.0]);
    }

    #[test]
    fn merged_massless_links_keep_their_inertias() {
        let a = Link { mass: 0.0, com: [0.1, 0.0, 0.0], inertia: [1e-3, 0.0, 0.0, 1e-3, 0.0, 1e-3] };
        let m = a.merged(&a);
        assert_eq!((m.mass, m.com), (0.0, a.com));
        assert_eq!(m.inertia, [2e-3, 0.0, 0.0, 2e-3, 0.0, 2e-3]);
    }

    #[test]
    fn spatial_inertia_moved_equals_link_moved() {
        // Moving the spatial inertia to the parent equals moving the link
        // and taking its spatial inertia there.
        let link = Link { mass: 1.7, com: [0.3, -0.2, 0.5], inertia: [0.2, 0.01, -0.02, 0.3, 0.005, 0.25] };
        let x = Iso::translation([0.1, -0.4, 0.2]).then(&Iso::rot_z(0.7)).then(&Iso::rot_x(-0.3));
        let moved = link.spatial_inertia::<f64>().to_parent(&Pose::constant(&x));
        let want = link.transformed(&x.rot, x.trans).spatial_inertia::<f64>();
        assert!((moved.mass - want.mass).abs() < 1e-15);
        for k in 0..3 {
            assert!((moved.first_moment.0[k] - want.first_moment.0[k]).abs() < 1e-14);
        }
        for k in 0..6 {
            assert!((moved.inertia.0[k] - want.inertia.0[k]).abs() < 1e-14, "{k}");
        }
    }

    #[test]
    fn first_moment_wrench_is_the_centre_of_mass_form() {
        // Khalil's form about the origin = Newton–Euler at the centre of
        // mass, carried to the origin: f = m v̇_c, n = n_c + c × f.
        let link = Link { mass: 1.7, com: [0.3, -0.2, 0.5], inertia: [0.2, 0.01, -0.02, 0.3, 0.005, 0.25] };
        let (w, wd, vd) = (Vec3([0.5, -1.0, 2.0]), Vec3([1.5, 0.3, -0.7]), Vec3([0.1, 0.2, 9.81]));
        let c = Vec3(link.com);
        let vcd = vd.add(&wd.cross(&c)).add(&w.cross(&w.cross(&c)));
        let (f_c, n_c) = link.newton_euler(&w, &wd, &vcd);
        let n_o = n_c.add(&c.cross(&f_c));
        let (n, f) = link.spatial_inertia::<f64>().inertial_wrench(&w, &wd, &vd);
        for k in 0..3 {
            assert!((f.0[k] - f_c.0[k]).abs() < 1e-13 && (n.0[k] - n_o.0[k]).abs() < 1e-13, "{k}: {n:?} {n_o:?}");
        }
    }

    #[test]
    fn apply_is_the_momentum_of_a_point_mass() {
        // A point mass m at c: its momentum about the origin for twist
        // (ω, v) is f = m (v + ω × c), n = c × f.
        let (m, c) = (2.0, Vec3([0.3, -0.1, 0.2]));
        let i = Link { mass: m, com: c.0, inertia: [0.0; 6] }.spatial_inertia::<f64>();
        let (w, v) = (Vec3([0.5, -1.0, 2.0]), Vec3([0.1, 0.2, -0.3]));
        let (n, f) = i.apply(&w, &v);
        let fw = v.add(&w.cross(&c)).scale(&m);
        let nw = c.cross(&fw);
        for k in 0..3 {
            assert!((f.0[k] - fw.0[k]).abs() < 1e-15 && (n.0[k] - nw.0[k]).abs() < 1e-15);
        }
    }
}
