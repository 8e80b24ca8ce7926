#pragma once
// Atomic saving: write a temporary file beside the target, fsync it, then rename it over the
// target, so a crash leaves either the old file or the new one, never half of either.
#include <string>

namespace candide {

// Writes `content` to `path` atomically. With keep_backup, the previous version (if any)
// is kept as `path + ".bak"`. Throws InputError with one sentence when it cannot.
void write_file_atomically(const std::string& path, const std::string& content, bool keep_backup = false);

// Writes `content` to `path` in place (created or truncated), checking every write and the
// close, without a sync: for files inside a staged output (io/staged_output), whose commit
// syncs them all at once. Throws InputError with one sentence when it cannot.
void write_file_checked(const std::string& path, const std::string& content);

// Reads a whole file; throws InputError naming it when it cannot.
std::string read_text_file(const std::string& path, const std::string& what);

}  // namespace candide
