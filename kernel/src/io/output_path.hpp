// Where a command may write, checked before any work: a mistyped -o must never replace a
// device node, a directory or the command's own input, and must not fail after hours of
// simulation because its directory is missing or read-only.
#pragma once
#include <string>
#include <vector>

namespace shearcell {

// Throws ConfigError starting with `option` (e.g. "-o") unless `out` can be written as a
// regular file by rename: it does not exist or is a regular file; it is not one of `inputs`
// (nor are the companions the writer uses, `out` + each of `companions`); its directory exists
// and is writable. Never opens `out`, so it cannot block on a FIFO.
void check_output_path(const std::string& out, const std::vector<std::string>& inputs, const std::string& option,
                       const std::vector<std::string>& companions = {".partial"});

}  // namespace shearcell
