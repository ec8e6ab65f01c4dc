#pragma once
/// \file Case-file schema of the force terms: one style per registered term, with the keys of
/// its Params struct (type, default, range, unit, doc), and the bridge from a validated
/// config::Node to the term's ParamTable.
#include "velum/config/node.hpp"
#include "velum/config/schema.hpp"
#include "velum/structure/param_table.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace velum::structure {

/// The polymorphic `[[membrane.force]]` table: discriminator `style`, one style per term of
/// either dimension (a style of the other dimension is rejected when the term is built).
config::Section force_schema();

/// The keys of one style of force_schema() (every key but `style`), the list the term's
/// Params::from accepts: the schema is the one declaration of a term's keys.
const std::vector<std::string>& style_keys(std::string_view style);

/// The ParamTable of a validated force table (every key but `style`); `context` is the table's
/// origin, so the term's own checks name the file and line.
ParamTable to_param_table(const config::Node& force);

} // namespace velum::structure
