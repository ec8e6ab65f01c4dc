// The clamp (docs/method/structure.md (S.28)) as a user writes it in a case file: a line from
// (0, 0) to (L, 0), bend/angle with EI and kb_from = "segment", stiff springs, a tip load on
// the trailing edge, clamp on the leading edge. The membrane is built by the case loader (the
// boundary conditions after the force terms) and brought to rest by the static solver; the tip
// deflection converges to the elastica at second order.
#include "velum/config/load.hpp"
#include "velum/sim/case_schema.hpp"
#include "velum/sim/membrane_setup.hpp"
#include "velum/structure/elastica.hpp"
#include "velum/structure/forces/loads.hpp"
#include "velum/structure/static_solver.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

namespace velum::sim {
namespace {

double tip_deflection(int segments, const std::string& bc) {
  const std::string text = fmt::format(R"(dimension = 2
[run]
end_time = 1.0
dt = 1e-3
[[membrane]]
name = "beam"
mesh = {{ kind = "line", n_nodes = {}, start = [0.0, 0.0], end = [1.0, 0.0] }}
mass = {{ total = 1.0 }}
  [[membrane.force]]
  style = "spring/linear"
  E = 1e6
  h = 1.0
  [[membrane.force]]
  style = "bend/angle"
  EI = 1.0
  kb_from = "segment"
  [[membrane.force]]
  style = "load/point"
  patch = "trailing_edge"
  force = [0.0, -1.0]
  [[membrane.force]]
  style = "damping/viscous"
  gamma = 1.0
  [[membrane.bc]]
  kind = "{}"
  patch = "leading_edge"
)",
                                       segments + 1, bc);
  const auto c = config::load_string(case_schema(), text, "beam.toml");
  std::map<std::string, std::shared_ptr<const mesh::Topology<2>>> cache;
  auto m = build_membrane<2>(c.array("membrane")[0], ".", cache, 1e-3);
  structure::StaticOptions opt;
  opt.f_ref = 1.0;
  opt.tol = 1e-7;
  auto* load = dynamic_cast<structure::PointLoad<2>*>(m.model().terms()[2].get());
  if (load == nullptr) {
    ADD_FAILURE() << "the third force term is not load/point";
    return std::nan("");
  }
  for (int k = 1; k <= 4; ++k) { // load steps to alpha = P L^2 / EI = 1
    load->set_force(Vec2{{0.0, -0.25 * k}});
    const auto r = structure::solve_static(m.model(), opt);
    EXPECT_TRUE(r.converged) << r.residual;
  }
  return -m.model().membrane().positions().back()[1];
}

TEST(ClampCase, UserLevelCantileverConvergesAtSecondOrder) {
  const double ref = -structure::elastica_shooting(1.0, 1.0, 1.0, 1e6, 20000).y;
  std::vector<double> err, two_rows;
  for (int n : {32, 64, 128}) {
    err.push_back(std::abs(tip_deflection(n, "clamp") / ref - 1.0));
    two_rows.push_back(std::abs(tip_deflection(n, "pin_two_rows") / ref - 1.0));
  }
  for (std::size_t k = 0; k + 1 < err.size(); ++k) {
    EXPECT_GE(std::log2(err[k] / err[k + 1]), 1.8) << err[k] << " -> " << err[k + 1];
    EXPECT_LT(std::log2(two_rows[k] / two_rows[k + 1]), 1.2);
  }
  EXPECT_LT(err.back(), 1e-4) << err.back();
}

} // namespace
} // namespace velum::sim
