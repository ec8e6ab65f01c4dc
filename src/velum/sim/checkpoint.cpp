#include "velum/sim/checkpoint.hpp"

#include "velum/core/atomic_file.hpp"
#include "velum/core/error.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <fstream>
#include <set>

#include <cerrno>
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace velum::sim {

namespace fs = std::filesystem;

namespace {

constexpr std::array<char, 8> kMagic{'V', 'E', 'L', 'U', 'M', 'C', 'K', 'P'};
constexpr std::uint32_t kByteOrderMark = 0x01020304u;
constexpr std::size_t kChecksumOffset = 56;
constexpr std::size_t kMaxName = 256;
enum : std::uint8_t { kReal = 1, kInt = 2, kText = 3 };

static_assert(std::endian::native == std::endian::little,
              "checkpoints store native little-endian values; add byte swapping for this host");

/// Emits the checkpoint's bytes in order to a sink (put_bytes(data, n)): one sequence of calls
/// for every use, so that the image in memory (serialize_checkpoint), the checksum pass and the
/// file stream (write_checkpoint, which never holds the whole image) cannot differ.
template <class Sink>
class Writer {
public:
  explicit Writer(Sink& s) : s_(s) {}
  template <class T>
  void put(const T& v) {
    s_.put_bytes(&v, sizeof(T));
  }
  void put_bytes(const void* data, std::size_t n) { s_.put_bytes(data, n); }
  void record(std::uint8_t kind, const std::string& name, std::uint64_t count, const void* data,
              std::size_t bytes) {
    VELUM_CHECK(!name.empty() && name.size() <= kMaxName,
                "checkpoint record name '{}' must have 1..{} characters", name, kMaxName);
    put(kind);
    put(static_cast<std::uint32_t>(name.size()));
    put_bytes(name.data(), name.size());
    put(count);
    put_bytes(data, bytes);
  }

private:
  Sink& s_;
};

/// The header's first kChecksumOffset bytes (the payload size included).
template <class Sink>
void emit_header_start(const Checkpoint& ck, std::uint64_t payload, Sink& sink) {
  Writer<Sink> w(sink);
  w.put_bytes(kMagic.data(), kMagic.size());
  w.put(ck.version);
  w.put(kByteOrderMark);
  w.put(static_cast<std::uint32_t>(ck.dimension));
  w.put(std::uint32_t{0});
  w.put(ck.case_hash);
  w.put(static_cast<std::int64_t>(ck.step));
  w.put(ck.time);
  w.put(payload);
}

/// The records after the header.
template <class Sink>
void emit_payload(const Checkpoint& ck, Sink& sink) {
  Writer<Sink> w(sink);
  for (const auto& [name, v] : ck.reals)
    w.record(kReal, name, v.size(), v.data(), v.size() * sizeof(double));
  for (const auto& [name, v] : ck.ints)
    w.record(kInt, name, v.size(), v.data(), v.size() * sizeof(std::int64_t));
  for (const auto& [name, t] : ck.texts) w.record(kText, name, t.size(), t.data(), t.size());
}

struct CountSink {
  std::uint64_t n = 0;
  void put_bytes(const void*, std::size_t k) { n += k; }
};
struct HashSink { // FNV-1a over the bytes, continuing from h
  std::uint64_t h;
  void put_bytes(const void* p, std::size_t k) {
    h = fnv1a64(std::span(static_cast<const std::byte*>(p), k), h);
  }
};
struct VectorSink {
  std::vector<std::byte> b;
  void put_bytes(const void* p, std::size_t k) {
    const auto* q = static_cast<const std::byte*>(p);
    b.insert(b.end(), q, q + k);
  }
};
struct StreamSink {
  std::ostream& os;
  void put_bytes(const void* p, std::size_t k) {
    os.write(static_cast<const char*>(p), static_cast<std::streamsize>(k));
  }
};

/// Payload size and checksum (fnv1a64 of the header start, continued over the payload).
std::pair<std::uint64_t, std::uint64_t> size_and_checksum(const Checkpoint& ck) {
  CountSink count;
  emit_payload(ck, count);
  HashSink hash{fnv1a64({})};
  emit_header_start(ck, count.n, hash);
  emit_payload(ck, hash);
  return {count.n, hash.h};
}

/// The whole file: header (with payload size and checksum from a first pass), then the records.
template <class Sink>
void emit_checkpoint(const Checkpoint& ck, Sink& sink) {
  const auto [payload, sum] = size_and_checksum(ck);
  emit_header_start(ck, payload, sink);
  Writer<Sink>(sink).put(sum);
  emit_payload(ck, sink);
}

/// Bounds-checked reads from the file image; every failure names the source and the offset.
class Reader {
public:
  Reader(std::span<const std::byte> b, const std::string& source) : b_(b), source_(source) {}
  template <class T>
  T get(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, b_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::span<const std::byte> take(std::size_t n, const char* what) {
    need(n, what);
    auto s = b_.subspan(pos_, n);
    pos_ += n;
    return s;
  }
  std::size_t pos() const { return pos_; }
  std::size_t left() const { return b_.size() - pos_; }
  [[noreturn]] void fail(const std::string& msg) const {
    throw Error(fmt::format("{}: corrupt checkpoint: {} (at byte {}); use another checkpoint or "
                            "start the run afresh",
                            source_, msg, pos_));
  }

private:
  void need(std::size_t n, const char* what) const {
    if (n > left()) fail(fmt::format("the {} needs {} bytes but only {} remain", what, n, left()));
  }
  std::span<const std::byte> b_;
  const std::string& source_;
  std::size_t pos_ = 0;
};

} // namespace

namespace {
template <class Map>
const typename Map::mapped_type& find_array(const Map& m, const std::string& name,
                                            std::size_t expected) {
  auto it = m.find(name);
  VELUM_CHECK(it != m.end(), "the checkpoint lacks '{}' (written by another case or build?)", name);
  VELUM_CHECK(expected == Checkpoint::npos || it->second.size() == expected,
              "checkpoint array '{}' has {} values, this case needs {}: the checkpoint belongs to "
              "another case",
              name, it->second.size(), expected);
  return it->second;
}
} // namespace

const std::vector<double>& Checkpoint::real(const std::string& name, std::size_t expected) const {
  return find_array(reals, name, expected);
}

const std::vector<std::int64_t>& Checkpoint::integers(const std::string& name,
                                                      std::size_t expected) const {
  return find_array(ints, name, expected);
}

const std::string& Checkpoint::text(const std::string& name) const {
  auto it = texts.find(name);
  VELUM_CHECK(it != texts.end(), "the checkpoint lacks '{}'", name);
  return it->second;
}

std::uint64_t fnv1a64(std::span<const std::byte> bytes, std::uint64_t seed) {
  std::uint64_t h = seed;
  for (std::byte b : bytes) {
    h ^= static_cast<std::uint64_t>(b);
    h *= 1099511628211ull;
  }
  return h;
}

std::uint64_t case_hash(std::string_view text) {
  // Drop the restart-changeable keys of the [run] table, line by line (the resolved case is
  // written by toml++: one "key = value" per line under a "[run]" header).
  static const std::set<std::string_view> ignored{"end_time", "checkpoint_interval",
                                                  "checkpoint_keep", "progress_every"};
  std::string kept;
  std::string_view table;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    const auto first = line.find_first_not_of(" \t");
    const std::string_view t = first == std::string_view::npos ? "" : line.substr(first);
    if (!t.empty() && t.front() == '[') {
      table = t;
    } else if (table == "[run]") {
      const auto eq = t.find('=');
      std::string_view key = t.substr(0, eq);
      while (!key.empty() && (key.back() == ' ' || key.back() == '\t')) key.remove_suffix(1);
      if (eq != std::string_view::npos && ignored.count(key)) continue;
    }
    kept.append(line);
    kept.push_back('\n');
  }
  return fnv1a64(std::as_bytes(std::span(kept.data(), kept.size())));
}

std::vector<std::byte> serialize_checkpoint(const Checkpoint& ck) {
  CountSink count;
  emit_payload(ck, count);
  VectorSink v;
  v.b.reserve(kCheckpointHeaderBytes + count.n);
  emit_checkpoint(ck, v);
  return std::move(v.b);
}

Checkpoint parse_checkpoint(std::span<const std::byte> bytes, const std::string& source) {
  if (bytes.size() < kCheckpointHeaderBytes)
    throw Error(fmt::format("{}: not a complete checkpoint: {} bytes, the header alone has {} "
                            "(truncated, or not a checkpoint file)",
                            source, bytes.size(), kCheckpointHeaderBytes));
  Reader r(bytes, source);
  const auto magic = r.take(kMagic.size(), "magic");
  if (std::memcmp(magic.data(), kMagic.data(), kMagic.size()) != 0)
    throw Error(fmt::format("{}: not a Velum checkpoint (no VELUMCKP signature)", source));
  Checkpoint ck;
  ck.version = r.get<std::uint32_t>("format version");
  const auto bom = r.get<std::uint32_t>("byte-order mark");
  if (ck.version != kCheckpointVersion)
    throw Error(fmt::format("{}: checkpoint format version {}, but this Velum reads version {}; "
                            "continue the run with the Velum that wrote it, or start afresh",
                            source, ck.version, kCheckpointVersion));
  if (bom != kByteOrderMark)
    throw Error(
        fmt::format("{}: the checkpoint was written on a machine of other byte order", source));
  const auto dim = r.get<std::uint32_t>("dimension");
  (void)r.get<std::uint32_t>("reserved field");
  ck.case_hash = r.get<std::uint64_t>("case hash");
  ck.step = static_cast<long>(r.get<std::int64_t>("step"));
  ck.time = r.get<double>("time");
  const auto payload = r.get<std::uint64_t>("payload size");
  const auto sum = r.get<std::uint64_t>("checksum");
  if (payload != r.left())
    throw Error(fmt::format("{}: the checkpoint is {} ({} payload bytes, the header says {}); "
                            "it was not written completely or was altered",
                            source, payload > r.left() ? "truncated" : "too long", r.left(),
                            payload));
  const std::uint64_t actual =
      fnv1a64(bytes.subspan(kCheckpointHeaderBytes), fnv1a64(bytes.first(kChecksumOffset)));
  if (actual != sum)
    throw Error(fmt::format("{}: checksum mismatch (stored {:016x}, computed {:016x}): the "
                            "checkpoint is corrupted; use an earlier one",
                            source, sum, actual));
  if (dim != 2 && dim != 3) r.fail(fmt::format("dimension {} (expected 2 or 3)", dim));
  ck.dimension = static_cast<int>(dim);
  while (r.left() > 0) {
    const auto kind = r.get<std::uint8_t>("record kind");
    const auto len = r.get<std::uint32_t>("record name length");
    if (len == 0 || len > kMaxName) r.fail(fmt::format("record name length {}", len));
    const auto nb = r.take(len, "record name");
    std::string name(reinterpret_cast<const char*>(nb.data()), len);
    const auto count = r.get<std::uint64_t>("record size");
    const std::size_t unit = kind == kText ? 1 : 8;
    if (kind != kReal && kind != kInt && kind != kText)
      r.fail(fmt::format("record '{}' has unknown kind {}", name, kind));
    if (count > r.left() / unit)
      r.fail(fmt::format("record '{}' claims {} values but only {} bytes remain", name, count,
                         r.left()));
    const auto data = r.take(static_cast<std::size_t>(count) * unit, "record data");
    bool fresh = false;
    if (kind == kReal) {
      std::vector<double> v(static_cast<std::size_t>(count));
      // An empty record (e.g. an empty probe history) has no data pointer: memcpy(nullptr, ..)
      // is undefined even for 0 bytes (found by fuzz_checkpoint under UBSan).
      if (!data.empty()) std::memcpy(v.data(), data.data(), data.size());
      fresh = ck.reals.emplace(name, std::move(v)).second;
    } else if (kind == kInt) {
      std::vector<std::int64_t> v(static_cast<std::size_t>(count));
      if (!data.empty()) std::memcpy(v.data(), data.data(), data.size());
      fresh = ck.ints.emplace(name, std::move(v)).second;
    } else {
      fresh =
          ck.texts
              .emplace(name, std::string(reinterpret_cast<const char*>(data.data()), data.size()))
              .second;
    }
    if (!fresh) r.fail(fmt::format("record '{}' appears twice", name));
  }
  return ck;
}

void write_checkpoint(std::ostream& os, const Checkpoint& ck, const std::string& name) {
  // Streamed record by record after a checksum pass over the arrays: the file image is never
  // held in memory (for a 3D run it is as large as the fluid state, which the checkpoint's
  // arrays already copy).
  StreamSink out{os};
  errno = 0;
  emit_checkpoint(ck, out);
  os.flush();
  if (!os.good())
    throw Error(write_failure(name, errno) +
                "; free space and resume from the previous checkpoint");
}

void write_checkpoint(const fs::path& path, const Checkpoint& ck) {
  write_file_atomically(
      path, [&](std::ostream& os) { write_checkpoint(os, ck, path.string()); }, true);
}

Checkpoint read_checkpoint(const fs::path& path) {
  std::error_code ec;
  VELUM_CHECK(fs::is_regular_file(path, ec), "checkpoint '{}' does not exist (or is not a file)",
              path.string());
  // Mapped read-only rather than copied into memory: the records are copied out once into the
  // Checkpoint's arrays, and the file's pages stay page cache the kernel may drop (for a 3D run
  // the file is as large as the fluid state).
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  VELUM_CHECK(fd >= 0, "cannot read checkpoint '{}': {}", path.string(), std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int e = errno;
    ::close(fd);
    throw Error(fmt::format("cannot read checkpoint '{}': {}", path.string(), std::strerror(e)));
  }
  const auto size = static_cast<std::size_t>(st.st_size);
  if (size == 0) { // nothing to map; the parser names the problem
    ::close(fd);
    return parse_checkpoint({}, path.string());
  }
  void* map = ::mmap(nullptr, size, PROT_READ, MAP_PRIVATE, fd, 0);
  const int map_errno = errno;
  ::close(fd); // the mapping keeps the file open
  VELUM_CHECK(map != MAP_FAILED, "cannot map checkpoint '{}' ({} bytes): {}", path.string(), size,
              std::strerror(map_errno));
  ::madvise(map, size, MADV_SEQUENTIAL);
  struct Unmap {
    void* p;
    std::size_t n;
    ~Unmap() { ::munmap(p, n); }
  } unmap{map, size};
  return parse_checkpoint(std::span(static_cast<const std::byte*>(map), size), path.string());
}

std::string checkpoint_name(long step) {
  return fmt::format("checkpoint_{:05d}", step);
}

long checkpoint_step(const std::string& name) {
  constexpr std::string_view prefix = "checkpoint_";
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return -1;
  const std::string digits = name.substr(prefix.size());
  if (digits.size() > 18 ||
      !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return -1;
  return std::stol(digits);
}

void prune_checkpoints(const fs::path& dir, long current_step, int keep) {
  std::vector<std::pair<long, fs::path>> found;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const long s = checkpoint_step(e.path().filename().string());
    if (s >= 0 && s <= current_step && e.is_regular_file(ec)) found.emplace_back(s, e.path());
  }
  std::sort(found.begin(), found.end());
  const auto n_keep = static_cast<std::size_t>(std::max(keep, 1));
  for (std::size_t i = 0; i + n_keep < found.size(); ++i) fs::remove(found[i].second, ec);
}

} // namespace velum::sim
