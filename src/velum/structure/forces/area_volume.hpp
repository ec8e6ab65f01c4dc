#pragma once
/// \file area/local (3D), area/global, volume/global and load/pressure: terms on the measure
/// of the membrane (thesis eq. 2.26-2.27). In 2D the "area" of a curve is its length and its
/// "volume" is the enclosed area (per unit span).
#include "velum/mesh/topology.hpp"
#include "velum/structure/force_term.hpp"
#include "velum/structure/membrane.hpp"
#include "velum/structure/parallel.hpp"
#include "velum/structure/param_table.hpp"

#include <array>
#include <optional>
#include <vector>

namespace velum::structure {

template <class P>
class ParamSpec;

/// Total length (2D) or area (3D) of the cells at x; adds d(measure)/dx to *grad if given.
template <int Dim>
double total_measure(const mesh::Topology<Dim>& topo, std::span<const Vec<Dim>> x,
                     std::vector<Vec<Dim>>* grad);
/// Enclosed area (2D, counter-clockwise loop positive) or volume (3D, outward normals
/// positive) of a closed membrane; adds dV/dx to *grad if given, method (S.16)/(S.17).
template <int Dim>
double enclosed_volume(const mesh::Topology<Dim>& topo, std::span<const Vec<Dim>> x,
                       std::vector<Vec<Dim>>* grad);

/// Parameters of `area/local` (3D): E = sum_T ka/2 ((A-A0)/A0)^2 A0 (thesis 2.26).
struct AreaLocalParams {
  double ka = 0.0; ///< local area modulus [N/m], > 0
  /// The keys, declared once: the schema and from() derive from it (param_spec.hpp).
  static const ParamSpec<AreaLocalParams>& spec();
  static AreaLocalParams from(const ParamTable& t);
};

class AreaLocal final : public ForceTerm<3> {
public:
  using Params = AreaLocalParams;
  static constexpr const char* name = "area/local";
  AreaLocal(const Membrane<3>& rest, const Params& p);
  static std::vector<ParamTable> examples();
  std::string style() const override { return name; }
  double energy(std::span<const Vec3> x) const override;
  void add_forces(std::span<const Vec3> x, std::span<Vec3> f) const override;
  bool is_internal() const override { return true; }
  bool zero_at_rest() const override { return true; }
  std::size_t n_elements() const override { return tri_.size(); }

private:
  struct T {
    std::array<int, 3> v;
    double A0;
  };
  double ka_;
  std::vector<T> tri_; // reordered for the parallel loop
  std::optional<Partition> part_;
};

/// Parameters of `area/global`: E = kA/2 ((A-A0)/A0)^2 A0 on the total area (3D) or total
/// length (2D) A.
struct AreaGlobalParams {
  double kA = 0.0; ///< global area modulus [N/m] (2D: [N]), > 0
  double A0 = 0.0; ///< target total area [m^2] (2D: length [m]); 0 = the rest value, >= 0
  /// The keys, declared once: the schema and from() derive from it (param_spec.hpp).
  static const ParamSpec<AreaGlobalParams>& spec();
  static AreaGlobalParams from(const ParamTable& t);
};

template <int Dim>
class AreaGlobal final : public ForceTerm<Dim> {
public:
  using VecD = Vec<Dim>;
  using Params = AreaGlobalParams;
  static constexpr const char* name = "area/global";
  AreaGlobal(const Membrane<Dim>& rest, const Params& p);
  static std::vector<ParamTable> examples();
  std::string style() const override { return name; }
  double energy(std::span<const VecD> x) const override;
  void add_forces(std::span<const VecD> x, std::span<VecD> f) const override;
  bool is_internal() const override { return true; }
  bool zero_at_rest() const override { return target_is_rest_; }
  std::size_t n_elements() const override { return topo_->cells().size(); }
  /// kA, for the step estimate of a membrane moved with the fluid (docs/method/ibm.md (I.27b)).
  double modulus() const { return kA_; }

private:
  std::shared_ptr<const mesh::Topology<Dim>> topo_;
  double kA_, A0_;
  bool target_is_rest_;
};

/// Parameters of `volume/global` (closed membranes only): E = kV/2 ((V-V0)/V0)^2 V0.
struct VolumeGlobalParams {
  double kV = 0.0; ///< volume modulus [Pa] (2D: [N/m]), > 0
  double V0 = 0.0; ///< target volume [m^3] (2D: area [m^2]); 0 = the rest value, >= 0
  /// The keys, declared once: the schema and from() derive from it (param_spec.hpp).
  static const ParamSpec<VolumeGlobalParams>& spec();
  static VolumeGlobalParams from(const ParamTable& t);
};

template <int Dim>
class VolumeGlobal final : public ForceTerm<Dim> {
public:
  using VecD = Vec<Dim>;
  using Params = VolumeGlobalParams;
  static constexpr const char* name = "volume/global";
  /// Throws if the membrane is open.
  VolumeGlobal(const Membrane<Dim>& rest, const Params& p);
  static std::vector<ParamTable> examples();
  std::string style() const override { return name; }
  double energy(std::span<const VecD> x) const override;
  void add_forces(std::span<const VecD> x, std::span<VecD> f) const override;
  bool is_internal() const override { return true; }
  bool zero_at_rest() const override { return target_is_rest_; }
  std::size_t n_elements() const override { return topo_->cells().size(); }

private:
  std::shared_ptr<const mesh::Topology<Dim>> topo_;
  double kV_, V0_;
  bool target_is_rest_;
};

/// Parameters of `load/pressure` (closed membranes only): a uniform pressure difference p
/// (inside minus outside) acting along the outward normals; conservative, E = -p V (3D) or
/// E = -p b A (2D, A the enclosed area, b the span width).
struct PressureParams {
  double p = 0.0; ///< pressure difference [Pa]; any sign (> 0 inflates)
  double b = 1.0; ///< span width [m] (2D only), > 0
  /// The keys, declared once: the schema and from() derive from it (param_spec.hpp).
  static const ParamSpec<PressureParams>& spec();
  static PressureParams from(const ParamTable& t);
};

template <int Dim>
class Pressure final : public ForceTerm<Dim> {
public:
  using VecD = Vec<Dim>;
  using Params = PressureParams;
  static constexpr const char* name = "load/pressure";
  /// Throws if the membrane is open.
  Pressure(const Membrane<Dim>& rest, const Params& p);
  static std::vector<ParamTable> examples();
  std::string style() const override { return name; }
  double energy(std::span<const VecD> x) const override;
  void add_forces(std::span<const VecD> x, std::span<VecD> f) const override;
  bool is_internal() const override { return true; }
  bool zero_at_rest() const override { return false; }
  std::size_t n_elements() const override { return topo_->cells().size(); }

private:
  std::shared_ptr<const mesh::Topology<Dim>> topo_;
  double scale_; // p (3D) or p b (2D)
};

} // namespace velum::structure
