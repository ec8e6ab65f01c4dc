#pragma once
/// \file Case-file schema of the force terms: one style per registered term, each the section
/// of its Params::spec() (param_spec.hpp, where the keys are declared once), and the bridge
/// from a validated config::Node to the term's ParamTable.
#include "velum/config/node.hpp"
#include "velum/config/schema.hpp"
#include "velum/structure/param_table.hpp"

namespace velum::structure {

/// The polymorphic `[[membrane.force]]` table: discriminator `style`, one style per term of
/// either dimension (a style of the other dimension is rejected when the term is built).
config::Section force_schema();

/// The ParamValue of one scalar or array node (a bool becomes 1 or 0); a table throws.
ParamValue to_param_value(const config::Node& v);

/// The ParamTable of a validated force table (every key but `style`); `context` is the table's
/// origin, so the term's own checks name the file and line.
ParamTable to_param_table(const config::Node& force);

} // namespace velum::structure
