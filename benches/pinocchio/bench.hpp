// The timing loop and printing helpers shared by ur10.cpp and task_space.hpp.
// Each bench row: a warm-up of g_iters / 10 calls, then g_repeats runs of
// g_iters calls; prints "BENCH<TAB>name<TAB>median ns<TAB>min ns".
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include <Eigen/Core>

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

static void print_row(const char * name, const Eigen::MatrixXd & m, Eigen::Index r)
{
  print_vec(name, m.row(r).transpose());
}
