#pragma once
// `candide track --list VIDEOS.txt --task I --tasks N`: a corpus tracked as N independent
// tasks (a Slurm job array, or N shells), each taking its share of one list.
//
// The share is a stride, not a block: task I takes entries I, I+N, I+2N, … (0-based).
// Lists are usually grouped (by session, camera, length), and a stride spreads each group
// over all tasks; and appending videos to the list never moves an entry already in it to
// another task while N stays the same, so a re-submitted array finds each part-saved
// project in the task that started it.
#include <string>
#include <vector>

namespace candide {

// What names a media's outputs: its file name without the extension (a folder's own name).
std::string media_stem(const std::string& media);

// One path a line; blank lines and lines starting with '#' are skipped, surrounding spaces
// trimmed. Relative paths are taken from the current folder, like paths on the command line.
// Throws InputError naming the list when it cannot be read or holds no entry.
std::vector<std::string> read_work_list(const std::string& path);

// Two entries with one stem would write the same OUT/STEM.csv: refused before any work,
// with a sentence naming both entries (and the list, `where`).
void refuse_repeated_stems(const std::vector<std::string>& media, const std::string& where);

struct TaskSlice {
  int index = 0, count = 1;  // task `index` of `count`, 0 ≤ index < count
};

// The task from --task/--tasks (both given, or neither: -1), or else from Slurm's array
// variables (SLURM_ARRAY_TASK_ID − SLURM_ARRAY_TASK_MIN, divided by SLURM_ARRAY_TASK_STEP,
// of SLURM_ARRAY_TASK_COUNT), or else task 0 of 1. Throws InputError for values that do
// not make a task (a negative index, an index past the count, one option without the other).
TaskSlice task_slice(int task, int tasks);

// The entries task `t` takes: every t.count-th from t.index.
std::vector<std::string> task_entries(const std::vector<std::string>& all, TaskSlice t);

}  // namespace candide
