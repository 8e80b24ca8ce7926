#include "candide/adapt/landmark_cascade_cache.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "candide/adapt/landmark_cascade_file.h"

namespace candide {

namespace {

// The cache's layout: this header, then the initial shape (2·parts floats), per level its
// first tree, tree count and anchor count (3 uint32), every level's anchors (uint32), then
// their dx and dy (floats), the trees (split_begin uint32, leaf_begin uint64), the splits
// (first, second uint32, threshold float), and at leaf_offset (page aligned, so that the leaf
// values are used where they are mapped) the leaf values. Native byte order: the cache is the
// machine's own, and a header from another layout fails the magic or the sizes.
constexpr char kMagic[8] = {'C', 'N', 'D', 'L', 'M', 'C', '1', '\0'};
struct Header {
  char magic[8];
  uint64_t key;
  uint32_t parts, depth, levels, reserved;
  uint64_t trees, splits, anchors, leaf_floats, leaf_offset, total_size;
};
constexpr uint64_t kPage = 4096;

uint64_t fnv1a(const void* data, size_t n, uint64_t h = 0xcbf29ce484222325ull) {
  const auto* p = static_cast<const uint8_t*>(data);
  for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 0x100000001b3ull;
  return h;
}

// The model file's key: its size, modification time and its first and last 64 KiB, so that a
// replaced model (another version, another predictor) never meets the old one's cache.
std::optional<uint64_t> key_of(const std::string& file) {
  struct stat st;
  if (::stat(file.c_str(), &st) != 0) return std::nullopt;
  uint64_t h = fnv1a(&st.st_size, sizeof st.st_size);
  h = fnv1a(&st.st_mtim.tv_sec, sizeof st.st_mtim.tv_sec, h);
  h = fnv1a(&st.st_mtim.tv_nsec, sizeof st.st_mtim.tv_nsec, h);
  std::ifstream in(file, std::ios::binary);
  std::string bytes(64 * 1024, '\0');
  for (const std::streamoff at : {std::streamoff(0), std::max<std::streamoff>(0, st.st_size - 64 * 1024)}) {
    in.seekg(at);
    in.read(&bytes[0], std::streamsize(bytes.size()));
    h = fnv1a(bytes.data(), size_t(in.gcount()), h);
    in.clear();
  }
  return h;
}

std::string cache_directory() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg && *xdg) return std::string(xdg) + "/candide";
  const char* home = std::getenv("HOME");
  if (home && *home) return std::string(home) + "/.cache/candide";
  return {};
}

// A read-only mapping of the whole cache, paged in at once; it owns the leaf values.
struct Mapping {
  const uint8_t* data = nullptr;
  size_t size = 0;
  ~Mapping() {
    if (data) ::munmap(const_cast<uint8_t*>(data), size);
  }
};

// Reads sections of a mapped cache front to back; false once one would run past `end`.
class Sections {
 public:
  Sections(const uint8_t* begin, const uint8_t* end) : p_(begin), end_(end) {}
  template <typename T>
  bool take(T* out, size_t n) {
    if (size_t(end_ - p_) / sizeof(T) < n) return false;
    std::memcpy(out, p_, n * sizeof(T));
    p_ += n * sizeof(T);
    return true;
  }

 private:
  const uint8_t* p_;
  const uint8_t* end_;
};

// The cascade in a mapped cache with key `key`, every index the prediction follows checked.
std::optional<LandmarkCascade> from_cache(const std::shared_ptr<Mapping>& map, uint64_t key) {
  Header h;
  if (map->size < sizeof h) return std::nullopt;
  std::memcpy(&h, map->data, sizeof h);
  if (std::memcmp(h.magic, kMagic, sizeof kMagic) != 0 || h.key != key || h.total_size != map->size) return std::nullopt;
  if (h.parts < 1 || h.parts > 4096 || h.depth < 1 || h.depth > 20 || h.levels < 1 || h.levels > 1000) return std::nullopt;
  if (h.leaf_offset % kPage != 0 || h.leaf_offset > h.total_size || (h.total_size - h.leaf_offset) / 4 != h.leaf_floats ||
      (h.total_size - h.leaf_offset) % 4 != 0)
    return std::nullopt;
  Sections in(map->data + sizeof h, map->data + h.leaf_offset);
  const uint32_t n = 2 * h.parts, splits_per_tree = (1u << h.depth) - 1;
  std::vector<float> initial(n);
  std::vector<uint32_t> table(3 * size_t(h.levels));
  if (!in.take(initial.data(), n) || !in.take(table.data(), table.size())) return std::nullopt;
  std::vector<LandmarkCascade::Level> levels(h.levels);
  uint64_t trees_seen = 0, anchors_seen = 0;
  for (uint32_t k = 0; k < h.levels; ++k) {
    LandmarkCascade::Level& level = levels[k];
    level.tree_begin = table[3 * k];
    level.tree_count = table[3 * k + 1];
    if (level.tree_begin != trees_seen) return std::nullopt;
    trees_seen += level.tree_count;
    anchors_seen += table[3 * k + 2];
  }
  if (trees_seen != h.trees || anchors_seen != h.anchors) return std::nullopt;
  for (uint32_t k = 0; k < h.levels; ++k) {
    levels[k].anchor.resize(table[3 * k + 2]);
    if (!in.take(levels[k].anchor.data(), levels[k].anchor.size())) return std::nullopt;
    for (const uint32_t a : levels[k].anchor)
      if (a >= h.parts) return std::nullopt;
  }
  for (auto& level : levels) {
    level.dx.resize(level.anchor.size());
    if (!in.take(level.dx.data(), level.dx.size())) return std::nullopt;
  }
  for (auto& level : levels) {
    level.dy.resize(level.anchor.size());
    if (!in.take(level.dy.data(), level.dy.size())) return std::nullopt;
  }
  std::vector<LandmarkCascade::Tree> trees(h.trees);
  for (auto& t : trees)
    if (!in.take(&t.split_begin, 1) || !in.take(&t.leaf_begin, 1)) return std::nullopt;
  std::vector<LandmarkCascade::Split> splits(h.splits);
  for (auto& s : splits)
    if (!in.take(&s.first, 1) || !in.take(&s.second, 1) || !in.take(&s.threshold, 1)) return std::nullopt;
  const uint64_t leaf_span = uint64_t(splits_per_tree + 1) * n;
  for (const auto& level : levels)
    for (uint32_t t = level.tree_begin; t < level.tree_begin + level.tree_count; ++t) {
      if (uint64_t(trees[t].split_begin) + splits_per_tree > h.splits) return std::nullopt;
      if (trees[t].leaf_begin > h.leaf_floats || h.leaf_floats - trees[t].leaf_begin < leaf_span) return std::nullopt;
      for (uint32_t s = trees[t].split_begin; s < trees[t].split_begin + splits_per_tree; ++s)
        if (splits[s].first >= level.anchor.size() || splits[s].second >= level.anchor.size()) return std::nullopt;
    }
  const std::shared_ptr<const float> leaves(map, reinterpret_cast<const float*>(map->data + h.leaf_offset));
  return LandmarkCascade(int(h.parts), std::move(initial), std::move(levels), std::move(trees), std::move(splits),
                         int(h.depth), leaves, h.leaf_floats);
}

std::optional<LandmarkCascade> read_cache(const std::string& path, uint64_t key) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return std::nullopt;
  struct stat st;
  auto map = std::make_shared<Mapping>();
  if (::fstat(fd, &st) == 0 && st.st_size > 0) {
    void* p = ::mmap(nullptr, size_t(st.st_size), PROT_READ, MAP_PRIVATE | MAP_POPULATE, fd, 0);
    if (p != MAP_FAILED) {
      map->data = static_cast<const uint8_t*>(p);
      map->size = size_t(st.st_size);
    }
  }
  ::close(fd);
  if (!map->data) return std::nullopt;
  return from_cache(map, key);
}

template <typename T>
void put(std::ofstream& out, const T* data, size_t n) {
  out.write(reinterpret_cast<const char*>(data), std::streamsize(n * sizeof(T)));
}

// Writes the cache beside its final name and renames it there, so that a reader meets either
// the old file or the whole new one. Failing is fine: the next start reads the model again.
void write_cache(const std::string& path, const LandmarkCascade& c, uint64_t key) {
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
  const std::string temp = path + ".tmp" + std::to_string(::getpid());
  Header h{};
  std::memcpy(h.magic, kMagic, sizeof kMagic);
  h.key = key;
  h.parts = uint32_t(c.parts());
  h.depth = uint32_t(c.depth());
  h.levels = uint32_t(c.levels().size());
  h.trees = c.trees().size();
  h.splits = c.splits().size();
  for (const auto& level : c.levels()) h.anchors += level.anchor.size();
  h.leaf_floats = c.leaf_floats();
  const uint64_t head = sizeof h + 4 * (c.initial_shape().size() + 3 * size_t(h.levels) + 3 * h.anchors) +
                        12 * h.trees + 12 * h.splits;
  h.leaf_offset = (head + kPage - 1) / kPage * kPage;
  h.total_size = h.leaf_offset + 4 * h.leaf_floats;
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out) return;
    put(out, &h, 1);
    put(out, c.initial_shape().data(), c.initial_shape().size());
    for (const auto& level : c.levels()) {
      const uint32_t row[3] = {level.tree_begin, level.tree_count, uint32_t(level.anchor.size())};
      put(out, row, 3);
    }
    for (const auto& level : c.levels()) put(out, level.anchor.data(), level.anchor.size());
    for (const auto& level : c.levels()) put(out, level.dx.data(), level.dx.size());
    for (const auto& level : c.levels()) put(out, level.dy.data(), level.dy.size());
    for (const auto& t : c.trees()) {
      put(out, &t.split_begin, 1);
      put(out, &t.leaf_begin, 1);
    }
    for (const auto& s : c.splits()) {
      put(out, &s.first, 1);
      put(out, &s.second, 1);
      put(out, &s.threshold, 1);
    }
    const std::string pad(h.leaf_offset - head, '\0');
    out.write(pad.data(), std::streamsize(pad.size()));
    put(out, c.leaf_values(), c.leaf_floats());
    if (!out.flush()) {
      out.close();
      std::filesystem::remove(temp, ec);
      return;
    }
  }
  std::filesystem::rename(temp, path, ec);
  if (ec) std::filesystem::remove(temp, ec);
}

}  // namespace

std::string landmark_cascade_cache_path(const std::string& file) {
  const std::string dir = cache_directory();
  if (dir.empty()) return {};
  std::error_code ec;
  const std::string absolute = std::filesystem::absolute(file, ec).string();
  char name[64];
  std::snprintf(name, sizeof name, "/landmark_cascade_%016llx.bin",
                static_cast<unsigned long long>(fnv1a(absolute.data(), absolute.size())));
  return dir + name;
}

std::optional<LandmarkCascade> cached_landmark_cascade(const std::string& file, std::string* why) {
  const std::optional<uint64_t> key = key_of(file);
  const std::string path = landmark_cascade_cache_path(file);
  if (key && !path.empty())
    if (auto cached = read_cache(path, *key)) return cached;
  std::optional<LandmarkCascade> read = read_landmark_cascade(file, why);
  if (read && key && !path.empty()) write_cache(path, *read, *key);
  return read;
}

}  // namespace candide
