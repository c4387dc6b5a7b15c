//! The table of generated functions: one row per function, from which
//! [`Function`], [`super::SPECS`], [`Function::ALL`] and
//! [`Function::EVERY`] are derived (see [`super`]).

use super::shapes::{always, fixed_base, flat, floating_base, frames, has_frames, matrix, square, vector};
use super::{Returns, Shape, Spec};
use crate::algo;
use crate::ik;
use crate::parameters::base::BaseParameters;

functions! {
    ForwardKinematics {
        name: "forward_kinematics",
        args: [q],
        shape: |_| matrix(4, 4),
        default: true,
        batch: true,
        available: always,
        recursion: |mb, a| flat(algo::root::forward_kinematics(mb, a[0])),
        doc: "Forward kinematics: the pose of the tip frame in the base frame, `⁰T_tip(q) = ⁰T_1 ⋯`, \
              as a row-major homogeneous matrix (rotation; translation in m). `q` in rad (m for prismatic joints).",
    }
    Jacobian {
        name: "jacobian",
        args: [q],
        shape: |mb| matrix(6, mb.nv()),
        default: true,
        batch: true,
        available: always,
        recursion: |mb, a| flat(algo::root::jacobian(mb, a[0])),
        doc: "Geometric Jacobian of the tip: rows `[v; ω]` (m/s, rad/s per unit joint rate), origin at the tip, \
              base-frame axes; column j is `[z_j × (p_tip − o_j); z_j]` for a revolute joint, `[z_j; 0]` for a prismatic one.",
    }
    Torques {
        name: "torques",
        args: [q, qd, qdd],
        shape: vector,
        default: true,
        batch: true,
        available: always,
        recursion: |mb, a| algo::root::torques(mb, a[0], a[1], a[2]),
        doc: "Inverse dynamics: the joint torques `τ = M(q) q̈ + C(q, q̇) q̇ + g(q)` (N·m; N for prismatic joints) \
              that produce accelerations `qdd` (rad/s²) at positions `q` (rad) and velocities `qd` (rad/s).",
    }
    Gravity {
        name: "gravity",
        args: [q],
        shape: vector,
        default: true,
        batch: true,
        available: always,
        recursion: |mb, a| algo::root::gravity(mb, a[0]),
        doc: "Gravity torques `g(q) = τ(q, 0, 0)` (N·m): what holds the arm still at `q` (rad).",
    }
    MassMatrix {
        name: "mass_matrix",
        args: [q],
        shape: square,
        default: true,
        batch: true,
        available: always,
        recursion: |mb, a| flat(algo::root::mass_matrix(mb, a[0])),
        doc: "The joint-space mass matrix `M(q)` (kg·m²), symmetric positive definite: kinetic energy is `½ q̇ᵀ M q̇`.",
    }
    Bias {
        name: "bias",
        args: [q, qd],
        shape: vector,
        default: true,
        batch: true,
        available: always,
        recursion: |mb, a| algo::root::bias(mb, a[0], a[1]),
        doc: "The bias torques `b(q, q̇) = C(q, q̇) q̇ + g(q) = τ(q, q̇, 0)` (N·m).",
    }
    ForwardDynamics {
        name: "forward_dynamics",
        args: [q, qd, tau],
        shape: vector,
        default: true,
        inverts_mass_matrix: true,
        batch: true,
        available: always,
        recursion: |mb, a| algo::root::forward_dynamics(mb, a[0], a[1], a[2]),
        alternative: |mb, a| algo::aba::forward_dynamics_of_either_root(mb, a[0], a[1], a[2]),
        doc: "Forward dynamics: the joint accelerations `q̈ = M(q)⁻¹ (τ − b(q, q̇))` (rad/s²), by a flat, \
              pivot-free LDLᵀ solve of `M q̈ = τ − b`, or by the articulated-body algorithm where that is cheaper.",
    }
    TorquesDerivatives {
        name: "torques_derivatives",
        args: [q, qd, qdd],
        shape: |mb| {
            let n = mb.nv();
            Returns::Tuple(vec![Shape::Vector(n), Shape::Matrix(n, n), Shape::Matrix(n, n)])
        },
        default: true,
        available: always,
        recursion: |mb, a| {
            let (tau, dq, dqd) = algo::root::torques_derivatives(mb, a[0], a[1], a[2]);
            tau.into_iter().chain(dq.into_iter().flatten()).chain(dqd.into_iter().flatten()).collect()
        },
        doc: "Inverse dynamics and its exact partial derivatives: `(τ, ∂τ/∂q, ∂τ/∂q̇)`, with `[i][j] = ∂τ_i/∂x_j` \
              (N·m, N·m/rad, N·m·s/rad); `∂τ/∂q̈` is `mass_matrix`. Symbolic derivatives of the Newton–Euler recursion.",
    }
    ForwardDynamicsDerivatives {
        name: "forward_dynamics_derivatives",
        args: [q, qd, tau],
        shape: |mb| {
            let (n, u) = (mb.nv(), mb.nu());
            Returns::Tuple(vec![Shape::Vector(n), Shape::Matrix(n, n), Shape::Matrix(n, n), Shape::Matrix(n, u)])
        },
        default: true,
        inverts_mass_matrix: true,
        available: always,
        recursion: |mb, a| {
            let (qdd, dq, dqd, minv) = algo::root::forward_dynamics_derivatives(mb, a[0], a[1], a[2]);
            qdd.into_iter().chain(flat(dq)).chain(flat(dqd)).chain(flat(minv)).collect()
        },
        doc: "Forward dynamics and its exact partial derivatives: `(q̈, ∂q̈/∂q, ∂q̈/∂q̇, ∂q̈/∂τ = M⁻¹)`, with \
              `[i][j] = ∂q̈_i/∂x_j`, by Carpentier and Mansard's identity `∂q̈/∂(q, q̇) = −M⁻¹ ∂τ/∂(q, q̇)` at the computed `q̈`.",
    }
    MassMatrixInverse {
        name: "mass_matrix_inverse",
        args: [q],
        shape: square,
        default: true,
        inverts_mass_matrix: true,
        available: always,
        recursion: |mb, a| flat(algo::root::mass_matrix_inverse(mb, a[0])),
        doc: "The inverse mass matrix `M(q)⁻¹` (1/(kg·m²)), exactly symmetric: one pivot-free LDLᵀ \
              factorisation of `M`, then one solve per unit vector.",
    }
    CoriolisMatrix {
        name: "coriolis_matrix",
        args: [q, qd],
        shape: square,
        default: true,
        available: always,
        recursion: |mb, a| flat(algo::root::coriolis_matrix(mb, a[0], a[1])),
        doc: "The Coriolis matrix `C(q, q̇)` (N·m·s/rad) from the Christoffel symbols of the first kind, \
              `C_ij = Σ_k ½ (∂M_ij/∂q_k + ∂M_ik/∂q_j − ∂M_jk/∂q_i) q̇_k`: `C q̇ = b − g` and `Ṁ = C + Cᵀ`.",
    }
    JacobianDot {
        name: "jacobian_dot",
        args: [q, qd],
        shape: |mb| matrix(6, mb.nv()),
        default: true,
        available: always,
        recursion: |mb, a| flat(algo::root::jacobian_dot(mb, a[0], a[1])),
        doc: "The time derivative `J̇(q, q̇) = Σ_k ∂J/∂q_k q̇_k` of `jacobian` along `q̇` (same point, axes and rows \
              `[v; ω]`; m/s and rad/s per unit joint rate, per second).",
    }
    JacobianDotQd {
        name: "jacobian_dot_qd",
        args: [q, qd],
        shape: |_| Returns::One(Shape::Vector(6)),
        default: true,
        available: always,
        recursion: |mb, a| algo::root::jacobian_dot_qd(mb, a[0], a[1]).to_vec(),
        doc: "`J̇ q̇`: the tip's classical acceleration at `q̈ = 0`, base axes: `[p̈; ω̇]` of the tip origin \
              (m/s², rad/s²). Operational-space control uses `ẍ = J q̈ + J̇ q̇`.",
    }
    AllTerms {
        name: "all_terms",
        args: [q, qd],
        shape: |mb| {
            let n = mb.nv();
            Returns::Struct {
            name: "AllTerms",
            fields: vec![
                ("forward_kinematics", Shape::Matrix(4, 4)),
                ("jacobian", Shape::Matrix(6, n)),
                ("jacobian_dot_qd", Shape::Vector(6)),
                ("mass_matrix", Shape::Matrix(n, n)),
                ("bias", Shape::Vector(n)),
                ("gravity", Shape::Vector(n)),
            ],
        }},
        default: true,
        available: always,
        recursion: |mb, a| {
            let t = algo::all_terms(mb, a[0], a[1]);
            flat(t.forward_kinematics)
                .into_iter()
                .chain(flat(t.jacobian))
                .chain(t.jacobian_dot_qd)
                .chain(flat(t.mass_matrix))
                .chain(t.bias)
                .chain(t.gravity)
                .collect()
        },
        doc: "Everything a computed-torque or operational-space controller needs at one tick, from one trace \
              (each angle's sine and cosine once, subexpressions shared): `forward_kinematics`, `jacobian`, \
              `jacobian_dot_qd`, `mass_matrix`, `bias` and `gravity` of `(q, q̇)`.",
    }
    Regressor {
        name: "regressor",
        args: [q, qd, qdd],
        shape: |mb| matrix(mb.dof(), 10 * mb.dof()),
        default: true,
        recursion: |mb, a| flat(algo::regressor(mb, a[0], a[1], a[2])),
        doc: "The joint-torque regressor `Y(q, q̇, q̈)`: `τ = Y π` for the standard inertial parameters `π` \
              (`PARAMETERS` gives `torques` without friction and armature; any other `π` by linearity), ten per body \
              `[m, m·cx, m·cy, m·cz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz]` (kg, kg·m, kg·m²) about the origin of the link's \
              frame, in its axes. Rows: joints; columns: `10 · body + k`.",
    }
    BaseRegressor {
        name: "base_regressor",
        args: [q, qd, qdd],
        shape: |mb| matrix(mb.dof(), BaseParameters::of(mb).len()),
        default: true,
        recursion: |mb, a| {
            let base = BaseParameters::of(mb);
            algo::regressor(mb, a[0], a[1], a[2]).iter().flat_map(|row| base.columns(row)).collect()
        },
        doc: "The base regressor `Y_b(q, q̇, q̈)`, the `NUM_BASE_PARAMETERS` independent columns of `regressor`: \
              `τ = Y_b · base_parameters_of(π)` for every `π` (`BASE_PARAMETERS` for the model's own).",
    }
    BaseParametersOf {
        name: "base_parameters_of",
        args: [pi],
        shape: |mb| Returns::One(Shape::Vector(BaseParameters::of(mb).len())),
        default: true,
        recursion: |mb, a| BaseParameters::of(mb).project(a[0]),
        doc: "The base parameters `π_B = K π` of standard parameters `pi` (ten per body, as `regressor` takes \
              them): each the combination `BASE_PARAMETER_NAMES` names. Equal base parameters give equal torques.",
    }
    TorquesWithPayload {
        name: "torques_with_payload",
        args: [q, qd, qdd, payload],
        shape: vector,
        default: true,
        recursion: |mb, a| algo::torques_with_payload(mb, a[0], a[1], a[2], a[3]),
        doc: "`torques` with a rigid payload at the tip: `payload` is its ten parameters `[m, m·cx, m·cy, m·cz, \
              Ixx, Ixy, Ixz, Iyy, Iyz, Izz]` (kg, kg·m, kg·m²) in the tip frame, about its origin. A zero payload \
              gives `torques`.",
    }
    GravityWithPayload {
        name: "gravity_with_payload",
        args: [q, payload],
        shape: vector,
        default: true,
        recursion: |mb, a| algo::gravity_with_payload(mb, a[0], a[1]),
        doc: "`gravity` with a rigid payload at the tip (ten parameters in the tip frame, as `torques_with_payload`).",
    }
    MassMatrixWithPayload {
        name: "mass_matrix_with_payload",
        args: [q, payload],
        shape: square,
        default: true,
        recursion: |mb, a| flat(algo::mass_matrix_with_payload(mb, a[0], a[1])),
        doc: "`mass_matrix` with a rigid payload at the tip (ten parameters in the tip frame, as `torques_with_payload`).",
    }
    BiasWithPayload {
        name: "bias_with_payload",
        args: [q, qd, payload],
        shape: vector,
        default: true,
        recursion: |mb, a| algo::bias_with_payload(mb, a[0], a[1], a[2]),
        doc: "`bias` with a rigid payload at the tip (ten parameters in the tip frame, as `torques_with_payload`).",
    }
    ForwardDynamicsWithPayload {
        name: "forward_dynamics_with_payload",
        args: [q, qd, tau, payload],
        shape: vector,
        default: true,
        inverts_mass_matrix: true,
        recursion: |mb, a| algo::forward_dynamics_with_payload(mb, a[0], a[1], a[2], a[3]),
        doc: "`forward_dynamics` with a rigid payload at the tip (ten parameters in the tip frame, as \
              `torques_with_payload`): `q̈ = M_p(q)⁻¹ (τ − b_p(q, q̇))`.",
    }
    TaskSpaceInertia {
        name: "task_space_inertia",
        args: [q],
        shape: |_| matrix(6, 6),
        default: true,
        inverts_mass_matrix: true,
        batch: true,
        available: |mb| fixed_base(mb) && algo::manipulability::full_task_rank(mb),
        recursion: |mb, a| flat(algo::task_space_inertia(mb, a[0])),
        doc: "The task-space (operational-space) inertia at the tip, `Λ(q) = (J M⁻¹ Jᵀ)⁻¹` (Khatib 1987), in \
              `jacobian`'s point, axes and rows `[v; ω]`: kg in the force rows of linear motion, kg·m² in the \
              moment rows, kg·m across; exactly symmetric. One pivot-free LDLᵀ of `M`, `Y = L⁻¹ Jᵀ`, \
              `Λ⁻¹ = Yᵀ D⁻¹ Y`, one LDLᵀ of the 6×6 `Λ⁻¹`. Infinite or NaN at a singular pose, inaccurate near \
              one (error about `1e-16 / (σ_min/σ_max)²` of the scaled Jacobian, see `manipulability`): use \
              `task_space_inertia_damped` there. Only for arms whose tip Jacobian has rank 6.",
    }
    TaskSpaceInertiaDamped {
        name: "task_space_inertia_damped",
        args: [q, lambda],
        shape: |_| matrix(6, 6),
        default: true,
        inverts_mass_matrix: true,
        recursion: |mb, a| flat(algo::task_space_inertia_damped(mb, a[0], &a[1][0])),
        doc: "The damped task-space inertia `(J M⁻¹ Jᵀ + λ² I)⁻¹` at the tip (units as `task_space_inertia`; \
              `λ²` in the units of `J M⁻¹ Jᵀ`, 1/kg, 1/(kg·m²)): symmetric positive definite, so finite, for \
              every `lambda ≠ 0`, at singular poses and for arms of fewer than six joints too; `lambda = 0` gives \
              `task_space_inertia`.",
    }
    TaskSpaceTerms {
        name: "task_space_terms",
        args: [q, qd],
        shape: |mb| {
            let n = mb.dof();
            Returns::Struct {
            name: "TaskSpaceTerms",
            fields: vec![
                ("inertia", Shape::Matrix(6, 6)),
                ("bias", Shape::Vector(6)),
                ("gravity", Shape::Vector(6)),
                ("dynamically_consistent_inverse", Shape::Matrix(n, 6)),
                ("nullspace_projector", Shape::Matrix(n, n)),
                ("jacobian", Shape::Matrix(6, n)),
            ],
        }},
        default: true,
        inverts_mass_matrix: true,
        available: |mb| fixed_base(mb) && algo::manipulability::full_task_rank(mb),
        recursion: |mb, a| {
            let t = algo::task_space_terms(mb, a[0], a[1]);
            flat(t.inertia)
                .into_iter()
                .chain(t.bias)
                .chain(t.gravity)
                .chain(flat(t.dynamically_consistent_inverse))
                .chain(flat(t.nullspace_projector))
                .chain(flat(t.jacobian))
                .collect()
        },
        doc: "Everything an operational-space or Cartesian impedance controller needs at one tick (Khatib 1987), \
              from one trace with `all_terms`' work and one LDLᵀ of `M`: `inertia` `Λ = (J M⁻¹ Jᵀ)⁻¹` (as \
              `task_space_inertia`); `bias` `Λ (J M⁻¹ b − J̇ q̇)` (N, N·m; `b` as `bias` returns it, friction \
              included); `gravity` `Λ J M⁻¹ g` (N, N·m); `dynamically_consistent_inverse` `J̄ = M⁻¹ Jᵀ Λ` \
              (N×6, `J J̄ = I`); `nullspace_projector` `I − Jᵀ J̄ᵀ` (N×N); `jacobian` `J`. Then \
              `τ = Jᵀ F + nullspace_projector · τ₀` gives the tip the acceleration of `F` whatever `τ₀`.",
    }
    Manipulability {
        name: "manipulability",
        args: [q],
        shape: |_| Returns::Tuple(vec![Shape::Scalar, Shape::Scalar]),
        default: true,
        available: |mb| fixed_base(mb) && algo::manipulability::full_task_rank(mb),
        recursion: |mb, a| {
            let (w, ratio) = algo::manipulability(mb, a[0]);
            vec![w, ratio]
        },
        doc: "How far the tip is from a singular pose: `(w, σ_min/σ_max)`, Yoshikawa's `w = √det(J Jᵀ)` (m³) \
              and the inverse condition number of the scaled Jacobian `diag(I₃/L, I₃) · J`, `L` the arm's reach \
              (the sum of its link lengths, m), so that it does not depend on the unit of length: 1 at an \
              isotropic pose, 0 at a singular one. From the eigenvalues of the 6×6 scaled `J Jᵀ` by a fixed six \
              cyclic Jacobi sweeps, branch-free: eigenvalues to 1e-13 of the largest.",
    }
    InverseKinematics {
        name: "inverse_kinematics",
        args: [pose],
        shape: |mb| Returns::Tuple(vec![Shape::Matrix(ik::SLOTS, mb.dof()), Shape::Vector(ik::SLOTS)]),
        default: false,
        available: |mb| fixed_base(mb) && ik::classify(mb).geometry().is_some(),
        recursion: |mb, a| match ik::classify(mb).geometry() {
            Some(geometry) => ik::closed_form(geometry, a[0]),
            None => Vec::new(),
        },
        doc: "Inverse kinematics in closed form: every joint vector that puts the tip at `pose` (the tip frame in \
              the base frame, as `forward_kinematics` returns it: row-major, rotation and translation in m), one \
              fixed branch per slot, from the arm's geometry classified at generation time (`IK_FAMILY`).",
    }
    KaneTorques {
        name: "kane_torques",
        args: [q, qd, qdd],
        shape: vector,
        default: false,
        recursion: |mb, a| algo::kane(mb, a[0], a[1], a[2]),
        doc: "Inverse dynamics: the joint torques `τ = M(q) q̈ + C(q, q̇) q̇ + g(q)` (N·m; N for prismatic joints) \
              that produce accelerations `qdd` (rad/s²) at positions `q` (rad) and velocities `qd` (rad/s).",
    }
    FramePlacements {
        name: "frame_placements",
        args: [q],
        shape: |mb| Returns::One(Shape::Stack(frames(mb), 4, 4)),
        default: false,
        available: has_frames,
        recursion: |mb, a| algo::frame_placements(mb, a[0]).into_iter().flat_map(flat).collect(),
        doc: "The pose of each frame of `FRAME_NAMES` (`--frames`, `Config::frames`) in the base frame (in the \
              world for a floating base), in that order, each as `forward_kinematics` returns the tip's: a \
              row-major homogeneous matrix (rotation; translation in m). `q` in rad (m for prismatic joints).",
    }
    FrameJacobians {
        name: "frame_jacobians",
        args: [q],
        shape: |mb| Returns::One(Shape::Stack(frames(mb), 6, algo::frames::jacobian_columns(mb))),
        default: false,
        available: has_frames,
        recursion: |mb, a| algo::frame_jacobians(mb, a[0]).into_iter().flat_map(flat).collect(),
        doc: "The geometric Jacobian of each frame of `FRAME_NAMES`, in that order, with `jacobian`'s convention: \
              rows `[v; ω]` (m/s, rad/s per unit joint rate), origin at the frame's origin, base-frame axes; zero \
              columns for the joints that do not move the frame (all zero for a link fixed to the base). For a \
              floating base: world axes, `NV` columns, the base twist's six (in base axes) first.",
    }
    FrameJacobiansDotV {
        name: "frame_jacobians_dot_v",
        args: [q, qd],
        shape: |mb| matrix(frames(mb), 6),
        default: false,
        available: has_frames,
        recursion: |mb, a| algo::frame_jacobians_dot_v(mb, a[0], a[1]).into_iter().flatten().collect(),
        doc: "`J̇ q̇` of each frame of `FRAME_NAMES`, in that order, as `jacobian_dot_qd` gives the tip's: the \
              classical acceleration `[p̈; ω̇]` of the frame's origin at `q̈ = 0`, base axes (world axes for a \
              floating base), without gravity (m/s², rad/s²), so that `[p̈; ω̇] = J q̈ + J̇ q̇` with `J` from \
              `frame_jacobians`.",
    }
    Integrate {
        name: "integrate",
        args: [q, qd, dt],
        shape: |mb| Returns::One(Shape::Vector(if mb.is_floating() { mb.nq() } else { 0 })),
        default: false,
        available: floating_base,
        recursion: |mb, a| match mb.is_floating() {
            true => algo::floating::integrate(a[0], a[1], &a[2][0]),
            false => Vec::new(),
        },
        doc: "A floating base's configuration after moving with the velocity `qd` for `dt` seconds, Pinocchio's \
              integrate of `v·dt`: the base pose `q[..7]` (position in the world, m; quaternion `[qx, qy, qz, qw]`) \
              composed on the right with the SE(3) exponential of the base twist `qd[..6]` (`[v; ω]` in base axes, \
              m/s, rad/s) times `dt`, the joints `q + q̇ dt`. The quaternion keeps the norm it had (no renormalisation). \
              Branch-free, exact at `ω = 0`.",
    }
    Difference {
        name: "difference",
        args: [q0, q1],
        shape: |mb| Returns::One(Shape::Vector(if mb.is_floating() { mb.nv() } else { 0 })),
        default: false,
        available: floating_base,
        recursion: |mb, a| match mb.is_floating() {
            true => algo::floating::difference(a[0], a[1]),
            false => Vec::new(),
        },
        doc: "The velocity that `integrate` over unit time takes from `q0` to `q1`, Pinocchio's difference: the \
              SE(3) logarithm of `M(q0)⁻¹ M(q1)` (the base twist `[v; ω]` in the base axes of `q0`, m, rad, rotation \
              angle in `[0, π]`), then the joints `q1 − q0`. Branch-free, exact at `q0 = q1`.",
    }
    CenterOfMass {
        name: "center_of_mass",
        args: [q],
        shape: |_| Returns::One(Shape::Vector(3)),
        default: false,
        batch: true,
        available: algo::centroidal::has_mass,
        recursion: |mb, a| algo::centroidal::center_of_mass(mb, a[0]).to_vec(),
        doc: "The centre of mass `c(q)` (m) in the world (for a fixed base the base frame, its base link not counted).",
    }
    CenterOfMassJacobian {
        name: "center_of_mass_jacobian",
        args: [q],
        shape: |mb| matrix(3, mb.nv()),
        default: false,
        available: algo::centroidal::has_mass,
        recursion: |mb, a| flat(algo::centroidal::center_of_mass_jacobian(mb, a[0])),
        doc: "The centre of mass's Jacobian `J_com(q)`, `ċ = J_com q̇` (m/s per unit rate), world axes.",
    }
    CentroidalMomentumMatrix {
        name: "centroidal_momentum_matrix",
        args: [q],
        shape: |mb| matrix(6, mb.nv()),
        default: false,
        batch: true,
        available: algo::centroidal::has_mass,
        recursion: |mb, a| flat(algo::centroidal::centroidal_momentum_matrix(mb, a[0])),
        doc: "The centroidal momentum matrix `A_G(q)` (Orin, Goswami & Lee 2013; Pinocchio's `ccrba`): \
              `h_G = A_G q̇ = [m ċ; k_G]` (kg·m/s, kg·m²/s), world axes, about the centre of mass.",
    }
    CentroidalMomentumMatrixDotV {
        name: "centroidal_momentum_matrix_dot_v",
        args: [q, qd],
        shape: |_| Returns::One(Shape::Vector(6)),
        default: false,
        available: algo::centroidal::has_mass,
        recursion: |mb, a| algo::centroidal::centroidal_momentum_matrix_dot_v(mb, a[0], a[1]).to_vec(),
        doc: "`Ȧ_G q̇` (N, N·m), world axes about the centre of mass: `ḣ_G = A_G q̈ + Ȧ_G q̇`.",
    }
    ContactDynamics {
        name: "contact_dynamics",
        args: [q, qd, tau],
        shape: |mb| {
            let [nv, c] = algo::contact::sizes(mb);
            Returns::Tuple(vec![Shape::Vector(nv), Shape::Matrix(c, 3)])
        },
        default: false,
        inverts_mass_matrix: true,
        available: |mb| !mb.contacts.is_empty(),
        recursion: |mb, a| algo::contact::outputs(mb, a[0], a[1], a[2]),
        doc: "Forward dynamics with point contacts at `CONTACT_NAMES` (`--contacts`, `Config::contacts`): `(v̇, f)`, \
              the accelerations (layout of `qd`) and each contact's force on the robot (world axes, N), solving \
              `M v̇ + b = Sᵀ τ + J_cᵀ f` and `J_c v̇ + J̇_c v = −K_d J_c v` (`K_d = BAUMGARTE_KD`, 1/s), as \
              Pinocchio's forwardDynamics with the stacked contact Jacobian: LDLᵀ of `M`, then of `J_c M⁻¹ J_cᵀ`.",
    }
    ImpulseDynamics {
        name: "impulse_dynamics",
        args: [q, qd],
        shape: |mb| {
            let [nv, c] = algo::contact::sizes(mb);
            Returns::Tuple(vec![Shape::Vector(nv), Shape::Matrix(c, 3)])
        },
        default: false,
        inverts_mass_matrix: true,
        available: |mb| !mb.contacts.is_empty(),
        recursion: |mb, a| algo::contact::impulse_outputs(mb, a[0], a[1]),
        doc: "A landing at `CONTACT_NAMES`: `(v⁺, Λ)`, the velocity just after the contacts close in a perfectly \
              inelastic impact (layout of `qd`) and each contact's impulse on the robot (world axes, N·s), solving \
              `M (v⁺ − q̇) = J_cᵀ Λ` and `J_c v⁺ = 0` with `contact_dynamics`' factorisation, as Pinocchio's \
              impulseDynamics with restitution 0.",
    }
}
