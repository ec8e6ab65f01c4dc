#include "velum/io/mesh_io.hpp"

#include "velum/config/toml_guard.hpp"

#include "velum/core/atomic_file.hpp"
#include "velum/core/strings.hpp"
#include "velum/io/mesh_io_detail.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <toml++/toml.h>

namespace velum::io {

DataArray DataArray::scalars(std::string name, std::vector<double> values) {
  return DataArray{std::move(name), 1, std::move(values)};
}

template <int Dim>
DataArray DataArray::vectors(std::string name, const std::vector<Vec<Dim>>& values) {
  DataArray a{std::move(name), 3, {}};
  a.values.reserve(values.size() * 3);
  for (const auto& v : values) {
    for (int d = 0; d < Dim; ++d) a.values.push_back(v[d]);
    if constexpr (Dim == 2) a.values.push_back(0.0);
  }
  return a;
}

template <int Dim>
std::vector<Vec<Dim>> DataArray::to_vectors() const {
  VELUM_CHECK(n_components == 3 || n_components == Dim,
              "array '{}' has {} components; a {}D vector array needs 3 or {}", name, n_components,
              Dim, Dim);
  std::vector<Vec<Dim>> out(n_tuples());
  for (std::size_t i = 0; i < out.size(); ++i)
    for (int d = 0; d < Dim; ++d)
      out[i][d] = values[i * static_cast<std::size_t>(n_components) + static_cast<std::size_t>(d)];
  return out;
}

namespace {
const DataArray& find_array(const std::vector<DataArray>& arrays, const std::string& name,
                            const char* kind) {
  for (const auto& a : arrays)
    if (a.name == name) return a;
  std::vector<std::string> names;
  for (const auto& a : arrays) names.push_back(a.name);
  const std::string hint = did_you_mean(name, names);
  throw Error(fmt::format("no {} array '{}'{}; the file has: {}", kind, name,
                          hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint),
                          names.empty() ? "none" : join(names)));
}

std::string extension_of(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}
} // namespace

template <int Dim>
const DataArray& MeshFile<Dim>::point_array(const std::string& name) const {
  return find_array(point_data, name, "point");
}
template <int Dim>
const DataArray& MeshFile<Dim>::cell_array(const std::string& name) const {
  return find_array(cell_data, name, "cell");
}

template <int Dim>
void write_mesh(const std::filesystem::path& path, const mesh::Mesh<Dim>& mesh,
                const std::vector<DataArray>& point_data, const std::vector<DataArray>& cell_data,
                const WriteOptions& opts) {
  const std::string ext = extension_of(path);
  if (ext == ".vtk") return write_vtk_legacy(path, mesh, point_data, cell_data, opts);
  if (ext == ".vtu") return write_vtu(path, mesh, point_data, cell_data, opts);
  throw Error(fmt::format("cannot write mesh '{}': unknown extension '{}' (use .vtk or .vtu)",
                          path.string(), ext));
}

template <int Dim>
MeshFile<Dim> read_mesh_file(const std::filesystem::path& path,
                             const std::filesystem::path& patch_path) {
  std::error_code ec;
  VELUM_CHECK(!std::filesystem::is_directory(path, ec),
              "cannot read mesh '{}': it is a folder, not a mesh file", path.string());
  VELUM_CHECK(patch_path.empty() || !std::filesystem::is_directory(patch_path, ec),
              "cannot read patch file '{}': it is a folder, not a patch file", patch_path.string());
  const std::string ext = extension_of(path);
  if (ext == ".vtk") return read_vtk_legacy<Dim>(path, patch_path);
  if (ext == ".vtu") return read_vtu<Dim>(path, patch_path);
  throw Error(fmt::format("cannot read mesh '{}': unknown extension '{}' (use .vtk or .vtu)",
                          path.string(), ext));
}

template <int Dim>
MeshFile<Dim> read_mesh_buffer(std::string contents, MeshFormat format, const std::string& name) {
  const detail::FileText f(name, std::move(contents));
  return format == MeshFormat::vtu ? detail::read_vtu<Dim>(f, {})
                                   : detail::read_vtk_legacy<Dim>(f, {});
}

template <int Dim>
mesh::Mesh<Dim> read_mesh(const std::filesystem::path& path,
                          const std::filesystem::path& patch_path) {
  return read_mesh_file<Dim>(path, patch_path).mesh;
}

// ---------------------------------------------------------------------------------------------
// Boundary-patch file.

void write_patch_file(const std::filesystem::path& path,
                      const std::map<std::string, std::vector<int>>& patches) {
  for (const auto& [name, nodes] : patches) {
    VELUM_CHECK(!name.empty() && std::all_of(name.begin(), name.end(),
                                             [](unsigned char c) {
                                               return std::isalnum(c) || c == '_' || c == '-';
                                             }),
                "cannot write patch file '{}': patch name '{}' must be letters, digits, '_' or '-'",
                path.string(), name);
  }
  write_file_atomically(path, [&](std::ostream& os) {
    os << "# velum boundary patches: node indices (0-based) of each named patch.\n"
          "# Forms: name = [i, j, ...] | name = i | name = { first = i, last = j } (3D boundary "
          "walk).\n[patches]\n";
    for (const auto& [name, nodes] : patches) {
      os << name << " = [";
      for (std::size_t k = 0; k < nodes.size(); ++k) os << (k ? ", " : "") << nodes[k];
      os << "]\n";
    }
  });
}

namespace {
std::string where(const std::string& file, const toml::source_region& r) {
  return fmt::format("{}:{}:{}", file, r.begin.line, r.begin.column);
}

const char* type_name(const toml::node& n) {
  if (n.is_string()) return "a string";
  if (n.is_floating_point()) return "a floating-point number";
  if (n.is_boolean()) return "a boolean";
  if (n.is_array()) return "an array";
  if (n.is_table()) return "a table";
  return "a date or time";
}

int patch_index(const std::string& file, const std::string& patch, const toml::node& n,
                int n_nodes) {
  const auto v = n.value<std::int64_t>();
  VELUM_CHECK(n.is_integer() && v.has_value(),
              "{}: patch '{}': node indices must be integers (got {})", where(file, n.source()),
              patch, type_name(n));
  VELUM_CHECK(*v >= 0 && *v < n_nodes,
              "{}: patch '{}' refers to node {}, but the mesh has {} nodes",
              where(file, n.source()), patch, *v, n_nodes);
  return static_cast<int>(*v);
}
} // namespace

namespace {
/// next[v]: the node after v along the boundary (-1 if v is not on it). Walks first..last.
std::vector<int> boundary_walk(const std::vector<int>& next, int first, int last,
                               const std::function<void(const std::string&)>& fail) {
  if (next[static_cast<std::size_t>(first)] < 0)
    fail(fmt::format("first node {} is not on the boundary", first));
  if (next[static_cast<std::size_t>(last)] < 0)
    fail(fmt::format("last node {} is not on the boundary", last));
  std::vector<int> nodes{first};
  int v = first;
  while (v != last) {
    v = next[static_cast<std::size_t>(v)];
    if (v == first || nodes.size() > next.size())
      fail(fmt::format("node {} cannot be reached from node {} along the boundary (they lie on "
                       "different boundary loops)",
                       last, first));
    nodes.push_back(v);
  }
  return nodes;
}

/// The thesis's plain-text layout (ch. 3.5): a line with a patch name, then a line with its
/// boundary node (2D) or the first and last node of its boundary stretch (3D). '#' starts a
/// comment.
std::map<std::string, std::vector<int>>
read_thesis_patches(const detail::FileText& f, int dim, int n_nodes, const std::vector<int>& next) {
  std::map<std::string, std::vector<int>> out;
  std::size_t pos = 0;
  std::string name;
  std::size_t name_at = 0;
  while (pos < f.size()) {
    const std::size_t line_start = pos;
    const std::size_t nl = f.data().find('\n', pos);
    const std::size_t end = nl == std::string_view::npos ? f.size() : nl;
    pos = end + 1;
    std::string_view line = f.data().substr(line_start, end - line_start);
    if (const auto hash = line.find('#'); hash != std::string_view::npos)
      line = line.substr(0, hash);
    std::vector<std::string_view> tok;
    for (std::size_t k = 0; k < line.size();) {
      while (k < line.size() && std::isspace(static_cast<unsigned char>(line[k]))) ++k;
      const std::size_t b = k;
      while (k < line.size() && !std::isspace(static_cast<unsigned char>(line[k]))) ++k;
      if (k > b) tok.push_back(line.substr(b, k - b));
    }
    if (tok.empty()) continue;
    auto fail = [&](const std::string& msg) { f.fail_at_line(line_start, msg); };
    if (line.find('=') != std::string_view::npos || tok[0].front() == '[')
      fail("this looks like TOML, but the thesis's plain-text patch layout is read for files not "
           "ending in .toml; rename the file to *.toml");
    if (name.empty()) {
      if (tok.size() != 1) fail("expected a patch name alone on its line");
      name = std::string(tok[0]);
      name_at = line_start;
      if (out.count(name)) fail(fmt::format("patch '{}' appears twice", name));
      continue;
    }
    const std::size_t want = dim == 2 ? 1 : 2;
    if (tok.size() != want)
      fail(fmt::format("patch '{}': expected {} ({}D), got {} values", name,
                       dim == 2 ? "one boundary node" : "the first and last boundary node", dim,
                       tok.size()));
    std::vector<int> v;
    for (const auto t : tok) {
      long long x = 0;
      if (!detail::parse_int(t, x))
        fail(fmt::format("patch '{}': '{}' is not a node index", name, t));
      if (x < 0 || x >= n_nodes)
        fail(fmt::format("patch '{}' refers to node {}, but the mesh has {} nodes", name, x,
                         n_nodes));
      v.push_back(static_cast<int>(x));
    }
    out[name] = dim == 2 ? v : boundary_walk(next, v[0], v[1], [&](const std::string& m) {
      fail(fmt::format("patch '{}': {}", name, m));
    });
    name.clear();
  }
  if (!name.empty())
    f.fail_at_line(name_at, fmt::format("patch '{}' has no node line after it", name));
  return out;
}
} // namespace

template <int Dim>
std::map<std::string, std::vector<int>> read_patch_file(const std::filesystem::path& path,
                                                        const mesh::Topology<Dim>& topology) {
  const std::string file = path.string();
  detail::FileText text(path, std::uintmax_t{1} << 28);
  const int n_nodes = topology.n_nodes();
  // 3D boundary walk: each boundary node has one outgoing boundary edge (a -> b as in face f0).
  std::vector<int> next(static_cast<std::size_t>(n_nodes), -1);
  if constexpr (Dim == 3)
    for (int e : topology.boundary_edges()) {
      const auto& ed = topology.edges()[static_cast<std::size_t>(e)];
      next[static_cast<std::size_t>(ed.a)] = ed.b;
    }
  if (extension_of(path) != ".toml") return read_thesis_patches(text, Dim, n_nodes, next);
  toml::table root;
  const config::TomlGuard guarded = config::guard_toml_text(text.data());
  VELUM_CHECK(guarded.ok(), "{}:{}", file, guarded.problem(text.data()));
  try {
    root = toml::parse(guarded.text, file);
  } catch (const toml::parse_error& e) {
    throw Error(fmt::format("{}: {}", where(file, e.source()), e.description()));
  }
  for (const auto& [key, node] : root) {
    if (key.str() == "patches") continue;
    const std::string hint = did_you_mean(key.str(), {"patches"});
    throw Error(fmt::format("{}: unknown key '{}'{}; a patch file has one table [patches]",
                            where(file, key.source()), key.str(),
                            hint.empty() ? "" : fmt::format(" (did you mean 'patches'?)")));
  }
  const toml::table* table = root["patches"].as_table();
  VELUM_CHECK(table != nullptr, "{}: no [patches] table (expected '[patches]' then 'name = [..]')",
              file);
  std::map<std::string, std::vector<int>> out;
  for (const auto& [key, node] : *table) {
    const std::string name(key.str());
    std::vector<int> nodes;
    if (const auto* arr = node.as_array()) {
      for (const auto& item : *arr) nodes.push_back(patch_index(file, name, item, n_nodes));
    } else if (node.is_integer()) {
      nodes.push_back(patch_index(file, name, node, n_nodes));
    } else if (const auto* range = node.as_table()) {
      for (const auto& [k, v] : *range) {
        const std::string ks(k.str());
        if (ks == "first" || ks == "last") continue;
        const std::string hint = did_you_mean(ks, {"first", "last"});
        throw Error(fmt::format("{}: patch '{}': unknown key '{}'{}; a range has first and last",
                                where(file, k.source()), name, ks,
                                hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint)));
      }
      const toml::node* first = range->get("first");
      const toml::node* last = range->get("last");
      VELUM_CHECK(first && last, "{}: patch '{}': a range needs both 'first' and 'last'",
                  where(file, node.source()), name);
      const int a = patch_index(file, name, *first, n_nodes);
      const int b = patch_index(file, name, *last, n_nodes);
      if constexpr (Dim == 2) {
        throw Error(fmt::format("{}: patch '{}': first/last ranges are for 3D surfaces; list the "
                                "nodes of a curve explicitly",
                                where(file, node.source()), name));
      } else {
        // (An init-capture: clang before 16 cannot capture a structured binding.)
        nodes = boundary_walk(next, a, b, [&, &at = node](const std::string& m) {
          throw Error(fmt::format("{}: patch '{}': {}", where(file, at.source()), name, m));
        });
      }
    } else {
      throw Error(fmt::format(
          "{}: patch '{}' must be a list of node indices, one index, or {{ first = i, last = j }}",
          where(file, node.source()), name));
    }
    VELUM_CHECK(!nodes.empty(), "{}: patch '{}' is empty", where(file, node.source()), name);
    std::vector<int> sorted = nodes;
    std::sort(sorted.begin(), sorted.end());
    const auto dup = std::adjacent_find(sorted.begin(), sorted.end());
    VELUM_CHECK(dup == sorted.end(), "{}: patch '{}' lists node {} twice",
                where(file, node.source()), name, dup == sorted.end() ? -1 : *dup);
    out[name] = std::move(nodes);
  }
  return out;
}

namespace detail {

template <int Dim>
MeshFile<Dim> assemble(const FileText& file, const std::vector<double>& xyz,
                       const std::vector<std::array<int, Dim>>& cells,
                       std::vector<DataArray> point_data, std::vector<DataArray> cell_data,
                       const std::filesystem::path& patch_path, const std::string& cells_where) {
  MeshFile<Dim> out;
  const std::size_t n_points = xyz.size() / 3;
  out.mesh.points.resize(n_points);
  for (std::size_t i = 0; i < n_points; ++i) {
    for (int d = 0; d < Dim; ++d) out.mesh.points[i][d] = xyz[3 * i + static_cast<std::size_t>(d)];
    if constexpr (Dim == 2)
      if (xyz[3 * i + 2] != 0.0)
        file.fail(fmt::format("point {} has z = {}, but a 2D mesh must lie in the plane z = 0", i,
                              xyz[3 * i + 2]));
  }
  try {
    out.mesh.topology = mesh::Topology<Dim>::from_cells(static_cast<int>(n_points), cells);
  } catch (const Error& e) {
    throw Error(fmt::format("{}: {}: {}", file.name(), cells_where, e.what()));
  }
  if (!patch_path.empty()) {
    auto patches = read_patch_file<Dim>(patch_path, *out.mesh.topology);
    out.mesh.topology = out.mesh.topology->with_patches(std::move(patches));
  }
  std::set<std::string> names;
  for (const auto* list : {&point_data, &cell_data}) {
    names.clear();
    // A name the writers refuse (e.g. 'a<b' in a legacy file, or 'a&lt;b' in a VTU) is refused
    // here already, so that whatever reads can be written again (found by fuzz_vtk_legacy).
    for (const auto& a : *list) check_array_name(a.name, file.name());
    for (const auto& a : *list)
      if (!names.insert(a.name).second)
        file.fail(fmt::format("two {} arrays are named '{}'",
                              list == &point_data ? "point" : "cell", a.name));
  }
  out.point_data = std::move(point_data);
  out.cell_data = std::move(cell_data);
  return out;
}

template MeshFile<2> assemble<2>(const FileText&, const std::vector<double>&,
                                 const std::vector<std::array<int, 2>>&, std::vector<DataArray>,
                                 std::vector<DataArray>, const std::filesystem::path&,
                                 const std::string&);
template MeshFile<3> assemble<3>(const FileText&, const std::vector<double>&,
                                 const std::vector<std::array<int, 3>>&, std::vector<DataArray>,
                                 std::vector<DataArray>, const std::filesystem::path&,
                                 const std::string&);
} // namespace detail

template DataArray DataArray::vectors<2>(std::string, const std::vector<Vec<2>>&);
template DataArray DataArray::vectors<3>(std::string, const std::vector<Vec<3>>&);
template std::vector<Vec<2>> DataArray::to_vectors<2>() const;
template std::vector<Vec<3>> DataArray::to_vectors<3>() const;
template struct MeshFile<2>;
template struct MeshFile<3>;
template void write_mesh(const std::filesystem::path&, const mesh::Mesh<2>&,
                         const std::vector<DataArray>&, const std::vector<DataArray>&,
                         const WriteOptions&);
template void write_mesh(const std::filesystem::path&, const mesh::Mesh<3>&,
                         const std::vector<DataArray>&, const std::vector<DataArray>&,
                         const WriteOptions&);
template MeshFile<2> read_mesh_file<2>(const std::filesystem::path&, const std::filesystem::path&);
template MeshFile<3> read_mesh_file<3>(const std::filesystem::path&, const std::filesystem::path&);
template MeshFile<2> read_mesh_buffer<2>(std::string, MeshFormat, const std::string&);
template MeshFile<3> read_mesh_buffer<3>(std::string, MeshFormat, const std::string&);
template mesh::Mesh<2> read_mesh<2>(const std::filesystem::path&, const std::filesystem::path&);
template mesh::Mesh<3> read_mesh<3>(const std::filesystem::path&, const std::filesystem::path&);
template std::map<std::string, std::vector<int>> read_patch_file<2>(const std::filesystem::path&,
                                                                    const mesh::Topology<2>&);
template std::map<std::string, std::vector<int>> read_patch_file<3>(const std::filesystem::path&,
                                                                    const mesh::Topology<3>&);

} // namespace velum::io
