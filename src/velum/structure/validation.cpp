#include "velum/structure/validation.hpp"

#include "velum/core/error.hpp"
#include "velum/structure/forces/bending.hpp"
#include "velum/structure/forces/loads.hpp"
#include "velum/structure/model.hpp"
#include "velum/structure/static_solver.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <map>

namespace velum::structure {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

struct PlateMesh {
  std::shared_ptr<const mesh::Topology<3>> topo;
  std::vector<Vec3> x;
};
// n x n square cells on [0,L]^2; two triangles per cell (one diagonal) or four (centre node).
PlateMesh plate_mesh(int n, double L, bool four) {
  std::vector<std::array<int, 3>> cells;
  std::vector<Vec3> x;
  auto id = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) x.push_back(Vec3{{L * i / n, L * j / n, 0.0}});
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (!four) {
        cells.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        cells.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
        continue;
      }
      const int c = static_cast<int>(x.size());
      x.push_back(Vec3{{L * (i + 0.5) / n, L * (j + 0.5) / n, 0.0}});
      cells.push_back({id(i, j), id(i + 1, j), c});
      cells.push_back({id(i + 1, j), id(i + 1, j + 1), c});
      cells.push_back({id(i + 1, j + 1), id(i, j + 1), c});
      cells.push_back({id(i, j + 1), id(i, j), c});
    }
  std::map<std::string, std::vector<int>> p;
  for (int k = 0; k <= n; ++k) {
    p["left"].push_back(id(0, k));
    p["right"].push_back(id(n, k));
    p["bottom"].push_back(id(k, 0));
    p["top"].push_back(id(k, n));
  }
  return {mesh::Topology<3>::from_cells(static_cast<int>(x.size()), cells, p), x};
}

} // namespace

// (S.15c): c = D / D_eff of the network's continuum plate (S.15a, b) for the square cantilever
// with free sides: the small-load deflection / beam with c = 1 and the clamp term (S.15d)
// (2-triangle: 1.1523 at n = 64, 1.1527 at n = 128; 4-triangle: 0.82639, 0.82589, 0.82581,
// 0.82580, 0.82578 at n = 8 ... 128).
double cantilever_plate_factor(bool four) {
  return four ? 0.8258 : 1.153;
}

// (S.15d): the first cell row is rigid (clamp by two rows of nodes); the discrete cantilever's
// tip compliance over the continuum's is (n-1)(2n-1)/(2n^2) (1 - 3(1-f)/(2n)), f the share of
// a cell's bending rotation at its axis edges: f = 1 on the 2-triangle mesh (the diagonals carry
// only twist), f = 2/3 on the 4-triangle mesh (the rest at the centre nodes, half a cell further
// out; the cylinder split of (S.15a), kappa_yy = 0 as at the clamp).
double plate_clamp_term(int n, bool four) {
  const double nn = n, f = four ? 2.0 / 3.0 : 1.0;
  return (nn - 1.0) * (2.0 * nn - 1.0) / (2.0 * nn * nn) * (1.0 - 1.5 * (1.0 - f) / nn);
}

void run_plate(PlateRun& run) {
  // E = 1e6 Pa, nu = 0.3, h = 0.05 m, rho_s = 1000 kg/m^3: D = 11.45 N m; in-plane Van Gelder
  // springs (eq. 2.35, E h); bending k_b = c D |e|^2/(A1 + A2) (S.15).
  const double L = 1.0, E = 1e6, nu = 0.3, h = 0.05, rho = 1000.0;
  const double D = E * h * h * h / (12.0 * (1.0 - nu * nu));
  VELUM_CHECK(run.n >= 2, "run_plate: n = {}: expected >= 2 cells per side", run.n);
  double c = run.plate_factor > 0.0 ? run.plate_factor : cantilever_plate_factor(run.four);
  // (S.15c, d): with two pinned rows the first row is rigid, as the chain of thesis eq. 4.1,
  // whose k_b is the segment value EI/ds times (n-1)(2n-1)/(2n^2), n the segments; here the same
  // factor, with the 4-triangle mesh's centre-node rotations (S.15d).
  if (run.thesis_clamp && run.clamp_correction) c *= plate_clamp_term(run.n, run.four);
  const char* clamp = run.axis == 0 ? "left" : "bottom";
  const char* loaded = run.axis == 0 ? "right" : "top";
  auto pm = plate_mesh(run.n, L, run.four);
  Membrane<3> mem(pm.topo, pm.x);
  mem.set_masses({MassDistribution::lumped, 0.0, rho, h});
  if (run.thesis_clamp) mem.pin_two_rows(clamp);
  Model<3> model(std::move(mem));
  model.add("spring/linear", {{"E", E}, {"h", h}});
  model.add("bend/dihedral",
            {{"B", D},
             {"kb_from", std::string("plate")},
             {"plate_factor", c},
             {"energy", std::string(run.energy == BendEnergy::cosine ? "cosine" : "quadratic")}});
  if (!run.thesis_clamp) model.clamp_patch(clamp); // (S.28)
  const double q = run.alpha * D / (L * L);        // line load [N/m]
  const auto& edge = pm.topo->patch(loaded);
  model.add("load/point",
            {{"force", std::vector<double>{0.0, 0.0, -q * L}}, {"patch", std::string(loaded)}});
  auto* load = dynamic_cast<PointLoad<3>*>(model.terms().back().get());
  const int incr = run.increments > 0 ? run.increments
                   : run.alpha <= 0.1 ? 1
                                      : static_cast<int>(std::ceil(4.0 * run.alpha));
  StaticOptions opt;
  opt.f_ref = q * L / static_cast<double>(edge.size());
  opt.tol = 1e-7;
  run.newton = 0;
  run.factorizations = 0;
  for (int k = 1; k <= incr; ++k) {
    load->set_force(Vec3{{0.0, 0.0, -q * L * k / incr}});
    const auto r = solve_static(model, opt);
    run.newton += r.newton;
    run.factorizations += r.factorizations;
    run.residual = r.residual;
    VELUM_CHECK(r.converged,
                "run_plate: n = {}, increment {}/{}: Newton stopped at residual {:.2e}", run.n, k,
                incr, r.residual);
  }
  run.tip_s = run.tip_z = 0.0;
  run.tip_z_min = inf;
  run.tip_z_max = -inf;
  for (int v : edge) {
    const auto& p = model.membrane().positions()[static_cast<std::size_t>(v)];
    run.tip_s += p[run.axis] / static_cast<double>(edge.size());
    run.tip_z += p[2] / static_cast<double>(edge.size());
    run.tip_z_min = std::min(run.tip_z_min, p[2]);
    run.tip_z_max = std::max(run.tip_z_max, p[2]);
  }
  run.D = D;
  run.Eh = E * h;
  run.q = q;
  run.L = L;
}

std::vector<Measurement> validate_plate_bending_3d(bool quick) {
  struct Variant {
    const char* name;
    bool four;
    int axis;
  };
  const std::vector<Variant> variants = {{"2-triangle, clamped at x=0", false, 0},
                                         {"2-triangle, clamped at y=0", false, 1},
                                         {"4-triangle, clamped at x=0", true, 0}};
  std::vector<Measurement> out;
  for (const auto& var : variants)
    for (double alpha : {0.01, 2.0}) {
      const bool small = alpha < 0.1;
      const std::vector<int> ns = quick ? (small ? std::vector<int>{8, 16} : std::vector<int>{8})
                                        : std::vector<int>{16, 32, 64};
      // small load: the tip deflection (vs the beam); large load: tip z and x (vs the extensible
      // elastica (S.21) with EI = D W, EA = E h W)
      std::vector<double> z, s;
      auto add = [&](const std::string& tag, double tz, double ts, const std::string& note) {
        if (small) {
          out.push_back(measured("tip deflection, " + tag, tz, note));
        } else {
          out.push_back(measured("tip z, " + tag, tz, note));
          out.push_back(measured("tip x, " + tag, ts, note));
        }
      };
      for (int n : ns) {
        PlateRun run;
        run.n = n;
        run.four = var.four;
        run.axis = var.axis;
        run.alpha = alpha;
        run_plate(run);
        z.push_back(run.tip_z);
        s.push_back(run.tip_s);
        add(fmt::format("{}, n={}, alpha={:g}", var.name, n, alpha), run.tip_z, run.tip_s,
            fmt::format("clamp (S.28), c = {:.4g}; Newton {} its, {} factorizations, residual "
                        "{:.1e}; tip z from {:.5g} to {:.5g} across the side (twist)",
                        cantilever_plate_factor(var.four), run.newton, run.factorizations,
                        run.residual, run.tip_z_min, run.tip_z_max));
      }
      if (quick) continue;
      // observed order from the three meshes (16, 32, 64) and the extrapolation with it
      const auto k = z.size() - 1;
      const double p = std::log2(std::abs(z[k - 1] - z[k - 2]) / std::abs(z[k] - z[k - 1]));
      const double r = std::pow(2.0, p) - 1.0;
      out.push_back(
          measured(fmt::format("observed order of the tip {}, {}, n=16, 32, 64, alpha={:g}",
                               small ? "deflection" : "z", var.name, alpha),
                   p, "log2 of the ratio of successive differences"));
      add(fmt::format("{}, n->inf (Richardson), alpha={:g}", var.name, alpha),
          z[k] + (z[k] - z[k - 1]) / r, s[k] + (s[k] - s[k - 1]) / r,
          "extrapolated from n = 16, 32, 64 with their observed order (the free sides limit it, "
          "method S.28)");
      PlateRun thesis;
      thesis.n = ns.back();
      thesis.four = var.four;
      thesis.axis = var.axis;
      thesis.alpha = alpha;
      thesis.thesis_clamp = true;
      run_plate(thesis);
      add(fmt::format("{}, n={}, alpha={:g}, two pinned rows + clamp term (S.15d)", var.name,
                      thesis.n, alpha),
          thesis.tip_z, thesis.tip_s,
          fmt::format("the thesis's clamp (pin_two_rows), c = {:.4g} x {:.4g}",
                      cantilever_plate_factor(var.four), plate_clamp_term(thesis.n, var.four)));
    }
  return out;
}

} // namespace velum::structure
