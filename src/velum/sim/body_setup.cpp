#include "velum/sim/body_setup.hpp"

#include "velum/sim/membrane_setup.hpp"

#include <cmath>

namespace velum::sim {

namespace {

// Key `key` of table `t` as a Vec<Dim>: exactly Dim components.
template <int Dim>
Vec<Dim> vector_key(const config::Node& t, const char* key) {
  const auto v = t.get<std::vector<double>>(key);
  if (v.size() != static_cast<std::size_t>(Dim))
    t.fail(key, fmt::format("needs {} components in a {}D case, got {}", Dim, Dim, v.size()));
  Vec<Dim> out;
  for (int d = 0; d < Dim; ++d) out[d] = v[static_cast<std::size_t>(d)];
  return out;
}

template <int Dim>
ibm::RigidMotion<Dim> motion_from_table(const config::Node& m) {
  ibm::RigidMotion<Dim> out;
  out.type = ibm::motion_from_name(m.get<std::string>("kind")); // the schema checked the name
  switch (out.type) {
  case ibm::MotionType::fixed:
    break;
  case ibm::MotionType::translating:
    out.velocity = vector_key<Dim>(m, "velocity");
    break;
  case ibm::MotionType::oscillating:
    out.direction = vector_key<Dim>(m, "direction");
    if (!(norm(out.direction) > 0.0))
      m.fail("direction", "the oscillation direction must not be zero");
    out.amplitude = m.get<double>("amplitude");
    out.frequency = m.get<double>("frequency");
    out.phase = m.get<double>("phase");
    break;
  case ibm::MotionType::rotating: {
    const auto w = m.get<std::vector<double>>("angular_velocity");
    if constexpr (Dim == 2) {
      // A planar body turns about z only: [ω_z] or [0, 0, ω_z].
      if (w.size() == 1)
        out.angular_velocity = Vec<3>{{0.0, 0.0, w[0]}};
      else if (w.size() == 3 && w[0] == 0.0 && w[1] == 0.0)
        out.angular_velocity = Vec<3>{{0.0, 0.0, w[2]}};
      else
        m.fail("angular_velocity", "a 2D body rotates about z: give [ω_z] or [0, 0, ω_z]");
    } else {
      if (w.size() != 3)
        m.fail("angular_velocity",
               fmt::format("needs 3 components [ω_x, ω_y, ω_z] in a 3D case, got {}", w.size()));
      out.angular_velocity = Vec<3>{{w[0], w[1], w[2]}};
    }
    break;
  }
  }
  return out;
}

} // namespace

template <int Dim>
BodySetup<Dim> build_body(const config::Node& t, const std::filesystem::path& case_dir,
                          double* tally) {
  const mesh::Mesh<Dim> mesh =
      make_mesh<Dim>(t["mesh"], case_dir, mesh::mesh_bytes_per_node(Dim), tally);
  Vec<Dim> centre{};
  if (t.has("centre")) {
    centre = vector_key<Dim>(t, "centre");
  } else { // the mean of the nodes
    for (const auto& x : mesh.points) centre += x;
    centre /= static_cast<double>(mesh.points.size());
  }
  const ibm::RigidMotion<Dim> motion = motion_from_table<Dim>(t["motion"]);
  try {
    return BodySetup<Dim>{ibm::RigidBody<Dim>(t.get<std::string>("name"), mesh, centre, motion),
                          ibm::placement_from_name(t.get<std::string>("markers")),
                          t.get<double>("retraction"), &t};
  } catch (const Error& e) {
    t.fail("mesh", e.what());
  }
}

template <int Dim>
void add_body_markers(BodySetup<Dim>& b, ibm::Markers<Dim>& markers, double h) {
  try {
    b.body.add_markers(markers, h, b.placement, b.retraction);
  } catch (const Error& e) {
    b.table->fail(b.retraction > 0.0 ? "retraction" : "mesh", e.what());
  }
}

template BodySetup<2> build_body<2>(const config::Node&, const std::filesystem::path&, double*);
template BodySetup<3> build_body<3>(const config::Node&, const std::filesystem::path&, double*);
template void add_body_markers<2>(BodySetup<2>&, ibm::Markers<2>&, double);
template void add_body_markers<3>(BodySetup<3>&, ibm::Markers<3>&, double);

} // namespace velum::sim
