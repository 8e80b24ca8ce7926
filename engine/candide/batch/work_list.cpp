#include "candide/batch/work_list.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>

#include "candide/util/input_error.h"

namespace candide {

namespace fs = std::filesystem;

std::string media_stem(const std::string& media) {
  fs::path p = fs::path(media).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.stem().string();
}

std::vector<std::string> read_work_list(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("Cannot read the work list '" + path + "'.");
  std::vector<std::string> entries;
  std::string line;
  while (std::getline(in, line)) {
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const auto last = line.find_last_not_of(" \t\r");
    entries.push_back(line.substr(first, last - first + 1));
  }
  if (in.bad()) throw InputError("Cannot read the work list '" + path + "'.");
  if (entries.empty()) throw InputError("The work list '" + path + "' names no media (one path a line).");
  return entries;
}

void refuse_repeated_stems(const std::vector<std::string>& media, const std::string& where) {
  std::map<std::string, size_t> first_with;
  for (size_t i = 0; i < media.size(); ++i) {
    const auto [at, fresh] = first_with.emplace(media_stem(media[i]), i);
    if (!fresh)
      throw InputError("'" + media[at->second] + "' and '" + media[i] + "'" + (where.empty() ? "" : " in " + where) +
                       " have the same name '" + at->first + "', so their outputs would overwrite each other; rename one.");
  }
}

namespace {

// An environment variable as a whole number, or `fallback` when unset.
long env_number(const char* name, long fallback) {
  const char* v = std::getenv(name);
  if (v == nullptr || *v == '\0') return fallback;
  char* end = nullptr;
  const long n = std::strtol(v, &end, 10);
  if (*end != '\0') throw InputError(std::string("The environment variable ") + name + "='" + v + "' is not a whole number.");
  return n;
}

}  // namespace

TaskSlice task_slice(int task, int tasks) {
  if ((task < 0) != (tasks < 0))
    throw InputError("Give --task and --tasks together (task I of N), or neither.");
  TaskSlice t;
  if (task >= 0) {
    t.index = task;
    t.count = tasks;
  } else if (std::getenv("SLURM_ARRAY_TASK_ID") != nullptr) {
    const long id = env_number("SLURM_ARRAY_TASK_ID", 0);
    const long min = env_number("SLURM_ARRAY_TASK_MIN", 0);
    const long step = env_number("SLURM_ARRAY_TASK_STEP", 1);
    const long count = env_number("SLURM_ARRAY_TASK_COUNT", -1);
    if (count < 1) throw InputError("SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_COUNT is not; give --task and --tasks.");
    if (step < 1 || id < min || (id - min) % step != 0)
      throw InputError("SLURM_ARRAY_TASK_ID=" + std::to_string(id) + " is not on the array's range (from " +
                       std::to_string(min) + " by " + std::to_string(step) + "); give --task and --tasks.");
    t.index = static_cast<int>((id - min) / step);
    t.count = static_cast<int>(count);
  }
  if (t.count < 1) throw InputError("--tasks must be at least 1.");
  if (t.index >= t.count)
    throw InputError("Task " + std::to_string(t.index) + " does not exist among " + std::to_string(t.count) +
                     " tasks (tasks are numbered from 0).");
  return t;
}

std::vector<std::string> task_entries(const std::vector<std::string>& all, TaskSlice t) {
  std::vector<std::string> mine;
  for (size_t i = static_cast<size_t>(t.index); i < all.size(); i += static_cast<size_t>(t.count)) mine.push_back(all[i]);
  return mine;
}

}  // namespace candide
