#pragma once
// The rules every reader of a text input applies the same way (docs/reliability.md): a folder is
// reported as a folder, a leading UTF-8 byte order mark is ignored, and a file whose lines end in a
// bare CR (classic Mac) is refused by name instead of reading as one long line or as "empty".
#include <string>

namespace swarmform::core {

// `text` with a leading UTF-8 byte order mark (EF BB BF) removed.
std::string withoutByteOrderMark(std::string text);

// Throws InputError(file, 0, ...) when `text` has a CR and no LF (CR-only line endings); `what`
// names the input in the message ("trajectory file").
void refuseCrOnlyLineEndings(const std::string& text, const std::string& file, const std::string& what);

// The whole of `path` as text, through the two rules above. Throws InputError(path, 0, ...) for a
// folder ("is a folder, not a <what>"), a file that cannot be opened or read.
std::string readTextInput(const std::string& path, const std::string& what, const std::string& expected);

}  // namespace swarmform::core
