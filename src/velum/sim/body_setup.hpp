#pragma once
/// \file Rigid bodies with prescribed motion from validated `[[body]]` tables (case_schema.cpp):
/// mesh, centre, marker placement and retraction, motion. Errors name the key and its
/// file:line:column.
#include "velum/config/node.hpp"
#include "velum/ibm/rigid_body.hpp"

#include <filesystem>

namespace velum::sim {

/// One `[[body]]` of the case: the body and how its markers are made.
template <int Dim>
struct BodySetup {
  ibm::RigidBody<Dim> body;
  ibm::MarkerPlacement placement = ibm::MarkerPlacement::cell_centres;
  double retraction = 0.0;             ///< [h]
  const config::Node* table = nullptr; ///< its table, for messages (outlives the simulation)
};

/// The body of table `t`; `case_dir` resolves relative mesh paths; `tally` as for make_mesh().
template <int Dim>
BodySetup<Dim> build_body(const config::Node& t, const std::filesystem::path& case_dir,
                          double* tally = nullptr);

/// Appends the body's markers (retracted as set) to `markers` for grid spacing h; a retraction
/// the mesh does not allow (open mesh, too large for its cells) fails at the table's key.
template <int Dim>
void add_body_markers(BodySetup<Dim>& b, ibm::Markers<Dim>& markers, double h);

} // namespace velum::sim
