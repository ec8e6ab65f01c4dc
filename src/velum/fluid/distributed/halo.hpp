#pragma once
/// \file Moving slab fields (slab_layout.hpp) between ranks: the halo exchange of the ghost
/// planes along the distributed axis, and the scatter from / gather to rank 0 of a whole serial
/// Field (input, output, tests). Whole stored planes travel (the other axes' ghosts included),
/// so edges and corners come along (docs/method/fluid.md §10, "Slab fields"). Built only with
/// VELUM_MPI.
#include "velum/fluid/distributed/slab_layout.hpp"
#include "velum/fluid/field.hpp"

#include <cstddef>

namespace velum::fluid::distributed {

/// Which ghost planes an exchange fills: those below the slab (from the lower rank), above it
/// (from the upper rank), or both.
enum class HaloSide { below, above, both };

/// Fills `width` (<= the layout's ghost layers) ghost planes of the last axis of f (storage of
/// sl.layout()) on the chosen sides from the neighbouring ranks (MPI_Sendrecv of whole planes;
/// across the wrap when the last axis is periodic, nothing across a wall). The same for
/// cell-centred and face-centred components: face plane k travels with cell plane k, and the
/// wall face plane (local index count on the last rank) is owned, not a ghost. Collective over
/// the ranks holding planes; a rank without planes returns at once. A slab thinner than width
/// passes on what it received from further away (one plane per round), so any width works.
/// Returns the bytes this rank sent to other ranks.
template <int Dim>
std::size_t exchange_halo(const SlabLayout<Dim>& sl, double* f, HaloSide side = HaloSide::both,
                          int width = 1);

/// Bytes exchange_halo sends from this rank for one field (without calling it).
template <int Dim>
std::size_t halo_bytes(const SlabLayout<Dim>& sl, HaloSide side = HaloSide::both, int width = 1);

/// Rank 0's whole field (layout of the whole grid, any ghost width; ignored elsewhere) to every
/// rank's slab field f: every plane of f's storage that the whole field stores, over the
/// ghost layers both layouts have along the other axes (no wrap: a ghost plane beyond the
/// grid's ends comes from the whole field's own ghost layer, or stays as it was). Collective.
template <int Dim>
void scatter(const SlabLayout<Dim>& sl, const Field<Dim>* whole, Field<Dim>& f);

/// The owned planes of every rank's slab field f (component c, c = -1: cells;
/// SlabLayout::owned) into rank 0's whole field (ignored elsewhere), over the ghost layers both
/// layouts have along the other axes. The whole field's ghost planes of the last axis stay as
/// they were. Collective.
template <int Dim>
void gather(const SlabLayout<Dim>& sl, const Field<Dim>& f, Field<Dim>* whole, int c);

} // namespace velum::fluid::distributed
