// fuzz_case: the case-file reader as `velum check` runs it (sim::check_case):
//   1. TOML parsing (toml++) and validation against the whole case schema
//      (config::load_string + sim::case_schema()),
//   2. the resolved case written as TOML (what `velum run` saves as case.resolved.toml) must load
//      again and resolve to the same text,
//   3. for small cases, building the Simulation as `velum check` does (meshes, force terms,
//      patches, markers, probes; the fluid grid estimated, not allocated), which does the
//      cross-key checks that follow validation.
// Everything may throw velum::Error; nothing else is allowed.
#include "fuzz_util.hpp"
#include "velum/config/load.hpp"
#include "velum/sim/case_schema.hpp"
#include "velum/sim/simulation.hpp"

#include <cstdio>
#include <cstdlib>

namespace {

using velum::config::Node;

// Limits that keep one input well under a millisecond or two: checking a case builds the
// meshes it asks for (the fluid grid is estimated, not allocated).
bool small_enough(const Node& c) {
  const auto& membranes = c.array("membrane");
  if (membranes.size() > 8) return false;
  for (const auto& m : membranes) {
    const Node& mesh = m["mesh"];
    const std::string kind = mesh.get<std::string>("kind");
    if ((kind == "line" || kind == "circle") && mesh.get<std::int64_t>("n_nodes") > 400)
      return false;
    if (kind == "rectangle" && mesh.get<std::int64_t>("nx") * mesh.get<std::int64_t>("ny") > 400)
      return false;
    if (kind == "icosphere" && mesh.get<std::int64_t>("level") > 2) return false;
  }
  return true;
}

template <int Dim>
void build(const Node& c) {
  // Mesh files are looked up relative to a folder that does not exist: the fuzzer cannot
  // reach the file system through `mesh.path`.
  velum::sim::Simulation<Dim> sim(c, "/nonexistent/velum-fuzz", velum::sim::Build::check);
  (void)sim.membranes().size();
}

} // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  velum::fuzz::quiet();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 64 * 1024) return -1; // case files are small; keep the corpus so
  const auto& schema = velum::sim::case_schema();
  std::string resolved;
  try {
    const Node c =
        velum::config::load_string(schema, velum::fuzz::as_text(data, size), "fuzz.toml");
    resolved = c.to_toml_string();
    if (small_enough(c)) {
      if (c.get<int>("dimension") == 2)
        build<2>(c);
      else
        build<3>(c);
    }
  } catch (const velum::Error&) {
    if (resolved.empty()) return 0; // refused before resolving: fine
  }
  if (resolved.empty()) return 0;
  // What velum writes as the resolved case must be a valid case that resolves to itself.
  try {
    const Node again = velum::config::load_string(schema, resolved, "case.resolved.toml");
    if (again.to_toml_string() != resolved) {
      std::fprintf(stderr, "resolved case does not resolve to itself:\n%s\n---\n%s\n",
                   resolved.c_str(), again.to_toml_string().c_str());
      std::abort();
    }
  } catch (const velum::Error& e) {
    std::fprintf(stderr, "the resolved case is refused:\n%s\n--- error:\n%s\n", resolved.c_str(),
                 e.what());
    std::abort();
  }
  return 0;
}
