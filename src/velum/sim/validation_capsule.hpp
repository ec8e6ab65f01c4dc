#pragma once
/// \file capsule-shear: a nearly spherical elastic capsule in simple shear (3D) against the
/// small-deformation theory of Barthès-Biesel & Rallison (1981), run through
/// validation/capsule-shear/case.toml.
#include "velum/sim/validation.hpp"

namespace velum::sim {

/// capsule-shear: Taylor deformation per capillary number D/Ca against (5/4)(2 + ν_s)/(1 + ν_s)
/// with the spring lattice's ν_s = 1/3 (validation/capsule-shear/SOURCE.md), the inclination,
/// the tank-treading spin and the enclosed volume. Full: a/h = 16 (icosphere level 4); quick:
/// a/h = 8 (level 3), to t = 12.
std::vector<Measurement> validate_capsule_shear(bool quick);

} // namespace velum::sim
