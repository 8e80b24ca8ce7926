#pragma once
// Where an output really goes, decided before a byte is written. Every writer of the tool
// goes through here, so three promises hold for every command at once:
//   - an output never overwrites one of the command's inputs (the same file by device and
//     inode, however it is named: another path, a hard link, a symbolic link);
//   - an output that is a symbolic link is written through to the file it points to (the
//     link stays a link and its target gets the new content), never replaced by a file;
//   - an output below something that is not a folder, or that is a device where a file is
//     wanted, is refused with one sentence instead of a library's "filesystem error".
#include <string>
#include <vector>

namespace candide {

enum class OutputKind { file, folder };

struct OutputTarget {
  std::string path;     // the path to write: `output` with symbolic links resolved
  bool device = false;  // an existing character device or FIFO (e.g. /dev/null): write plainly, no rename
};

// Checks `output` (what the user named, `what` says which option, e.g. "-o") against the
// command's `inputs` and returns where to write. Throws InputError with one sentence naming
// the output when it resolves to an input, lies below a file, or is of the wrong kind.
// A device is accepted only for a file output when `allow_device` (a text output written
// plainly); videos and folders are refused there.
OutputTarget check_output(const std::string& output, const std::vector<std::string>& inputs, const std::string& what,
                          OutputKind kind = OutputKind::file, bool allow_device = false);

// The same check for several outputs of one command, each against all inputs.
void check_outputs(const std::vector<std::pair<std::string, std::string>>& outputs_and_options,
                   const std::vector<std::string>& inputs);

// `path` with symbolic links resolved (the target of a dangling link too); `path` itself
// when it is not a link.
std::string resolve_links(const std::string& path);

}  // namespace candide
