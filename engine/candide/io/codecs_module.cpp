#include "candide/io/codecs_module.h"

#include <dlfcn.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "candide/util/input_error.h"

// Set by engine/CMakeLists.txt: the module's file name, the folders to look in relative to the
// executable's (separated by ':'), and the installed folder for programs outside the project.
#ifndef CANDIDE_CODECS_FILE
#error "CANDIDE_CODECS_FILE, CANDIDE_CODECS_RELATIVE_DIRS and CANDIDE_CODECS_INSTALLED_DIR come from the build"
#endif

namespace candide {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> candidate_paths() {
  std::vector<fs::path> paths;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    std::istringstream dirs(CANDIDE_CODECS_RELATIVE_DIRS);
    for (std::string dir; std::getline(dirs, dir, ':');)
      paths.push_back((exe.parent_path() / dir / CANDIDE_CODECS_FILE).lexically_normal());
  }
  paths.push_back(fs::path(CANDIDE_CODECS_INSTALLED_DIR) / CANDIDE_CODECS_FILE);
  return paths;
}

struct Loaded {
  const CodecsTable* table = nullptr;
  std::string error;  // the sentence every call throws when table is null
};

Loaded load() {
  const std::vector<fs::path> paths = candidate_paths();
  std::string looked;
  for (const fs::path& path : paths) {
    looked += (looked.empty() ? "" : ", ") + path.string();
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) continue;
    // Never closed: OpenCV's codecs keep state for the life of the process.
    void* lib = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!lib) return {nullptr, "Cannot load the image and video codecs module: " + std::string(dlerror()) + "."};
    using Entry = const CodecsTable* (*)();
    const auto entry = reinterpret_cast<Entry>(dlsym(lib, kCodecsTableSymbol));
    const CodecsTable* table = entry ? entry() : nullptr;
    if (!table || table->version != kCodecsTableVersion)
      return {nullptr, "The codecs module " + path.string() + " is not this build's (rebuild or reinstall Candide Studio)."};
    return {table, ""};
  }
  return {nullptr, "Cannot read or write images or videos: the codecs module " + std::string(CANDIDE_CODECS_FILE) +
                       " is in none of " + looked + " (rebuild or reinstall Candide Studio)."};
}

}  // namespace

const CodecsTable& codecs_module() {
  static const Loaded loaded = load();
  if (!loaded.table) throw InputError(loaded.error);
  return *loaded.table;
}

}  // namespace candide
