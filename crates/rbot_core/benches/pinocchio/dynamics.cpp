// The peer of rbot_core's dynamics bench (crates/rbot_core/benches/dynamics.rs): pinocchio's CRBA,
// RNEA and ABA on the UR5 and the Panda, each model read by pinocchio's own URDF parser from the
// same file rbot_core reads (assets/robots/{ur5,panda}.urdf), on the same inputs as
// crates/rbot_core/benches/shared/dynamics_workloads.rs (the formulas are repeated below).
//
// Built and run by `cargo xtask bench` against the headers of PyPI's `libpinocchio` wheel (pulled
// in by `pin`) and Debian's Eigen, with `g++ -O3 -DNDEBUG` and no -march flag (the same baseline
// x86-64 instruction set as the Rust bench). Prints, per workload,
//   pinocchio <name> <median ns per call>
// (median of 15 samples of at least 25 ms each, after a calibration run), and the checksums
//   check <name> <value>
// that xtask compares with rbot_core's before it prints a ratio.
//
// Usage: dynamics <assets/robots directory>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody.hpp>
#include <pinocchio/parsers/urdf.hpp>

namespace pin = pinocchio;

// As dynamics_workloads.rs: INPUTS states, joint j of input k.
constexpr int INPUTS = 16;
static double q_of(int k, int j) { return 1.2 * std::sin(1.3 * k + 0.9 * j + 0.4); }
static double v_of(int k, int j) { return 0.8 * std::sin(0.7 * k + 1.1 * j + 0.2); }
static double a_of(int k, int j) { return 1.5 * std::cos(0.3 * k + 0.5 * j + 0.1); }
static double tau_of(int k, int j) { return 2.0 * std::cos(0.9 * k + 0.4 * j + 0.3); }

struct Inputs {
  std::vector<Eigen::VectorXd> q, v, a, tau;
};

static Inputs inputs(int n) {
  Inputs in;
  for (int k = 0; k < INPUTS; ++k) {
    Eigen::VectorXd q(n), v(n), a(n), tau(n);
    for (int j = 0; j < n; ++j) {
      q[j] = q_of(k, j);
      v[j] = v_of(k, j);
      a[j] = a_of(k, j);
      tau[j] = tau_of(k, j);
    }
    in.q.push_back(q);
    in.v.push_back(v);
    in.a.push_back(a);
    in.tau.push_back(tau);
  }
  return in;
}

static volatile double sink = 0.0;

template <class F>
static double median_ns(F f) {
  using clock = std::chrono::steady_clock;
  auto run = [&](long iterations) {
    auto start = clock::now();
    for (long i = 0; i < iterations; ++i) f(i);
    return std::chrono::duration<double, std::nano>(clock::now() - start).count();
  };
  long iterations = 1;
  while (run(iterations) < 25e6) iterations *= 2;
  run(iterations);
  std::vector<double> samples;
  for (int s = 0; s < 15; ++s) samples.push_back(run(iterations) / iterations);
  std::sort(samples.begin(), samples.end());
  return samples[7];
}

static void bench(const std::string &dir, const std::string &file, const std::string &robot) {
  pin::Model model;
  pin::urdf::buildModel(dir + "/" + file, model);
  pin::Data data(model);
  const int n = model.nv;
  const Inputs in = inputs(n);

  // Checksums over the inputs: the sum of M's entries (pinocchio fills the upper triangle, so
  // symmetrize first), of τ from RNEA and of θ̈ from ABA.
  double m_sum = 0.0, tau_sum = 0.0, dd_sum = 0.0;
  for (int k = 0; k < INPUTS; ++k) {
    pin::crba(model, data, in.q[k]);
    data.M.triangularView<Eigen::StrictlyLower>() = data.M.transpose().triangularView<Eigen::StrictlyLower>();
    m_sum += data.M.sum();
    tau_sum += pin::rnea(model, data, in.q[k], in.v[k], in.a[k]).sum();
    dd_sum += pin::aba(model, data, in.q[k], in.v[k], in.tau[k]).sum();
  }
  std::printf("check mass_matrix_%s %.12e\n", robot.c_str(), m_sum);
  std::printf("check rnea_%s %.12e\n", robot.c_str(), tau_sum);
  std::printf("check aba_%s %.12e\n", robot.c_str(), dd_sum);

  double ns = median_ns([&](long i) {
    pin::crba(model, data, in.q[i % INPUTS]);
    sink = sink + data.M(0, n - 1);
  });
  std::printf("pinocchio mass_matrix_%s %.2f\n", robot.c_str(), ns);
  ns = median_ns([&](long i) {
    const int k = i % INPUTS;
    sink = sink + pin::rnea(model, data, in.q[k], in.v[k], in.a[k])[0];
  });
  std::printf("pinocchio rnea_%s %.2f\n", robot.c_str(), ns);
  ns = median_ns([&](long i) {
    const int k = i % INPUTS;
    sink = sink + pin::aba(model, data, in.q[k], in.v[k], in.tau[k])[0];
  });
  std::printf("pinocchio aba_%s %.2f\n", robot.c_str(), ns);
  std::fflush(stdout);
}

int main(int argc, char **argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s <assets/robots directory>\n", argv[0]);
    return 2;
  }
  bench(argv[1], "ur5.urdf", "ur5");
  bench(argv[1], "panda.urdf", "panda");
  return 0;
}
