#pragma once
// StagedOutput: an output written complete or not at all. The writer writes into a staging
// path beside the target (same folder, so the same file system), and commit() syncs it and
// moves it into place with rename; until then the target keeps its previous content, and a
// writer that fails (or throws) leaves nothing but the previous target behind, because the
// destructor removes an uncommitted stage. What project saving already did for one file,
// here for a video, an image, or a folder of files.
#include <string>
#include <vector>

#include "candide/io/output_guard.h"

namespace candide {

class StagedOutput {
 public:
  // `target` is the output the user named (symbolic links are followed to their target).
  // A folder target is staged as a new folder; on commit its entries are moved into the
  // target folder (created when missing), each replacing the entry of the same name.
  StagedOutput(const std::string& target, OutputKind kind);
  ~StagedOutput();
  StagedOutput(const StagedOutput&) = delete;
  StagedOutput& operator=(const StagedOutput&) = delete;

  // Where to write now: a file with the target's extension (writers choose a format by it),
  // or a folder ending in '/'.
  const std::string& path() const { return stage_; }
  const std::string& target() const { return shown_; }

  // Syncs the staged data and moves it into place. Every place it would write is checked
  // first, before anything moves (io/output_guard, named as option `what`): the target, and
  // for a folder each entry it replaces, must not be one of `inputs` (an entry that is a link
  // is written through to its target, which must not be an input either), and a sub-folder
  // it swaps out must hold no input. Throws InputError naming the target when a check, a
  // sync or a rename fails (a full disk, a vanished folder); the stage is then removed.
  void commit(const std::vector<std::string>& inputs = {}, const std::string& what = "-o");

 private:
  std::string shown_, target_, stage_;
  OutputKind kind_;
  bool committed_ = false;
};

// Syncs one written file to disk; throws InputError naming `shown` when the data cannot be
// made durable (ENOSPC and EIO surface here for data the library wrote through its buffers).
void sync_file(const std::string& path, const std::string& shown);

}  // namespace candide
