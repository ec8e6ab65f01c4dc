#include "velum/io/probes.hpp"

#include "velum/core/atomic_file.hpp"
#include "velum/core/error.hpp"
#include "velum/core/strings.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <set>

namespace velum::io {

void ProbeWriter::check_columns() const {
  const std::string file = path_.string();
  VELUM_CHECK(!columns_.empty(), "{}: a probe file needs at least one column", file);
  std::set<std::string> seen;
  for (const auto& c : columns_) {
    VELUM_CHECK(!c.empty(), "{}: a probe column has an empty name", file);
    VELUM_CHECK(c.find_first_of(",\"\n\r") == std::string::npos,
                "{}: probe column '{}' contains a comma, quote or line break", file, c);
    VELUM_CHECK(seen.insert(c).second, "{}: probe column '{}' appears twice", file, c);
  }
}

ProbeWriter::ProbeWriter(std::filesystem::path path, std::vector<std::string> columns)
    : path_(std::move(path)), columns_(std::move(columns)) {
  const std::string file = path_.string();
  check_columns();
  write_text_atomically(path_, join(columns_, ",") + "\n");
  out_.open(path_, std::ios::app);
  VELUM_CHECK(out_.good(), "cannot append to '{}': {}", file, std::strerror(errno));
}

ProbeWriter ProbeWriter::resume(std::filesystem::path path, std::vector<std::string> columns,
                                std::size_t n_rows) {
  return ProbeWriter(Resume{}, std::move(path), std::move(columns), n_rows);
}

ProbeWriter::ProbeWriter(Resume, std::filesystem::path path, std::vector<std::string> columns,
                         std::size_t n_rows)
    : path_(std::move(path)), columns_(std::move(columns)) {
  const std::string file = path_.string();
  check_columns();
  std::ifstream in(path_, std::ios::binary);
  VELUM_CHECK(in.good(), "cannot resume probes: '{}' cannot be read", file);
  std::string line, kept;
  VELUM_CHECK(static_cast<bool>(std::getline(in, line)), "cannot resume probes: '{}' is empty",
              file);
  VELUM_CHECK(line == join(columns_, ","),
              "cannot resume probes: the header of '{}' is '{}', but this run writes '{}'", file,
              line, join(columns_, ","));
  kept = line + "\n";
  std::size_t rows = 0;
  while (rows < n_rows && std::getline(in, line)) {
    VELUM_CHECK(!in.eof() || line.empty(),
                "cannot resume probes: row {} of '{}' is incomplete (no line end)", rows + 1, file);
    kept += line + "\n";
    ++rows;
  }
  VELUM_CHECK(rows == n_rows, "cannot resume probes: '{}' has {} rows, the checkpoint needs {}",
              file, rows, n_rows);
  in.close();
  write_text_atomically(path_, kept);
  out_.open(path_, std::ios::app);
  VELUM_CHECK(out_.good(), "cannot append to '{}': {}", file, std::strerror(errno));
  n_rows_ = n_rows;
}

void ProbeWriter::write_row(const std::vector<double>& values) {
  VELUM_CHECK(values.size() == columns_.size(), "{}: a row has {} values, but there are {} columns",
              path_.string(), values.size(), columns_.size());
  std::string line;
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (k) line += ',';
    const double v = values[k];
    if (std::isnan(v))
      line += "nan";
    else if (std::isinf(v))
      line += v > 0 ? "inf" : "-inf";
    else
      line += fmt::format("{:.17g}", v);
  }
  line += '\n';
  errno = 0;
  out_.write(line.data(), static_cast<std::streamsize>(line.size()));
  out_.flush();
  if (!out_.good()) throw Error(write_failure(path_, errno));
  ++n_rows_;
}

void ProbeWriter::write_named_row(const std::map<std::string, double>& values) {
  std::vector<double> row;
  row.reserve(columns_.size());
  for (const auto& c : columns_) {
    auto it = values.find(c);
    VELUM_CHECK(it != values.end(), "{}: the row lacks column '{}'", path_.string(), c);
    row.push_back(it->second);
  }
  for (const auto& [k, v] : values) {
    if (std::find(columns_.begin(), columns_.end(), k) != columns_.end()) continue;
    const std::string hint = did_you_mean(k, columns_);
    throw Error(fmt::format("{}: unknown probe column '{}'{}; columns: {}", path_.string(), k,
                            hint.empty() ? "" : fmt::format(" (did you mean '{}'?)", hint),
                            join(columns_)));
  }
  write_row(row);
}

} // namespace velum::io
