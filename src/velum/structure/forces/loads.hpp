#pragma once
/// \file load/gravity, load/point and damping/viscous.
#include "velum/structure/force_term.hpp"
#include "velum/structure/membrane.hpp"
#include "velum/structure/param_table.hpp"

#include <vector>

namespace velum::structure {

template <class P>
class ParamSpec;

/// Parameters of `load/gravity`: F_i = m_i g, E = -sum m_i g . x_i. The masses are those of the
/// membrane when the term is built (set them first).
struct GravityParams {
  std::vector<double> g; ///< gravitational acceleration [m/s^2], Dim components (required)
  /// The keys, declared once: the schema and from() derive from it (param_spec.hpp).
  static const ParamSpec<GravityParams>& spec();
  static GravityParams from(const ParamTable& t);
};

template <int Dim>
class Gravity final : public ForceTerm<Dim> {
public:
  using VecD = Vec<Dim>;
  using Params = GravityParams;
  static constexpr const char* name = "load/gravity";
  Gravity(const Membrane<Dim>& rest, const Params& p);
  static std::vector<ParamTable> examples();
  std::string style() const override { return name; }
  double energy(std::span<const VecD> x) const override;
  void add_forces(std::span<const VecD> x, std::span<VecD> f) const override;
  bool is_internal() const override { return false; }
  bool zero_at_rest() const override { return false; }
  std::size_t n_elements() const override { return m_.size(); }

private:
  VecD g_;
  std::vector<double> m_;
};

/// Parameters of `load/point`: a constant force on one node, or a total force shared equally
/// by the nodes of a patch; E = -sum F_i . x_i.
struct PointLoadParams {
  std::vector<double> force; ///< force [N], Dim components (required); total over a patch
  int node = -1;             ///< node index, or -1 to use `patch`
  std::string patch;         ///< patch name (when node = -1)
  /// The keys, declared once: the schema and from() derive from it (param_spec.hpp).
  static const ParamSpec<PointLoadParams>& spec();
  static PointLoadParams from(const ParamTable& t);
};

template <int Dim>
class PointLoad final : public ForceTerm<Dim> {
public:
  using VecD = Vec<Dim>;
  using Params = PointLoadParams;
  static constexpr const char* name = "load/point";
  PointLoad(const Membrane<Dim>& rest, const Params& p);
  static std::vector<ParamTable> examples();
  std::string style() const override { return name; }
  double energy(std::span<const VecD> x) const override;
  void add_forces(std::span<const VecD> x, std::span<VecD> f) const override;
  bool is_internal() const override { return false; }
  bool zero_at_rest() const override { return false; }
  std::size_t n_elements() const override { return nodes_.size(); }
  /// Changes the force (total over the nodes) without rebuilding the term.
  void set_force(const VecD& total);
  const std::vector<int>& nodes() const { return nodes_; }

private:
  std::vector<int> nodes_;
  VecD per_node_;
};

/// Parameters of `damping/viscous`: F_i = -gamma v_i (thesis eq. 2.32); non-conservative.
struct ViscousDampingParams {
  double gamma = 0.0; ///< damping factor per node [N s/m], > 0
  /// The keys, declared once: the schema and from() derive from it (param_spec.hpp).
  static const ParamSpec<ViscousDampingParams>& spec();
  static ViscousDampingParams from(const ParamTable& t);
};

template <int Dim>
class ViscousDamping final : public DissipativeTerm<Dim> {
public:
  using VecD = Vec<Dim>;
  using Params = ViscousDampingParams;
  static constexpr const char* name = "damping/viscous";
  ViscousDamping(const Membrane<Dim>& rest, const Params& p);
  static std::vector<ParamTable> examples();
  std::string style() const override { return name; }
  void add_velocity_forces(std::span<const VecD> x, std::span<const VecD> v,
                           std::span<VecD> f) const override;
  /// γ / min m_i (S.43).
  double max_damping_rate(std::span<const double> m) const override;
  bool is_internal() const override { return false; }
  std::size_t n_elements() const override { return n_; }

private:
  double gamma_;
  std::size_t n_;
};

} // namespace velum::structure
