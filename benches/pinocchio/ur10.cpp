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
#include "pinocchio/algorithm/rnea.hpp"
#include "pinocchio/algorithm/rnea-derivatives.hpp"
#include "pinocchio/serialization.hpp"

std::string load_urdf_as_text(const std::string & path); // loader.cpp

using namespace pinocchio;

// Make `p` (and everything reachable from it) observable / possibly modified.
template<typename T>
inline void escape(const T * p)
{
  asm volatile("" : : "g"(p) : "memory");
}
inline void clobber()
{
  asm volatile("" : : : "memory");
}

static double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

static int g_repeats = 21;
static long g_iters = 100000;

template<typename F>
static void bench(const char * name, F && f)
{
  for (long i = 0; i < g_iters / 10; ++i) // warm-up
  {
    f();
    clobber();
  }
  std::vector<double> ns;
  for (int r = 0; r < g_repeats; ++r)
  {
    auto t0 = std::chrono::steady_clock::now();
    for (long i = 0; i < g_iters; ++i)
    {
      f();
      clobber();
    }
    auto t1 = std::chrono::steady_clock::now();
    ns.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / double(g_iters));
  }
  // Tab-separated so run.sh can join the builds into one table.
  std::printf(
    "BENCH\t%s\t%.1f\t%.1f\n", name, median(ns), *std::min_element(ns.begin(), ns.end()));
  std::fflush(stdout);
}

static void print_vec(const char * name, const Eigen::VectorXd & v)
{
  std::printf("%-28s [", name);
  for (Eigen::Index i = 0; i < v.size(); ++i)
    std::printf("%s% .12e", i ? ", " : "", v[i]);
  std::printf("]\n");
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
  return 0;
}
