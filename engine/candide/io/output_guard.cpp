#include "candide/io/output_guard.h"

#include <sys/stat.h>

#include <filesystem>

#include "candide/util/input_error.h"

namespace candide {

namespace fs = std::filesystem;

std::string resolve_links(const std::string& path) {
  std::error_code ec;
  fs::path p(path);
  for (int hops = 0; hops < 40 && fs::is_symlink(p, ec); ++hops) {
    const fs::path to = fs::read_symlink(p, ec);
    if (ec) break;
    p = to.is_absolute() ? to : p.parent_path() / to;
  }
  return p.string();
}

namespace {

bool same_file(const struct stat& a, const std::string& other) {
  struct stat b {};
  return ::stat(other.c_str(), &b) == 0 && a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

// The nearest ancestor of `p` that exists must be a folder; returns the one that is not.
std::string blocking_ancestor(const fs::path& p) {
  std::error_code ec;
  for (fs::path a = p.parent_path(); !a.empty(); a = a.parent_path()) {
    if (fs::exists(a, ec)) return fs::is_directory(a, ec) ? std::string() : a.string();
    if (a == a.parent_path()) break;
  }
  return "";
}

}  // namespace

OutputTarget check_output(const std::string& output, const std::vector<std::string>& inputs, const std::string& what,
                          OutputKind kind, bool allow_device) {
  OutputTarget t;
  t.path = resolve_links(output);
  const std::string named = "The output '" + output + "' (" + what + ")";
  const std::string blocker = blocking_ancestor(fs::path(t.path).lexically_normal());
  if (!blocker.empty()) throw InputError(named + " cannot be written: '" + blocker + "' is a file, not a folder.");
  struct stat s {};
  if (::stat(t.path.c_str(), &s) != 0) return t;  // a new file: nothing to collide with
  for (const std::string& in : inputs)
    if (!in.empty() && same_file(s, in))
      throw InputError(named + " is the input '" + in + "': an output never overwrites an input; choose another name.");
  const bool is_dir = S_ISDIR(s.st_mode);
  if (kind == OutputKind::folder) {
    if (!is_dir)
      throw InputError(named + (S_ISREG(s.st_mode) ? " is a file" : " is a device") + ", but a folder is wanted there.");
    return t;
  }
  if (is_dir) throw InputError(named + " is a folder; give a file name (or end the path with / where a folder is meant).");
  if (!S_ISREG(s.st_mode)) {
    if (!allow_device)
      throw InputError(named + " is a device, not a file; give the name of a file to write.");
    t.device = true;
  }
  return t;
}

void check_outputs(const std::vector<std::pair<std::string, std::string>>& outputs_and_options,
                   const std::vector<std::string>& inputs) {
  for (const auto& [out, option] : outputs_and_options)
    if (!out.empty()) check_output(out, inputs, option, OutputKind::file, /*allow_device=*/true);
}

}  // namespace candide
