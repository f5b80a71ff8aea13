#pragma once
// Checkpoints: a run's whole state in a versioned binary archive, so a long run can be continued
// (`ssfsrvm run --resume DIR`) and a resumed seeded run gives the same traces bit for bit.
//
// File layout (little-endian as the machine writes it; a file from another byte order fails the magic):
//   8 bytes  magic "SSFSCKPT"
//   u32      format version (kCheckpointVersion)
//   u64      payload length in bytes
//   payload  written by CheckpointWriter: typed items, each preceded by a one-byte type code, and
//            named sections (tag()) so that a reader that is out of step says where
//   u64      FNV-1a 64 hash of the payload (a torn or corrupted file is refused, not half read)
// Doubles are stored as their bits: restoring gives the same numbers exactly.
//
// Random generators (std::mt19937_64 and the other standard engines) are stored through their
// operator<< / >> text (the standard's way to save an engine's full state): writer.engine(g),
// reader.engine(g).
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace ssfsrvm {

inline constexpr std::uint32_t kCheckpointVersion = 1;

class CheckpointWriter {
public:
  void u64(std::uint64_t v);
  void i64(std::int64_t v);
  void f64(double v);
  void boolean(bool v);
  void str(std::string_view s);
  // A named section: the reader checks the name (CheckpointReader::expect).
  void tag(std::string_view name);
  template <class Derived>
  void matrix(const Eigen::DenseBase<Derived>& m) {
    i64(static_cast<std::int64_t>(m.rows()));
    i64(static_cast<std::int64_t>(m.cols()));
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      for (Eigen::Index i = 0; i < m.rows(); ++i) f64(static_cast<double>(m(i, j)));
  }
  void doubles(const std::vector<double>& v);
  template <class Engine>
  void engine(const Engine& g) {
    std::ostringstream s;
    s << g;
    str(s.str());
  }
  // The items of another writer, as if written here (a part saved earlier, e.g. the last good step).
  void append(const CheckpointWriter& other) { buf_ += other.buf_; }
  const std::string& bytes() const { return buf_; }
  bool empty() const { return buf_.empty(); }

private:
  void raw(const void* p, std::size_t n);
  std::string buf_;
};

class CheckpointReader {
public:
  // `source` names the file in errors.
  CheckpointReader(std::string payload, std::string source);
  std::uint64_t u64();
  std::int64_t i64();
  double f64();
  bool boolean();
  std::string str();
  // Reads a section tag and throws InputError unless it is `name`.
  void expect(std::string_view name);
  template <class M>
  void matrix(M& m) {
    const std::int64_t r = i64(), c = i64();
    if (r < 0 || c < 0 || (M::RowsAtCompileTime != Eigen::Dynamic && r != M::RowsAtCompileTime) ||
        (M::ColsAtCompileTime != Eigen::Dynamic && c != M::ColsAtCompileTime) ||
        (c > 0 && static_cast<std::uint64_t>(r) > remaining() / 9 / static_cast<std::uint64_t>(c)))
      fail("a matrix of the wrong size");
    m.resize(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c));
    for (Eigen::Index j = 0; j < m.cols(); ++j)
      for (Eigen::Index i = 0; i < m.rows(); ++i) m(i, j) = f64();
  }
  std::vector<double> doubles();
  // A count of items about to be read, each at least `min_bytes` long: refused when the payload
  // cannot hold that many (a corrupted count must not allocate gigabytes).
  std::size_t count(std::size_t min_bytes = 1);
  template <class Engine>
  void engine(Engine& g) {
    std::istringstream s(str());
    s >> g;
    if (!s) fail("a random generator state that does not parse");
  }
  bool atEnd() const { return pos_ == buf_.size(); }
  std::size_t remaining() const { return buf_.size() - pos_; }
  const std::string& source() const { return source_; }
  [[noreturn]] void fail(const std::string& what) const;

private:
  void raw(void* p, std::size_t n, char type);
  std::string buf_, source_;
  std::size_t pos_ = 0;
};

// Writes the archive atomically: a temporary file next to `file`, flushed, then renamed over it, so
// a kill while writing leaves the previous checkpoint. Throws std::runtime_error when it cannot.
void writeCheckpointFile(const std::filesystem::path& file, const CheckpointWriter& w);
// Reads and checks magic, version, length and hash; InputError naming the file and what is wrong.
CheckpointReader readCheckpointFile(const std::filesystem::path& file);

}  // namespace ssfsrvm
