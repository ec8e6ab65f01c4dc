#pragma once
/// \file The history functions of the validation expressions (sim/validation_expression.hpp):
/// `final`, `first`, `min`, `max`, `sum`, the period analysis (`amplitude`, `frequency`, `mean`,
/// `t_begin`, `t_end`), `period_mean`, `half_range`, `window_mean`, `power_balance`,
/// `correlation`, the oscillation from its extremes (`extreme_mean`, `extreme_amplitude`,
/// `extreme_frequency`) and the immersed-body statistics (`shedding_mean`, `shedding_amplitude`,
/// `shedding_frequency`, `sample_mean`, `morison_cd`, `morison_ci`) and `value_at`, evaluated on a
/// run's sampled probe histories.
#include "velum/sim/validation_expression.hpp"

#include <functional>
#include <string_view>
#include <vector>

namespace velum::sim {

/// The value of `call` on the histories `column(name)`, sampled at the times `t` (one sample per
/// time, as Simulation::history gives them). The caller has checked the call's arity.
double history_function(const HistoryCall& call, const std::vector<double>& t,
                        const std::function<const std::vector<double>&(std::string_view)>& column);

} // namespace velum::sim
