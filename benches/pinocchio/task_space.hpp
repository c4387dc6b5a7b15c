// Task-space (operational-space) dynamics of the tip frame with Pinocchio:
// the reference points of issue 22's Speed section, checked against each
// other and printed for kanegen_check.rs.
//
// Every quantity is at the tip frame's origin, in the world (URDF base_link)
// axes, rows [v; w] (LOCAL_WORLD_ALIGNED), the point, axes and row order of
// kanegen's `jacobian` apart from the base frame's turn by pi about z.
//
//   Lambda  = (J M^-1 J^T)^-1                     task-space inertia (kg, kg m, kg m^2)
//   Jbar    = M^-1 J^T Lambda                     dynamically consistent inverse (N x 6)
//   P       = I - J^T Jbar^T                      nullspace projector (N x N)
//   bias    = Lambda (J M^-1 b - Jdot qd)         b = C(q, qd) qd + g(q) (N, N m)
//   gravity = Lambda J M^-1 g                     (N, N m)
#pragma once

#include <cstdio>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>

// RigidConstraintModel and computeDelassusMatrix are marked "the API will
// change" in 4.1 (a deprecation attribute): quiet about it here.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
#include "pinocchio/multibody.hpp"
#include "pinocchio/algorithm/aba.hpp"
#include "pinocchio/algorithm/constraint-cholesky.hpp"
#include "pinocchio/algorithm/crba.hpp"
#include "pinocchio/algorithm/delassus.hpp"
#include "pinocchio/algorithm/frames.hpp"
#include "pinocchio/algorithm/kinematics.hpp"
#include "pinocchio/algorithm/rnea.hpp"

#include "bench.hpp"

namespace task_space
{
  using namespace pinocchio;
  typedef Eigen::Matrix<double, 6, 6> Matrix6;
  typedef Eigen::Matrix<double, 6, 1> Vector6;
  typedef Eigen::Matrix<double, Eigen::Dynamic, 6> MatrixX6;

  // Route A, what a user writes: M^-1 by computeMinverse (lower triangle
  // filled in), the frame Jacobian, the two products and a 6x6 LLT inverse.
  // All outputs preallocated; no allocation per call.
  struct RouteA
  {
    Data::Matrix6x J, JMinv;
    Matrix6 Linv, Lambda;
    Eigen::LLT<Matrix6> llt;
    MatrixX6 Jbar;
    Eigen::MatrixXd P;
    Eigen::VectorXd b, g, zero;
    Vector6 jdqd, tmp, bias, gravity;

    explicit RouteA(const Model & model)
    : J(Data::Matrix6x::Zero(6, model.nv))
    , JMinv(6, model.nv)
    , Jbar(model.nv, 6)
    , P(model.nv, model.nv)
    , b(model.nv)
    , g(model.nv)
    , zero(Eigen::VectorXd::Zero(model.nv))
    {
    }

    void inertia(const Model & model, Data & data, const Eigen::VectorXd & q, FrameIndex tip)
    {
      computeMinverse(model, data, q);
      data.Minv.triangularView<Eigen::StrictlyLower>() =
        data.Minv.transpose().triangularView<Eigen::StrictlyLower>();
      computeFrameJacobian(model, data, q, tip, LOCAL_WORLD_ALIGNED, J);
      JMinv.noalias() = J * data.Minv;
      Linv.noalias() = JMinv * J.transpose();
      llt.compute(Linv);
      Lambda.setIdentity();
      llt.solveInPlace(Lambda);
    }

    // The full task_space_terms set (and J).
    void terms(
      const Model & model, Data & data, const Eigen::VectorXd & q, const Eigen::VectorXd & qd, FrameIndex tip)
    {
      inertia(model, data, q, tip);
      b = nonLinearEffects(model, data, q, qd);
      g = computeGeneralizedGravity(model, data, q);
      forwardKinematics(model, data, q, qd, zero);
      jdqd = getFrameClassicalAcceleration(model, data, tip, LOCAL_WORLD_ALIGNED).toVector();
      Jbar.noalias() = JMinv.transpose() * Lambda; // M^-1 symmetric
      P.setIdentity();
      P.noalias() -= J.transpose() * Jbar.transpose();
      tmp.noalias() = JMinv * b;
      tmp -= jdqd;
      bias.noalias() = Lambda * tmp;
      gravity.noalias() = Jbar.transpose() * g; // = Lambda J M^-1 g
    }
  };

  // Route B: a 6-D rigid constraint at the tip (LOCAL_WORLD_ALIGNED) and
  // Pinocchio 4's ConstraintCholeskyDecomposition (3.x's
  // ContactCholeskyDecomposition, a deprecated alias in 4.1) of the KKT
  // matrix [[0, J], [J^T, M]]: Lambda from its constraint block. Needs M and
  // the joint Jacobians of crba(WORLD) and the constraint's calc().
  struct RouteB
  {
    RigidConstraintModelVector cmodels;
    RigidConstraintDataVector cdatas;
    ConstraintCholeskyDecomposition chol;
    Eigen::MatrixXd Lambda;

    RouteB(const Model & model, const Data & data, FrameIndex tip)
    : cmodels(1, RigidConstraintModel(CONTACT_6D, model, model.frames[tip].parentJoint,
                                      model.frames[tip].placement, LOCAL_WORLD_ALIGNED))
    , cdatas(1, RigidConstraintData(cmodels[0]))
    , chol(model, data, cmodels, cdatas)
    , Lambda(6, 6)
    {
    }

    // full = false skips the Delassus matrix and its own Cholesky factor,
    // which compute() builds by default and Lambda does not need.
    void inertia(const Model & model, Data & data, const Eigen::VectorXd & q, bool full = true)
    {
      crba(model, data, q, Convention::WORLD);
      cmodels[0].calc(model, data, cdatas[0]);
      if (full)
        chol.compute(model, data, cmodels, cdatas);
      else
        chol.compute(model, data, cmodels, cdatas, false, false);
      chol.getOperationalSpaceInertiaMatrix(Lambda);
    }
  };

  // Route C: Lambda^-1 by computeDelassusMatrix (marked "the API will change"
  // in 4.1; it works in the constraint's LOCAL axes), a 6x6 LLT
  // inverse, then Lambda turned into world axes: X Lambda_local X^T with
  // X = diag(R, R), R = the tip's rotation.
  struct RouteC
  {
    RigidConstraintModelVector cmodels;
    RigidConstraintDataVector cdatas;
    Eigen::MatrixXd Linv;
    Eigen::LLT<Matrix6> llt;
    Matrix6 local, Lambda;

    RouteC(const Model & model, FrameIndex tip)
    : cmodels(
        1, RigidConstraintModel(
             CONTACT_6D, model, model.frames[tip].parentJoint, model.frames[tip].placement, LOCAL))
    , cdatas(1, RigidConstraintData(cmodels[0]))
    , Linv(6, 6)
    {
    }

    void delassus(const Model & model, Data & data, const Eigen::VectorXd & q)
    {
      computeDelassusMatrix(model, data, q, cmodels, cdatas, Linv, 0.);
    }

    void inertia(const Model & model, Data & data, const Eigen::VectorXd & q)
    {
      delassus(model, data, q);
      llt.compute(Linv);
      local.setIdentity();
      llt.solveInPlace(local);
      const Eigen::Matrix3d R = cdatas[0].oMc1.rotation();
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j)
          Lambda.block<3, 3>(3 * i, 3 * j).noalias() =
            R * local.block<3, 3>(3 * i, 3 * j) * R.transpose();
    }
  };

  // Largest element of |a - b| over the largest of |b|.
  template<typename A, typename B>
  double rel_diff(const A & a, const B & b)
  {
    return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
  }

  // One "TS<TAB>state<TAB>name<TAB>v v v ..." line, round-trip precision,
  // matrices row by row (read by kanegen_check.rs).
  template<typename M>
  void print_ts(int state, const char * name, const M & m)
  {
    std::printf("TS\t%d\t%s\t", state, name);
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      for (Eigen::Index j = 0; j < m.cols(); ++j)
        std::printf("%s%.17g", i || j ? " " : "", m(i, j));
    std::printf("\n");
  }

  // The states of the checks: the benchmark's state first, then three more,
  // all away from the UR10's singularities (q3, q5 != 0, wrist centre off
  // the base axis).
  inline std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>>
  states(const Eigen::VectorXd & q0, const Eigen::VectorXd & qd0)
  {
    const double table[3][12] = {
      {-1.2, -0.6, 1.9, -1.0, -1.4, 2.1, -0.3, 0.9, -1.1, 0.4, 1.3, -0.7},
      {2.4, -2.0, 0.7, 0.5, 2.2, -1.3, 1.1, 0.2, -0.6, -1.5, 0.5, 0.9},
      {0.0, -1.57, 0.8, -2.3, 0.6, 0.0, 0.2, -0.2, 0.3, -0.3, 0.4, -0.4}};
    std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> out{{q0, qd0}};
    for (const auto & row : table)
      out.emplace_back(
        Eigen::Map<const Eigen::VectorXd>(row, 6), Eigen::Map<const Eigen::VectorXd>(row + 6, 6));
    return out;
  }

  // Checks the three routes against each other (relative 1e-9) and route A's
  // own identities at each state, prints the TS lines and Lambda at the
  // first state. Returns true when every check passes.
  inline bool check(const Model & model, Data & data, FrameIndex tip, const Eigen::VectorXd & q0,
                    const Eigen::VectorXd & qd0)
  {
    RouteA a(model);
    RouteB b(model, data, tip);
    RouteC c(model, tip);
    bool ok = true;
    int k = 0;
    for (const auto & s : states(q0, qd0))
    {
      a.terms(model, data, s.first, s.second, tip);
      b.inertia(model, data, s.first);
      const Eigen::MatrixXd lambda_b_full = b.Lambda;
      b.inertia(model, data, s.first, false);
      c.inertia(model, data, s.first);
      const double db = rel_diff(lambda_b_full, a.Lambda), db2 = rel_diff(b.Lambda, a.Lambda),
                   dc = rel_diff(c.Lambda, a.Lambda);
      const double id = (a.Lambda * a.Linv - Matrix6::Identity()).cwiseAbs().maxCoeff();
      const double jj = (a.J * a.Jbar - Matrix6::Identity()).cwiseAbs().maxCoeff();
      const double pn = a.P.cwiseAbs().maxCoeff();
      const double sym = rel_diff(a.Lambda.transpose(), a.Lambda);
      std::printf("check task space state %d: |Lambda_B - Lambda_A|/|Lambda_A| = %.3e (factor only: "
                  "%.3e), |Lambda_C - Lambda_A|/|Lambda_A| = %.3e; |Lambda J M^-1 J^T - I| = %.3e, "
                  "|J Jbar - I| = %.3e, |P| = %.3e (6-dof: 0), Lambda asymmetry %.3e\n",
                  k, db, db2, dc, id, jj, pn, sym);
      ok = ok && db < 1e-9 && db2 < 1e-9 && dc < 1e-9 && id < 1e-9 && jj < 1e-9 && pn < 1e-9;
      print_ts(k, "q", s.first.transpose());
      print_ts(k, "qd", s.second.transpose());
      print_ts(k, "Lambda", a.Lambda);
      print_ts(k, "bias", a.bias.transpose());
      print_ts(k, "gravity", a.gravity.transpose());
      print_ts(k, "Jbar", a.Jbar);
      print_ts(k, "P", a.P);
      print_ts(k, "J", a.J);
      print_ts(k, "b", a.b.transpose());
      print_ts(k, "g", a.g.transpose());
      print_ts(k, "jdqd", a.jdqd.transpose());
      if (k == 0)
        for (int r = 0; r < 6; ++r)
        {
          char name[32];
          std::snprintf(name, sizeof name, "Lambda(q) row %d", r + 1);
          print_row(name, a.Lambda, r);
        }
      ++k;
    }
    std::printf("check task space routes A, B, C agree (relative 1e-9) at %d states: %s\n", k,
                ok ? "ok" : "FAILED");
    return ok;
  }

  // The timing rows, at the benchmark's state.
  inline void benches(const Model & model, Data & data, FrameIndex tip, const Eigen::VectorXd & q,
                      const Eigen::VectorXd & qd)
  {
    RouteA a(model);
    RouteB b(model, data, tip);
    RouteC c(model, tip);
    bench("task space A: computeMinverse + computeFrameJacobian + J M^-1 J^T + LLT -> Lambda", [&] {
      a.inertia(model, data, q, tip);
      escape(a.Lambda.data());
    });
    bench("task space A full set: Lambda, Jbar, P, bias, gravity (+ nle, g, classical acc)", [&] {
      a.terms(model, data, q, qd, tip);
      escape(a.Lambda.data());
      escape(a.Jbar.data());
      escape(a.P.data());
      escape(a.bias.data());
      escape(a.gravity.data());
    });
    bench("task space B: crba(WORLD) + calc + ConstraintCholesky compute + getOSIM -> Lambda", [&] {
      b.inertia(model, data, q);
      escape(b.Lambda.data());
    });
    bench("task space B: as above, compute(.., false, false): factor only -> Lambda", [&] {
      b.inertia(model, data, q, false);
      escape(b.Lambda.data());
    });
    bench("task space C: computeDelassusMatrix -> Lambda^-1 (LOCAL)", [&] {
      c.delassus(model, data, q);
      escape(c.Linv.data());
    });
    bench("task space C: computeDelassusMatrix + LLT + rotate to LWA -> Lambda", [&] {
      c.inertia(model, data, q);
      escape(c.Lambda.data());
    });
  }
} // namespace task_space
#pragma GCC diagnostic pop
