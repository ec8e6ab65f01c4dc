#include "velum/fluid/validation.hpp"

#include "velum/core/error.hpp"
#include "velum/core/log.hpp"
#include "velum/core/strings.hpp"
#include "velum/fluid/navier_stokes.hpp"

#include <cmath>
#include <fmt/format.h>

namespace velum::fluid::validation {

namespace {

FluidParams quick_params(double nu, double dt, ViscousSolver viscous = ViscousSolver::exact) {
  FluidParams p;
  p.viscous_solver = viscous;
  p.nu = nu;
  p.dt = dt;
  p.cfl_max = 1.0;
  p.fft.rigor = FftRigor::estimate; // validation runs must not depend on a wisdom cache
  p.fft.wisdom_file = "none";
  return p;
}

} // namespace

namespace {

// Ghia, Ghia & Shin, J. Comput. Phys. 48 (1982) 387-411, Table I (u on the vertical centreline
// x = 0.5) and Table II (v on the horizontal centreline y = 0.5), typed in from the paper; see
// validation/lid-driven-cavity/SOURCE.md.
constexpr double kGhiaY[17] = {1.0000, 0.9766, 0.9688, 0.9609, 0.9531, 0.8516,
                               0.7344, 0.6172, 0.5000, 0.4531, 0.2813, 0.1719,
                               0.1016, 0.0703, 0.0625, 0.0547, 0.0000};
constexpr double kGhiaU100[17] = {1.00000,  0.84123,  0.78871,  0.73722,  0.68717,  0.23151,
                                  0.00332,  -0.13641, -0.20581, -0.21090, -0.15662, -0.10150,
                                  -0.06434, -0.04775, -0.04192, -0.03717, 0.00000};
constexpr double kGhiaU1000[17] = {1.00000,  0.65928,  0.57492,  0.51117,  0.46604,  0.33304,
                                   0.18719,  0.05702,  -0.06080, -0.10648, -0.27805, -0.38289,
                                   -0.29730, -0.22220, -0.20196, -0.18109, 0.00000};
constexpr double kGhiaX[17] = {1.0000, 0.9688, 0.9609, 0.9531, 0.9453, 0.9063,
                               0.8594, 0.8047, 0.5000, 0.2344, 0.2266, 0.1563,
                               0.0938, 0.0781, 0.0703, 0.0625, 0.0000};
constexpr double kGhiaV100[17] = {0.00000,  -0.05906, -0.07391, -0.08864, -0.10313, -0.16914,
                                  -0.22445, -0.24533, 0.05454,  0.17527,  0.17507,  0.16077,
                                  0.12317,  0.10890,  0.10091,  0.09233,  0.00000};
constexpr double kGhiaV1000[17] = {0.00000,  -0.21388, -0.27669, -0.33714, -0.39188, -0.51550,
                                   -0.42665, -0.31966, 0.02526,  0.32235,  0.33075,  0.37095,
                                   0.32627,  0.30353,  0.29012,  0.27485,  0.00000};

// Botella & Peyret, Comput. Fluids 27 (1998) 421-433, Tables 9 (u on x = 0.5) and 10 (v on
// y = 0.5), Re = 1000: Chebyshev collocation (N = 160) with the corner singularity subtracted,
// tabulated at Ghia's points (same order as kGhiaY / kGhiaX). A converged reference, unlike
// Ghia's 129^2 second-order multigrid solution; see validation/lid-driven-cavity/SOURCE.md.
constexpr double kBotellaU1000[17] = {1.0000000,  0.6644227,  0.5808359,  0.5169277,  0.4723329,
                                      0.3372212,  0.1886747,  0.0570178,  -0.0620561, -0.1081999,
                                      -0.2803696, -0.3885691, -0.3004561, -0.2228955, -0.2023300,
                                      -0.1812881, 0.0000000};
constexpr double kBotellaV1000[17] = {0.0000000,  -0.2279225, -0.2936869, -0.3553213, -0.4103754,
                                      -0.5264392, -0.4264545, -0.3202137, 0.0257995,  0.3253592,
                                      0.3339924,  0.3769189,  0.3330442,  0.3099097,  0.2962703,
                                      0.2807056,  0.0000000};

} // namespace

std::vector<Measurement> lid_driven_cavity(double re, int n) {
  VELUM_CHECK(re == 100.0 || re == 1000.0,
              "lid-driven cavity: reference data exist for Re = 100 and 1000, not {}", re);
  const double lid = 1.0, nu = lid * 1.0 / re;
  GridSpec<2> grid = GridSpec<2>::box({n, n}, {{1.0, 1.0}});
  for (int d = 0; d < 2; ++d) grid.face(d, 0).type = grid.face(d, 1).type = BcType::wall;
  grid.face(1, 1).velocity = Vec<2>{{lid, 0.0}};
  FluidParams prm = quick_params(nu, 0.0);
  prm.cfl_target = 0.5; // adaptive; the lid sets the scale, dt_max keeps the start sane
  prm.dt_max = 0.5 / n;
  NavierStokes<2> ns(grid, prm);
  ns.set_initial([](const Vec<2>&) { return Vec<2>{}; });
  // March to a steady state: stop when the velocity changes by less than 1e-7 lid speeds per unit
  // time over a check interval (or at t = 200 for Re = 1000 / t = 60 for Re = 100).
  std::vector<double> prev(ns.u(0).data(), ns.u(0).data() + ns.layout().total);
  const double t_max = re > 500 ? 200.0 : 60.0;
  double div = 0.0, change = 1.0, t_check = 0.0;
  while (ns.time() < t_max) {
    ns.step();
    div = std::max(div, ns.stats().div_number);
    if (ns.time() - t_check >= 1.0) {
      double m = 0.0;
      const double* u = ns.u(0).data();
      for (std::size_t i = 0; i < prev.size(); ++i) m = std::max(m, std::abs(u[i] - prev[i]));
      change = m / (ns.time() - t_check);
      std::copy(u, u + prev.size(), prev.begin());
      t_check = ns.time();
      if (change < 1e-7) break;
    }
  }
  // The per-step residual max|u^{n+1} - u^n| / dt over both components, from one more step.
  double residual = 0.0;
  {
    std::vector<double> u0(ns.u(0).data(), ns.u(0).data() + ns.layout().total);
    std::vector<double> u1(ns.u(1).data(), ns.u(1).data() + ns.layout().total);
    ns.step();
    for (std::size_t i = 0; i < u0.size(); ++i)
      residual = std::max(
          {residual, std::abs(ns.u(0).data()[i] - u0[i]), std::abs(ns.u(1).data()[i] - u1[i])});
    residual /= ns.dt();
  }
  logger("fluid")->info("cavity Re={} n={}: t = {:.2f}, {} steps, du/dt over the last time unit "
                        "{:.2e}, per step {:.2e}",
                        re, n, ns.time(), ns.step_count(), change, residual);
  const bool high = re > 500;
  const double* gu = high ? kGhiaU1000 : kGhiaU100;
  const double* gv = high ? kGhiaV1000 : kGhiaV100;
  struct Dev {
    double max = 0.0, at = 0.0;
    void add(double d, double where) {
      if (d > max) {
        max = d;
        at = where;
      }
    }
  } du, dv, du_bp, dv_bp;
  for (int i = 0; i < 17; ++i) {
    const double ui = ns.sample_velocity(Vec<2>{{0.5, kGhiaY[i]}})[0];
    const double vi = ns.sample_velocity(Vec<2>{{kGhiaX[i], 0.5}})[1];
    logger("fluid")->info("cavity y = {:.4f}: u = {:+.5f} (Ghia {:+.5f}{}); x = {:.4f}: v = "
                          "{:+.5f} (Ghia {:+.5f}{})",
                          kGhiaY[i], ui, gu[i],
                          high ? fmt::format(", B&P {:+.5f}", kBotellaU1000[i]) : "", kGhiaX[i], vi,
                          gv[i], high ? fmt::format(", B&P {:+.5f}", kBotellaV1000[i]) : "");
    du.add(std::abs(ui - gu[i]), kGhiaY[i]);
    dv.add(std::abs(vi - gv[i]), kGhiaX[i]);
    if (high) {
      du_bp.add(std::abs(ui - kBotellaU1000[i]), kGhiaY[i]);
      dv_bp.add(std::abs(vi - kBotellaV1000[i]), kGhiaX[i]);
    }
  }
  const std::string tag = fmt::format("Re={:g}, {}^2", re, n);
  std::vector<Measurement> out;
  const std::string qu = fmt::format("max|u - u_Ghia|/U_lid on x=0.5 (y={:.4f}), {}", du.at, tag);
  const std::string qv = fmt::format("max|v - v_Ghia|/U_lid on y=0.5 (x={:.4f}), {}", dv.at, tag);
  if (!high) {
    out.push_back(measured(qu, du.max / lid));
    out.push_back(measured(qv, dv.max / lid));
  } else {
    // Re = 1000: Botella & Peyret's converged spectral solution is the reference the deviations
    // are held to; Ghia's 129^2 table is itself up to 1.85 % of U_lid off it in the right-wall
    // layer (SOURCE.md), so the deviation from Ghia is measured beside it.
    out.push_back(measured(fmt::format("max|u - u_B&P|/U_lid (y={:.4f}), {}", du_bp.at, tag),
                           du_bp.max / lid));
    out.push_back(measured(fmt::format("max|v - v_B&P|/U_lid (x={:.4f}), {}", dv_bp.at, tag),
                           dv_bp.max / lid));
    out.push_back(measured(qu, du.max / lid));
    out.push_back(measured(qv, dv.max / lid));
  }
  out.push_back(measured("steady: max|u^{n+1}-u^n|/dt, " + tag, residual));
  out.push_back(measured("steady: max|du/dt| over the last time unit, " + tag, change));
  out.push_back(measured("max |div u| h/U, " + tag, div));
  return out;
}

std::vector<std::string> case_names() {
  return {"lid-driven-cavity"};
}

std::vector<Measurement> run_case(const std::string& name, bool quick) {
  if (name == "lid-driven-cavity") {
    // Quick: Re = 100 on 32^2 (reference.csv reports its deviations; velum validate --quick
    // compares them with their recorded values, the fluid unit test holds them to 2 % of U_lid).
    if (quick) return lid_driven_cavity(100.0, 32);
    auto out = lid_driven_cavity(100.0, 128);
    auto more = lid_driven_cavity(1000.0, 256);
    out.insert(out.end(), more.begin(), more.end());
    return out;
  }
  const std::string hint = did_you_mean(name, case_names());
  throw Error(fmt::format("unknown fluid validation case '{}'{}; known cases: {}", name,
                          hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint),
                          join(case_names())));
}

} // namespace velum::fluid::validation
