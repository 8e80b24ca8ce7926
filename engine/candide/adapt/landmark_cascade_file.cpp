#include "candide/adapt/landmark_cascade_file.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace candide {

namespace {

// A malformed file: the reader's one way out, turned into `why` at the top.
struct Malformed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The file's bytes, mapped read-only and paged in at once (one call instead of a page
// fault per 4 KiB, which is what costs here).
class MappedFile {
 public:
  explicit MappedFile(const std::string& path) {
    const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw Malformed("it cannot be opened");
    struct stat st;
    if (::fstat(fd, &st) != 0 || st.st_size <= 0) {
      ::close(fd);
      throw Malformed("it is empty");
    }
    size_ = size_t(st.st_size);
    void* map = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    ::close(fd);
    if (map == MAP_FAILED) throw Malformed("it cannot be mapped into memory");
    data_ = static_cast<const uint8_t*>(map);
  }
  ~MappedFile() { ::munmap(const_cast<uint8_t*>(data_), size_); }
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;
  const uint8_t* data() const { return data_; }
  size_t size() const { return size_; }

 private:
  const uint8_t* data_ = nullptr;
  size_t size_ = 0;
};

// Room for `floats` floats in one anonymous mapping, backed by huge pages where the kernel
// allows it (the leaf values are 65 MB: 33 faults instead of 16 000). Only what is written
// is ever backed by memory.
std::shared_ptr<float> float_block(size_t floats) {
  const size_t bytes = std::max<size_t>(floats, 1) * sizeof(float);
  void* map = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (map == MAP_FAILED) throw std::bad_alloc();
#ifdef MADV_HUGEPAGE
  ::madvise(map, bytes, MADV_HUGEPAGE);
#endif
  return std::shared_ptr<float>(static_cast<float*>(map), [bytes](float* p) { ::munmap(p, bytes); });
}

// dlib's serialisation, read from memory (see the header for the format).
class Reader {
 public:
  Reader(const uint8_t* begin, const uint8_t* end) : p_(begin), end_(end) {}

  uint64_t unsigned_int() {
    const unsigned control = byte();
    // dlib masks the control byte with 0x8F: a set sign bit makes it too long, hence invalid.
    if (control & 0x80) throw Malformed("it holds a negative count");
    return magnitude(control & 0x0F);
  }
  int64_t signed_int(unsigned max_bytes = 8) {
    const unsigned control = byte();
    const unsigned size = control & 0x0F;
    if (size > max_bytes) throw Malformed("it holds an integer too long for its field");
    const uint64_t m = magnitude(size);
    return (control & 0x80) ? -int64_t(m) : int64_t(m);
  }
  float real() {
    // dlib's oldest files wrote numbers as text; their first byte has one of these bits set.
    if (p_ != end_ && (*p_ & 0x70) != 0) throw Malformed("it writes its numbers in dlib's old text form");
    const int64_t mantissa = signed_int();
    const int exponent = int(int16_t(signed_int(2)));
    constexpr int kInf = 32000, kMinusInf = 32001;  // dlib's float_details markers
    if (exponent < kInf) return std::ldexp(float(mantissa), exponent);
    if (exponent == kInf) return std::numeric_limits<float>::infinity();
    if (exponent == kMinusInf) return -std::numeric_limits<float>::infinity();
    return std::numeric_limits<float>::quiet_NaN();
  }
  // n floats. The common record — control 0x03/0x83, 3 mantissa bytes, control 0x81 and one
  // exponent byte e, i.e. ±m·2^−e with m < 2^24 — is decoded from one 8-byte load: m is exact
  // as a float, and for e ≤ 125 so is m·2^−e (a normal float), which is what ldexp gives.
  // Anything else takes the general path.
  void reals(float* out, size_t n) {
    const uint8_t* p = p_;  // a local, so that the loop keeps it in a register
    for (size_t i = 0; i < n; ++i) {
      uint64_t word = 0;
      if (end_ - p >= 8) std::memcpy(&word, p, sizeof word);  // little-endian: p[0] lowest
      const unsigned e = unsigned(word >> 40) & 0xFF;
      if ((word & 0x000000FF0000007Full) == 0x0000008100000003ull && e <= 125) {
        const uint32_t bits = (127u - e) << 23;  // 2^−e as a float
        float scale;
        std::memcpy(&scale, &bits, sizeof scale);
        const int32_t m = int32_t((word >> 8) & 0xFFFFFF);
        out[i] = float((word & 0x80) ? -m : m) * scale;  // −0 stays +0, as in ldexp
        p += 6;
      } else {
        p_ = p;
        out[i] = real();
        p = p_;
      }
    }
    p_ = p;
  }
  // A float column (dlib::matrix<float,0,1>): its rows, then its values into `out`.
  uint64_t column_size() {
    int64_t rows = signed_int(), cols = signed_int();
    if (rows < 0 || cols < 0) rows = -rows, cols = -cols;  // dlib's newer format negates them
    if (cols != 1) throw Malformed("a shape vector is not a column");
    return uint64_t(rows);
  }
  uint64_t count(uint64_t limit, const char* what) {
    const uint64_t n = unsigned_int();
    if (n > limit) throw Malformed(std::string("it holds an implausible number of ") + what);
    return n;
  }
  bool at_end() const { return p_ == end_; }
  size_t left() const { return size_t(end_ - p_); }

 private:
  unsigned byte() {
    if (p_ == end_) throw Malformed("it is truncated");
    return *p_++;
  }
  uint64_t magnitude(unsigned size) {
    if (size == 0 || size > 8) throw Malformed("it holds an integer of invalid length");
    if (size_t(end_ - p_) < size) throw Malformed("it is truncated");
    uint64_t v = 0;
    for (unsigned i = size; i-- > 0;) v = v << 8 | p_[i];
    p_ += size;
    return v;
  }
  const uint8_t* p_;
  const uint8_t* end_;
};

LandmarkCascade read(const MappedFile& file) {
  Reader in(file.data(), file.data() + file.size());
  if (in.signed_int() != 1) throw Malformed("it is not version 1 of dlib's shape predictor");
  const uint64_t n = in.column_size();
  if (n == 0 || n % 2 != 0 || n > 2 * 4096) throw Malformed("its initial shape has an odd or implausible size");
  std::vector<float> initial(n);
  in.reals(initial.data(), n);

  // Every byte left could at most hold a quarter as many floats: that many is reserved, and
  // only what the leaves fill is ever touched.
  const std::shared_ptr<float> leaves = float_block(in.left() / 4);
  uint64_t leaf_floats = 0;
  const uint64_t leaf_room = in.left() / 4;
  std::vector<LandmarkCascade::Level> levels(in.count(1000, "cascade levels"));
  std::vector<LandmarkCascade::Tree> trees;
  std::vector<LandmarkCascade::Split> splits;
  int depth = -1;
  for (LandmarkCascade::Level& level : levels) {
    level.tree_begin = uint32_t(trees.size());
    level.tree_count = uint32_t(in.count(1u << 20, "trees"));
    for (uint32_t t = 0; t < level.tree_count; ++t) {
      LandmarkCascade::Tree tree{uint32_t(splits.size()), leaf_floats};
      const uint64_t split_count = in.count(1u << 20, "splits");
      for (uint64_t s = 0; s < split_count; ++s) {
        const uint64_t a = in.unsigned_int(), b = in.unsigned_int();
        if (a > UINT32_MAX || b > UINT32_MAX) throw Malformed("a split reads a feature out of range");
        splits.push_back({uint32_t(a), uint32_t(b), in.real()});
      }
      const uint64_t leaf_count = in.count(1u << 21, "leaves");
      // A complete tree, as dlib's trainer makes them and as LandmarkCascade walks them.
      if (leaf_count != split_count + 1 || (leaf_count & (leaf_count - 1)) != 0 || leaf_count < 2)
        throw Malformed("a tree is not a complete binary tree");
      const int tree_depth = __builtin_ctzll(leaf_count);
      if (depth >= 0 && tree_depth != depth) throw Malformed("its trees have different depths");
      depth = tree_depth;
      for (uint64_t l = 0; l < leaf_count; ++l) {
        if (in.column_size() != n) throw Malformed("a leaf's size is not the shape's");
        if (leaf_floats + n > leaf_room) throw Malformed("it is truncated");
        in.reals(leaves.get() + leaf_floats, n);
        leaf_floats += n;
      }
      trees.push_back(tree);
    }
  }
  if (in.count(1000, "cascade levels") != levels.size()) throw Malformed("its anchor lists do not match its levels");
  for (LandmarkCascade::Level& level : levels) {
    level.anchor.resize(in.count(1u << 20, "feature pixels"));
    for (uint32_t& a : level.anchor) {
      const uint64_t v = in.unsigned_int();
      if (v >= n / 2) throw Malformed("a feature pixel's anchor is not a shape point");
      a = uint32_t(v);
    }
    for (uint32_t t = level.tree_begin; t < level.tree_begin + level.tree_count; ++t)
      for (uint32_t s = trees[t].split_begin; s < trees[t].split_begin + (1u << depth) - 1; ++s)
        if (splits[s].first >= level.anchor.size() || splits[s].second >= level.anchor.size())
          throw Malformed("a split reads a feature out of range");
  }
  if (in.count(1000, "cascade levels") != levels.size()) throw Malformed("its offset lists do not match its levels");
  for (LandmarkCascade::Level& level : levels) {
    if (in.unsigned_int() != level.anchor.size()) throw Malformed("its offsets do not match its anchors");
    level.dx.resize(level.anchor.size());
    level.dy.resize(level.anchor.size());
    for (size_t i = 0; i < level.anchor.size(); ++i) {
      level.dx[i] = in.real();
      level.dy[i] = in.real();
    }
  }
  if (!in.at_end()) throw Malformed("it has bytes after the model");
  if (levels.empty() || depth < 1) throw Malformed("it holds no trees");
  return LandmarkCascade(int(n / 2), std::move(initial), std::move(levels), std::move(trees), std::move(splits), depth,
                         leaves, leaf_floats);
}

}  // namespace

std::optional<LandmarkCascade> read_landmark_cascade(const std::string& file, std::string* why) {
  try {
    const MappedFile mapped(file);
    return read(mapped);
  } catch (const Malformed& e) {
    if (why) *why = e.what();
  } catch (const std::bad_alloc&) {
    if (why) *why = "there is not enough memory for it";
  }
  return std::nullopt;
}

}  // namespace candide
