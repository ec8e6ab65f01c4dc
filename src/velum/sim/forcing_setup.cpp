#include "velum/sim/forcing_setup.hpp"

#include <cmath>

namespace velum::sim {

ibm::ForcingParams forcing_params_from_config(const config::Node& fl) {
  ibm::ForcingParams fp;
  fp.kernel = ibm::kernel_from_name(fl["ibm"].get<std::string>("kernel"));
  fp.mdf_iterations = fl["ibm"].get<int>("mdf_iterations");
  fp.mdf_relaxation = fl["ibm"].get<double>("mdf_relaxation");
  fp.stage = ibm::forcing_stage_from_name(fl["ibm"].get<std::string>("stage"));
  fp.method = ibm::forcing_method_from_name(fl["ibm"].get<std::string>("method"));
  fp.feedback_alpha = fl["ibm"].get<double>("feedback_alpha");
  fp.feedback_beta = fl["ibm"].get<double>("feedback_beta");
  return fp;
}

template <int Dim>
ForcingSetup checked_forcing(const config::Node& fl, const fluid::GridSpec<Dim>& g) {
  ForcingSetup out;
  const double h = g.spacing[0];
  for (int d = 1; d < Dim; ++d)
    if (std::abs(g.spacing[static_cast<std::size_t>(d)] - h) > 1e-12 * h)
      fl["grid"].fail("length", "the immersed boundary needs equal spacing on every axis "
                                "(length / cells the same for each axis)");
  out.h = h;
  const ibm::ForcingParams fp = forcing_params_from_config(fl);
  const config::Node& ibm_node = fl["ibm"];
  if (fp.method == ibm::ForcingMethod::feedback) { // method.md (I.18)-(I.19)
    if (!(fp.feedback_beta > 0.0))
      ibm_node.fail("feedback_beta", "feedback forcing needs a damping gain > 0 [1/s] (without "
                                     "it the explicit law (I.19) is not stable); see "
                                     "docs/method/ibm.md (I.18) for Huang's gains");
    if (fp.mdf_iterations != 0)
      ibm_node.fail("mdf_iterations", "the multi-direct-forcing passes belong to direct "
                                      "forcing; set 0 with method = \"feedback\"");
    if (fp.stage != ibm::ForcingStage::predictor)
      ibm_node.fail("stage", "feedback forcing is explicit in u^n and enters the viscous solve; "
                             "set stage = \"predictor\" with method = \"feedback\"");
  } else if (fp.feedback_alpha != 0.0 || fp.feedback_beta != 0.0) {
    ibm_node.fail(fp.feedback_alpha != 0.0 ? "feedback_alpha" : "feedback_beta",
                  "feedback gains act only with method = \"feedback\" (this case uses direct "
                  "forcing)");
  }
  out.params = fp;
  return out;
}

template ForcingSetup checked_forcing<2>(const config::Node&, const fluid::GridSpec<2>&);
template ForcingSetup checked_forcing<3>(const config::Node&, const fluid::GridSpec<3>&);

} // namespace velum::sim
