// Pinocchio timings for the UR10 (robots/ur10.urdf), single-threaded.
//
// Every algorithm is instantiated from Pinocchio's headers in this
// translation unit (PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION is NOT defined),
// so it is compiled with this file's flags (-O3, with or without
// -march=native). Only URDF parsing goes through the wheel's shared
// libraries (loader.cpp).
//
// Each row: 21 repeats of 100000 calls, median ns per call; the minimum is
// printed too. Inputs and outputs pass through an empty asm barrier every
// call so nothing is hoisted or dropped.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "pinocchio/multibody.hpp"
#include "pinocchio/algorithm/aba.hpp"
#include "pinocchio/algorithm/aba-derivatives.hpp"
#include "pinocchio/algorithm/crba.hpp"
#include "pinocchio/algorithm/frames.hpp"
#include "pinocchio/algorithm/jacobian.hpp"
#include "pinocchio/algorithm/kinematics.hpp"
#include "pinocchio/algorithm/regressor.hpp"
#include "pinocchio/algorithm/rnea.hpp"
#include "pinocchio/algorithm/rnea-derivatives.hpp"
#include "pinocchio/serialization.hpp"

#include "bench.hpp"
#include "task_space.hpp"

std::string load_urdf_as_text(const std::string & path); // loader.cpp

using namespace pinocchio;

// ---- kanegen's parameter convention (for comparing the regressors) ----
//
// Pinocchio: pi_i = model.inertias[i].toDynamicParameters()
//   = [m, m cx, m cy, m cz, Ixx, Ixy, Iyy, Ixz, Iyz, Izz], about the origin of
//   joint frame i (the URDF child link frame), in its axes.
// kanegen:   [m, m cx, m cy, m cz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz], about the
//   origin of standard D-H frame i (at the link's far end), in its axes.
// Both take inertia tensor elements (Ixy = -sum m x y).

typedef Eigen::Matrix<double, 10, 1> Vector10;
static constexpr double kPi = 3.14159265358979323846;

// Swaps Iyy and Ixz: Pinocchio's order <-> kanegen's (its own inverse).
static Vector10 swap_order(Vector10 v)
{
  std::swap(v[6], v[7]);
  return v;
}

// One body's parameters (kanegen order, about the origin of frame B, in B's
// axes) re-expressed about the origin of frame A in A's axes, with aMb =
// (R, p) the placement of B in A. With r_A = R r_B + p:
//   m' = m,  h' = R h + m p,
//   I' = R I R^T - S(Rh) S(p) - S(p) S(Rh) - m S(p)^2   (S = cross-product matrix).
// Linear in the ten parameters.
static Vector10 reexpress(const SE3 & aMb, const Vector10 & pi)
{
  const double m = pi[0];
  Eigen::Matrix3d I;
  I << pi[4], pi[5], pi[6], pi[5], pi[7], pi[8], pi[6], pi[8], pi[9];
  const Eigen::Matrix3d & R = aMb.rotation();
  const Eigen::Vector3d Rh = R * pi.segment<3>(1);
  const Eigen::Matrix3d Sp = skew(aMb.translation()), Sh = skew(Rh);
  const Eigen::Matrix3d J = R * I * R.transpose() - Sh * Sp - Sp * Sh - m * Sp * Sp;
  Vector10 out;
  out << m, Rh + m * aMb.translation(), J(0, 0), J(0, 1), J(0, 2), J(1, 1), J(1, 2), J(2, 2);
  return out;
}

// The standard D-H table of robots/ur10.toml (kanegen's Robot::ur10()),
// theta offsets all zero: A_i = Rot_z(q_i) Trans_z(d_i) Trans_x(a_i) Rot_x(alpha_i).
static const double DH_A[6] = {0.0, -0.612, -0.5723, 0.0, 0.0, 0.0};
static const double DH_D[6] = {0.1273, 0.0, 0.0, 0.163941, 0.1157, 0.0922};
static const double DH_ALPHA[6] = {kPi / 2, 0.0, 0.0, kPi / 2, -kPi / 2, 0.0};

// Placement of D-H frame i in Pinocchio's joint frame i, i = 1..6, from the
// forward kinematics at q. Pinocchio's world (the URDF's base_link) is
// kanegen's D-H base frame turned by pi about z.
static std::vector<SE3> dh_in_joint_frames(const Model & model, Data & data, const Eigen::VectorXd & q)
{
  forwardKinematics(model, data, q);
  SE3 oMdh(Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ()).toRotationMatrix(), Eigen::Vector3d::Zero());
  std::vector<SE3> jMdh;
  for (int i = 0; i < 6; ++i)
  {
    const SE3 A = SE3(Eigen::AngleAxisd(q[i], Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                      Eigen::Vector3d(0., 0., DH_D[i]))
                  * SE3(Eigen::AngleAxisd(DH_ALPHA[i], Eigen::Vector3d::UnitX()).toRotationMatrix(),
                        Eigen::Vector3d(DH_A[i], 0., 0.));
    oMdh = oMdh * A;
    jMdh.push_back(data.oMi[i + 1].actInv(oMdh));
  }
  return jMdh;
}

int main(int argc, char ** argv)
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: %s path/to/ur10.urdf [repeats] [iters]\n", argv[0]);
    return 2;
  }
  if (argc > 2)
    g_repeats = std::atoi(argv[2]);
  if (argc > 3)
    g_iters = std::atol(argv[3]);

  Model model;
  model.loadFromString(load_urdf_as_text(argv[1]));
  model.gravity.linear(Eigen::Vector3d(0., 0., -9.81));
  Data data(model);
  const FrameIndex tool0 = model.getFrameId("tool0");

  std::printf("model: nq=%d nv=%d njoints=%d nframes=%d; tool0 frame id %zu, parent joint %s\n",
              model.nq, model.nv, model.njoints, model.nframes, (size_t)tool0,
              model.names[model.frames[tool0].parentJoint].c_str());
  for (JointIndex j = 1; j < (JointIndex)model.njoints; ++j)
    std::printf("  joint %zu %-22s %s\n", (size_t)j, model.names[j].c_str(),
                model.joints[j].shortname().c_str());
  std::printf("EIGEN_MAX_STATIC_ALIGN_BYTES=%d  EIGEN_VECTORIZE_AVX512=%d  EIGEN_VECTORIZE_AVX=%d\n",
              EIGEN_MAX_STATIC_ALIGN_BYTES,
#ifdef EIGEN_VECTORIZE_AVX512
              1,
#else
              0,
#endif
#ifdef EIGEN_VECTORIZE_AVX
              1
#else
              0
#endif
  );

  Eigen::VectorXd q(6), qd(6), qdd(6), tau(6), zero = Eigen::VectorXd::Zero(6);
  q << 0.3, -1.1, 1.4, -0.7, 0.9, 0.2;
  qd << 0.5, -0.4, 0.8, 1.2, -0.9, 1.5;
  qdd << 1.0, -2.0, 3.0, -1.5, 2.5, -3.0;
  tau << 20., -80., -30., 5., 2., 1.;

  // ---- results at the state (for checking the model against kanegen) ----
  print_vec("rnea(q,qd,qdd)", rnea(model, data, q, qd, qdd));
  print_vec("rnea(q,0,0) = g(q)", rnea(model, data, q, zero, zero));
  print_vec("rnea(q,qd,0) = C qd + g", rnea(model, data, q, qd, zero));
  print_vec("aba(q,qd,tau)", aba(model, data, q, qd, tau));
  {
    Eigen::VectorXd t = rnea(model, data, q, qd, qdd);
    Eigen::VectorXd a = aba(model, data, q, qd, t);
    std::printf("check |aba(rnea(qdd)) - qdd|_inf = %.3e\n", (a - qdd).lpNorm<Eigen::Infinity>());
  }
  crba(model, data, q);
  data.M.triangularView<Eigen::StrictlyLower>() = data.M.transpose().triangularView<Eigen::StrictlyLower>();
  std::printf("M(q) diag                    [");
  for (int i = 0; i < 6; ++i)
    std::printf("%s% .12e", i ? ", " : "", data.M(i, i));
  std::printf("]\n");
  forwardKinematics(model, data, q);
  const SE3 & oMf = updateFramePlacement(model, data, tool0);
  std::printf("tool0 translation            [% .12e, % .12e, % .12e]\n", oMf.translation()[0],
              oMf.translation()[1], oMf.translation()[2]);
  forwardKinematics(model, data, q, qd, zero);
  Motion acc = getFrameClassicalAcceleration(model, data, tool0, LOCAL_WORLD_ALIGNED);
  print_vec("tool0 classical acc (lin,ang)", acc.toVector());

  // ---- joint torque regressor: tau = Y(q, qd, qdd) pi ----
  {
    const Eigen::Index nb = model.njoints - 1;
    Eigen::VectorXd pi(10 * nb);
    for (JointIndex j = 1; j < (JointIndex)model.njoints; ++j)
      pi.segment<10>(10 * (j - 1)) = model.inertias[j].toDynamicParameters();
    const Eigen::MatrixXd Y = computeJointTorqueRegressor(model, data, q, qd, qdd);
    const Eigen::VectorXd t = rnea(model, data, q, qd, qdd);
    std::printf("regressor Y: %ld x %ld, |Y|_F = %.12e\n", (long)Y.rows(), (long)Y.cols(), Y.norm());
    std::printf("check |Y pi - rnea(q,qd,qdd)|_inf = %.3e  (pi = inertias[1..6].toDynamicParameters())\n",
                (Y * pi - t).lpNorm<Eigen::Infinity>());
    print_row("Y row 1 (Pinocchio order)", Y, 0);

    // The same regressor in kanegen's convention: Y_kg = Y T, T block
    // diagonal, T_i pi_kg_i = pi_i (re-expressed in joint frame i, reordered).
    const std::vector<SE3> jMdh = dh_in_joint_frames(model, data, q);
    const std::vector<SE3> jMdh0 = dh_in_joint_frames(model, data, zero);
    double drift = 0.;
    for (Eigen::Index i = 0; i < nb; ++i)
      drift = std::max(drift, (jMdh[i].toHomogeneousMatrix() - jMdh0[i].toHomogeneousMatrix())
                                .lpNorm<Eigen::Infinity>());
    std::printf("check D-H frame i in joint frame i constant, q vs 0: max diff %.3e\n", drift);
    Eigen::MatrixXd Ykg(Y.rows(), Y.cols());
    Eigen::VectorXd pikg(10 * nb);
    for (Eigen::Index i = 0; i < nb; ++i)
    {
      for (int k = 0; k < 10; ++k)
        Ykg.col(10 * i + k) =
          Y.middleCols<10>(10 * i) * swap_order(reexpress(jMdh[i], Vector10::Unit(k)));
      pikg.segment<10>(10 * i) = reexpress(jMdh[i].inverse(), swap_order(pi.segment<10>(10 * i)));
    }
    std::printf("kanegen convention: |Y_kg|_F = %.12e\n", Ykg.norm());
    std::printf("check |Y_kg pi_kg - rnea(q,qd,qdd)|_inf = %.3e\n", (Ykg * pikg - t).lpNorm<Eigen::Infinity>());
    print_vec("pi_kg (D-H frames)", pikg);
    print_row("Y_kg row 1", Ykg, 0);
  }
  // ---- task space (issue 22): routes A, B, C against each other ----
  task_space::check(model, data, tool0, q, qd);
  std::fflush(stdout);

  // ---- timings ----
  Data::Matrix6x dJ = Data::Matrix6x::Zero(6, model.nv);
  escape(&model);
  escape(&data);
  escape(q.data());
  escape(qd.data());
  escape(qdd.data());
  escape(tau.data());
  escape(zero.data());

  bench("rnea", [&] { escape(rnea(model, data, q, qd, qdd).data()); });
  bench("crba (upper triangle only)", [&] { escape(crba(model, data, q).data()); });
  bench("crba + symmetrise", [&] {
    crba(model, data, q);
    data.M.triangularView<Eigen::StrictlyLower>() =
      data.M.transpose().triangularView<Eigen::StrictlyLower>();
    escape(data.M.data());
  });
  bench("aba (default Convention::LOCAL)", [&] { escape(aba(model, data, q, qd, tau).data()); });
  bench("forwardKinematics(q) + updateFramePlacement(tool0)", [&] {
    forwardKinematics(model, data, q);
    escape(&updateFramePlacement(model, data, tool0));
  });
  bench("computeRNEADerivatives", [&] {
    computeRNEADerivatives(model, data, q, qd, qdd);
    escape(data.dtau_dq.data());
    escape(data.dtau_dv.data());
  });
  bench("computeABADerivatives", [&] {
    computeABADerivatives(model, data, q, qd, tau);
    escape(data.ddq_dq.data());
    escape(data.ddq_dv.data());
  });
  bench("computeCoriolisMatrix", [&] { escape(computeCoriolisMatrix(model, data, q, qd).data()); });
  bench("computeMinverse (upper triangle)", [&] { escape(computeMinverse(model, data, q).data()); });
  bench("computeJointJacobiansTimeVariation + getFrameJacobianTimeVariation(tool0, LWA)", [&] {
    computeJointJacobiansTimeVariation(model, data, q, qd);
    getFrameJacobianTimeVariation(model, data, tool0, LOCAL_WORLD_ALIGNED, dJ);
    escape(dJ.data());
  });
  bench("forwardKinematics(q, qd, 0) + getFrameClassicalAcceleration(tool0, LWA)", [&] {
    forwardKinematics(model, data, q, qd, zero);
    Motion a = getFrameClassicalAcceleration(model, data, tool0, LOCAL_WORLD_ALIGNED);
    escape(&a);
  });
  bench("computeJointTorqueRegressor", [&] {
    escape(computeJointTorqueRegressor(model, data, q, qd, qdd).data());
  });
  task_space::benches(model, data, tool0, q, qd);
  return 0;
}
