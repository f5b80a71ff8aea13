#include "solver/common/checkpoint.hpp"

#include <cstdio>
#include <cstring>
#include <fmt/format.h>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

#include "solver/common/error.hpp"

namespace ssfsrvm {

namespace {

constexpr char kMagic[8] = {'S', 'S', 'F', 'S', 'C', 'K', 'P', 'T'};
// Type codes: a reader out of step with the writer stops at the first item of another type.
constexpr char kU64 = 'u', kI64 = 'i', kF64 = 'd', kBool = 'b', kStr = 's', kTag = 't';

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

const char* typeName(char t) {
  switch (t) {
    case kU64: return "an unsigned integer";
    case kI64: return "an integer";
    case kF64: return "a number";
    case kBool: return "a flag";
    case kStr: return "a string";
    case kTag: return "a section name";
    default: return "an unknown item";
  }
}

}  // namespace

void CheckpointWriter::raw(const void* p, std::size_t n) { buf_.append(static_cast<const char*>(p), n); }
void CheckpointWriter::u64(std::uint64_t v) { buf_ += kU64, raw(&v, sizeof v); }
void CheckpointWriter::i64(std::int64_t v) { buf_ += kI64, raw(&v, sizeof v); }
void CheckpointWriter::f64(double v) { buf_ += kF64, raw(&v, sizeof v); }
void CheckpointWriter::boolean(bool v) {
  buf_ += kBool;
  buf_ += static_cast<char>(v ? 1 : 0);
}
void CheckpointWriter::str(std::string_view s) {
  buf_ += kStr;
  const std::uint64_t n = s.size();
  raw(&n, sizeof n);
  buf_.append(s);
}
void CheckpointWriter::tag(std::string_view name) {
  buf_ += kTag;
  const std::uint64_t n = name.size();
  raw(&n, sizeof n);
  buf_.append(name);
}
void CheckpointWriter::doubles(const std::vector<double>& v) {
  u64(v.size());
  for (double d : v) f64(d);
}

CheckpointReader::CheckpointReader(std::string payload, std::string source)
    : buf_(std::move(payload)), source_(std::move(source)) {}

void CheckpointReader::fail(const std::string& what) const {
  throw InputError(source_, fmt::format("corrupt or incompatible checkpoint: {} at byte {}", what, pos_));
}

void CheckpointReader::raw(void* p, std::size_t n, char type) {
  if (pos_ >= buf_.size()) fail(fmt::format("ends where {} was expected", typeName(type)));
  if (buf_[pos_] != type) fail(fmt::format("{} where {} was expected", typeName(buf_[pos_]), typeName(type)));
  if (buf_.size() - pos_ - 1 < n) fail(fmt::format("ends inside {}", typeName(type)));
  std::memcpy(p, buf_.data() + pos_ + 1, n);
  pos_ += 1 + n;
}
std::uint64_t CheckpointReader::u64() {
  std::uint64_t v = 0;
  raw(&v, sizeof v, kU64);
  return v;
}
std::int64_t CheckpointReader::i64() {
  std::int64_t v = 0;
  raw(&v, sizeof v, kI64);
  return v;
}
double CheckpointReader::f64() {
  double v = 0;
  raw(&v, sizeof v, kF64);
  return v;
}
bool CheckpointReader::boolean() {
  char c = 0;
  raw(&c, 1, kBool);
  return c != 0;
}
std::string CheckpointReader::str() {
  std::uint64_t n = 0;
  raw(&n, sizeof n, kStr);
  if (n > buf_.size() - pos_) fail("a string longer than the file");
  std::string s = buf_.substr(pos_, n);
  pos_ += n;
  return s;
}
void CheckpointReader::expect(std::string_view name) {
  std::uint64_t n = 0;
  raw(&n, sizeof n, kTag);
  if (n > buf_.size() - pos_) fail("a section name longer than the file");
  const std::string got = buf_.substr(pos_, n);
  if (got != name) fail(fmt::format("section '{}' where '{}' was expected", got, name));
  pos_ += n;
}
std::vector<double> CheckpointReader::doubles() {
  const std::size_t n = count(9);
  std::vector<double> v(n);
  for (auto& d : v) d = f64();
  return v;
}
std::size_t CheckpointReader::count(std::size_t min_bytes) {
  const std::uint64_t n = u64();
  if (n > remaining() / std::max<std::size_t>(min_bytes, 1)) fail(fmt::format("a count of {} items the file cannot hold", n));
  return static_cast<std::size_t>(n);
}

void writeCheckpointFile(const std::filesystem::path& file, const CheckpointWriter& w) {
  const std::filesystem::path tmp = file.string() + ".tmp";
  {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw std::runtime_error(fmt::format("{}: cannot write the checkpoint", tmp.string()));
    const std::string& p = w.bytes();
    const std::uint32_t version = kCheckpointVersion;
    const std::uint64_t n = p.size(), h = fnv1a(p);
    bool ok = std::fwrite(kMagic, 1, sizeof kMagic, f) == sizeof kMagic;
    ok = ok && std::fwrite(&version, sizeof version, 1, f) == 1;
    ok = ok && std::fwrite(&n, sizeof n, 1, f) == 1;
    ok = ok && (p.empty() || std::fwrite(p.data(), 1, p.size(), f) == p.size());
    ok = ok && std::fwrite(&h, sizeof h, 1, f) == 1;
    ok = ok && std::fflush(f) == 0;
    ok = ok && ::fsync(fileno(f)) == 0;  // on disk before the rename makes it the checkpoint
    ok = (std::fclose(f) == 0) && ok;
    if (!ok) {
      std::filesystem::remove(tmp);
      throw std::runtime_error(fmt::format("{}: writing the checkpoint failed (disk full?)", tmp.string()));
    }
  }
  std::filesystem::rename(tmp, file);
}

CheckpointReader readCheckpointFile(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::exists(file, ec))
    throw InputError(name, "no checkpoint there (a run writes DIR/checkpoint.bin every numerics.checkpoint_every "
                           "seconds of simulated time and when it is stopped)");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(name, "cannot read the checkpoint");
  std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  constexpr std::size_t head = sizeof kMagic + sizeof(std::uint32_t) + sizeof(std::uint64_t);
  if (all.size() < head + sizeof(std::uint64_t) || std::memcmp(all.data(), kMagic, sizeof kMagic) != 0)
    throw InputError(name, "not an ssfsrvm checkpoint (no SSFSCKPT header)");
  std::uint32_t version = 0;
  std::uint64_t n = 0, h = 0;
  std::memcpy(&version, all.data() + sizeof kMagic, sizeof version);
  std::memcpy(&n, all.data() + sizeof kMagic + sizeof version, sizeof n);
  if (version != kCheckpointVersion)
    throw InputError(name, fmt::format("checkpoint format version {}, this program reads version {}", version,
                                       kCheckpointVersion));
  if (n != all.size() - head - sizeof h)
    throw InputError(name, fmt::format("truncated checkpoint: the header announces {} bytes of state, the file holds {}",
                                       n, all.size() - head - std::min(all.size() - head, sizeof h)));
  std::memcpy(&h, all.data() + head + n, sizeof h);
  std::string payload = all.substr(head, n);
  if (fnv1a(payload) != h) throw InputError(name, "corrupt checkpoint: the state does not match its hash");
  return CheckpointReader(std::move(payload), name);
}

}  // namespace ssfsrvm
