// Pinocchio timings for a floating-base robot (issue 23): the URDF (by
// default robots/solo12.urdf) under a JointModelFreeFlyer root, gravity
// (0, 0, -9.81), single-threaded, the contacts at the named frames as 3-D
// point contacts (default: Solo12's four feet).
//
//   quadruped_native robots/solo12.urdf [repeats] [iters] [FL_FOOT,FR_FOOT,HL_FOOT,HR_FOOT]
//
// As ur10.cpp: every algorithm is instantiated from the headers here, with
// this file's flags; only URDF parsing goes through the wheel (loader.cpp).
// Each row: a warm-up, then `repeats` runs of `iters` calls, median and
// minimum ns per call (bench.hpp); quadruped.sh alternates the -O3 and the
// -O3 -march=native builds over several rounds and takes medians.
//
// The state (printed): q = [x y z qx qy qz qw, joints] with the base at
// (0.1, -0.05, 0.3) and the unit quaternion normalize(0.05, -0.1, 0.2, 0.97),
// joint k (0-based) at 0.3 sin(1.3 k + 0.4) rad; v_i = 0.5 cos(0.7 i + 0.1)
// (base twist [v; w] in the base frame first), a_i = sin(0.9 i + 0.2),
// joint torque k = 0.2 cos(1.1 k) N m (zero base wrench).
//
// With -DKANEGEN_CONTACTS (quadruped.sh does it unless KANEGEN=0), kanegen's
// generated C `kg_contact_dynamics` for the same robot and contacts
// (kanegen generate --lang c --prefix kg, compiled with the same flags and
// linked in) is checked against forwardDynamics(J_c, gamma) at the state
// and timed in the same loop.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
#include "pinocchio/multibody.hpp"
#include "pinocchio/algorithm/aba.hpp"
#include "pinocchio/algorithm/aba-derivatives.hpp"
#include "pinocchio/algorithm/center-of-mass.hpp"
#include "pinocchio/algorithm/centroidal.hpp"
#include "pinocchio/algorithm/constrained-dynamics.hpp"
#include "pinocchio/algorithm/contact-dynamics.hpp"
#include "pinocchio/algorithm/crba.hpp"
#include "pinocchio/algorithm/frames.hpp"
#include "pinocchio/algorithm/jacobian.hpp"
#include "pinocchio/algorithm/kinematics.hpp"
#include "pinocchio/algorithm/rnea.hpp"
#include "pinocchio/algorithm/rnea-derivatives.hpp"
#include "pinocchio/serialization.hpp"

#include "bench.hpp"
#ifdef KANEGEN_CONTACTS
extern "C" {
#include "kg.h"
}
#endif

std::string load_urdf_free_flyer_as_text(const std::string & path); // loader.cpp

using namespace pinocchio;

// The stacked contact Jacobian J_c (3C x nv, LOCAL_WORLD_ALIGNED: the
// feet's origins, world axes) and drift gamma = J_c-dot v (the feet's
// classical accelerations at zero joint acceleration), from scratch.
struct StackedContacts
{
  std::vector<FrameIndex> feet;
  Data::Matrix6x J6;
  Eigen::MatrixXd J;
  Eigen::VectorXd gamma;
  StackedContacts(const Model & model, const std::vector<FrameIndex> & f)
  : feet(f), J6(Data::Matrix6x::Zero(6, model.nv)), J(3 * f.size(), model.nv),
    gamma(3 * f.size())
  {
  }
  void compute(const Model & model, Data & data, const Eigen::VectorXd & q,
               const Eigen::VectorXd & v, const Eigen::VectorXd & zero)
  {
    forwardKinematics(model, data, q, v, zero);
    computeJointJacobians(model, data); // after forwardKinematics(q, ...)
    for (size_t c = 0; c < feet.size(); ++c)
    {
      J6.setZero();
      getFrameJacobian(model, data, feet[c], LOCAL_WORLD_ALIGNED, J6);
      J.middleRows<3>(3 * c) = J6.topRows<3>();
      gamma.segment<3>(3 * c) =
        getFrameClassicalAcceleration(model, data, feet[c], LOCAL_WORLD_ALIGNED).linear();
    }
  }
};

int main(int argc, char ** argv)
{
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: %s robot.urdf [repeats] [iters] [foot,foot,...]\n", argv[0]);
    return 2;
  }
  if (argc > 2)
    g_repeats = std::atoi(argv[2]);
  if (argc > 3)
    g_iters = std::atol(argv[3]);
  std::string feet_arg = argc > 4 ? argv[4] : "FL_FOOT,FR_FOOT,HL_FOOT,HR_FOOT";

  Model model;
  model.loadFromString(load_urdf_free_flyer_as_text(argv[1]));
  model.gravity.linear(Eigen::Vector3d(0., 0., -9.81));
  Data data(model);
  std::vector<FrameIndex> feet;
  {
    std::stringstream ss(feet_arg);
    std::string name;
    while (std::getline(ss, name, ','))
    {
      if (!model.existFrame(name))
      {
        std::fprintf(stderr, "no frame `%s` in %s\n", name.c_str(), argv[1]);
        return 2;
      }
      feet.push_back(model.getFrameId(name));
    }
  }
  const int nv = model.nv, nj = model.nv - 6;
  std::printf("model: nq=%d nv=%d njoints=%d nframes=%d, total mass %.9f kg, root joint %s\n",
              model.nq, model.nv, model.njoints, model.nframes, computeTotalMass(model),
              model.joints[1].shortname().c_str());
  for (FrameIndex f : feet)
    std::printf("  contact %-10s on joint %s\n", model.frames[f].name.c_str(),
                model.names[model.frames[f].parentJoint].c_str());

  Eigen::VectorXd q(model.nq), v(nv), a(nv), tau = Eigen::VectorXd::Zero(nv),
    zero = Eigen::VectorXd::Zero(nv);
  Eigen::Vector4d quat(0.05, -0.1, 0.2, 0.97);
  quat.normalize();
  q.head<3>() << 0.1, -0.05, 0.3;
  q.segment<4>(3) = quat;
  for (int k = 0; k < nj; ++k)
  {
    q[7 + k] = 0.3 * std::sin(1.3 * k + 0.4);
    tau[6 + k] = 0.2 * std::cos(1.1 * k);
  }
  for (int i = 0; i < nv; ++i)
  {
    v[i] = 0.5 * std::cos(0.7 * i + 0.1);
    a[i] = std::sin(0.9 * i + 0.2);
  }
  print_vec("q", q);
  print_vec("v", v);
  print_vec("a", a);
  print_vec("tau", tau);

  // ---- results at the state, and consistency checks ----
  print_vec("rnea(q,v,a)", rnea(model, data, q, v, a));
  print_vec("aba(q,v,tau)", aba(model, data, q, v, tau));
  {
    const Eigen::VectorXd t = rnea(model, data, q, v, a);
    const Eigen::VectorXd back = aba(model, data, q, v, t);
    std::printf("check |aba(rnea(a)) - a|_inf = %.3e\n", (back - a).lpNorm<Eigen::Infinity>());
  }
  crba(model, data, q);
  data.M.triangularView<Eigen::StrictlyLower>() = data.M.transpose().triangularView<Eigen::StrictlyLower>();
  print_vec("M diag", data.M.diagonal());
  ccrba(model, data, q, v);
  print_vec("h_G = A_G v", data.hg.toVector());
  print_vec("com", centerOfMass(model, data, q));
  StackedContacts sc(model, feet);
  sc.compute(model, data, q, v, zero);
  const Eigen::VectorXd ddq_c = forwardDynamics(model, data, q, v, tau, sc.J, sc.gamma);
  print_vec("forwardDynamics ddq", ddq_c);
  print_vec("forwardDynamics lambda_c", data.lambda_c);
  std::printf("check |J_c ddq + gamma|_inf = %.3e\n", (sc.J * ddq_c + sc.gamma).lpNorm<Eigen::Infinity>());
  RigidConstraintModelVector cmodels;
  for (FrameIndex f : feet)
    cmodels.push_back(RigidConstraintModel(CONTACT_3D, model, model.frames[f].parentJoint,
                                           model.frames[f].placement, LOCAL_WORLD_ALIGNED));
  RigidConstraintDataVector cdatas;
  for (const auto & cm : cmodels)
    cdatas.push_back(RigidConstraintData(cm));
  initConstraintDynamics(model, data, cmodels, cdatas);
  ProximalSettings prox; // defaults: mu = 0, one iteration (an exact KKT solve)
  const Eigen::VectorXd ddq_cd = constraintDynamics(model, data, q, v, tau, cmodels, cdatas, prox);
  std::printf("check |constraintDynamics - forwardDynamics(J_c, gamma)|_inf = %.3e (ddq)\n",
              (ddq_cd - ddq_c).lpNorm<Eigen::Infinity>());
#ifdef KANEGEN_CONTACTS
  if (KG_NV != nv || 3 * KG_NUM_CONTACTS != (int)sc.J.rows())
  {
    std::fprintf(stderr, "kanegen's module has NV %d and %d contacts; the model %d and %d\n", KG_NV,
                 KG_NUM_CONTACTS, nv, (int)feet.size());
    return 2;
  }
  static double kg_vd[KG_NV], kg_f[KG_NUM_CONTACTS][3];
  kg_contact_dynamics(q.data(), v.data(), tau.data() + 6, kg_vd, kg_f);
  {
    const Eigen::Map<const Eigen::VectorXd> vd(kg_vd, KG_NV), f(&kg_f[0][0], 3 * KG_NUM_CONTACTS);
    std::printf("check kanegen contact_dynamics ddq: |vd - forwardDynamics ddq|_inf / max(1, |ddq|_inf) = %.3e\n",
                (vd - ddq_c).lpNorm<Eigen::Infinity>() / std::max(1.0, ddq_c.lpNorm<Eigen::Infinity>()));
    std::printf("check kanegen contact_dynamics forces: |f - lambda_c|_inf / max(1, |lambda_c|_inf) = %.3e\n",
                (f - data.lambda_c).lpNorm<Eigen::Infinity>() /
                  std::max(1.0, data.lambda_c.lpNorm<Eigen::Infinity>()));
  }
#endif
  std::fflush(stdout);

  // ---- timings ----
  escape(&model);
  escape(&data);
  escape(q.data());
  escape(v.data());
  escape(a.data());
  escape(tau.data());
  escape(zero.data());
  bench("rnea", [&] { escape(rnea(model, data, q, v, a).data()); });
  bench("crba (upper triangle only)", [&] { escape(crba(model, data, q).data()); });
  bench("crba + symmetrise", [&] {
    crba(model, data, q);
    data.M.triangularView<Eigen::StrictlyLower>() =
      data.M.transpose().triangularView<Eigen::StrictlyLower>();
    escape(data.M.data());
  });
  bench("aba (default Convention::LOCAL)", [&] { escape(aba(model, data, q, v, tau).data()); });
  bench("centerOfMass(q)", [&] { escape(centerOfMass(model, data, q).data()); });
  bench("jacobianCenterOfMass(q)", [&] { escape(jacobianCenterOfMass(model, data, q).data()); });
  bench("ccrba(q, v): A_G and h_G", [&] {
    ccrba(model, data, q, v);
    escape(data.Ag.data());
    escape(&data.hg);
  });
  bench("dccrba(q, v): dA_G (and A_G)", [&] { escape(dccrba(model, data, q, v).data()); });
  bench("J_c, gamma: forwardKinematics(q,v,0) + computeJointJacobians + getFrame* per contact",
        [&] {
          sc.compute(model, data, q, v, zero);
          escape(sc.J.data());
          escape(sc.gamma.data());
        });
  bench("forwardDynamics(q, v, tau, J_c, gamma), given J_c, gamma", [&] {
    escape(forwardDynamics(model, data, q, v, tau, sc.J, sc.gamma).data());
    escape(data.lambda_c.data());
  });
  bench("contact dynamics, stacked: J_c, gamma + forwardDynamics(q, v, tau, J_c, gamma)", [&] {
    sc.compute(model, data, q, v, zero);
    escape(forwardDynamics(model, data, q, v, tau, sc.J, sc.gamma).data());
    escape(data.lambda_c.data());
  });
  bench("constraintDynamics(CONTACT_3D per contact, LOCAL_WORLD_ALIGNED)", [&] {
    escape(constraintDynamics(model, data, q, v, tau, cmodels, cdatas, prox).data());
    escape(data.lambda_c.data());
  });
#ifdef KANEGEN_CONTACTS
  bench("kanegen contact_dynamics (generated C, same flags)", [&] {
    kg_contact_dynamics(q.data(), v.data(), tau.data() + 6, kg_vd, kg_f);
    escape(kg_vd);
    escape(kg_f);
  });
#endif
  bench("computeRNEADerivatives", [&] {
    computeRNEADerivatives(model, data, q, v, a);
    escape(data.dtau_dq.data());
    escape(data.dtau_dv.data());
  });
  bench("computeABADerivatives", [&] {
    computeABADerivatives(model, data, q, v, tau);
    escape(data.ddq_dq.data());
    escape(data.ddq_dv.data());
  });
  return 0;
}
#pragma GCC diagnostic pop
