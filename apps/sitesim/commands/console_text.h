#pragma once
// User text (scenario names, ids, file names, loader diagnostics) echoed to
// the terminal: control characters are shown as escapes instead of being
// acted on, so a name cannot move the cursor, retitle the window or ring the
// bell. One function for all console output.

#include <string>

namespace sitesim::cli {

/// `text` with C0 controls (except tab, and newline when `keep_newlines`),
/// DEL and C1 controls (U+0080..U+009F) written as `\xNN` escapes of their
/// bytes; bytes that are not part of valid UTF-8 are escaped the same way.
/// A backslash stays a backslash; ordinary text is returned unchanged.
std::string console_text(const std::string& text, bool keep_newlines = false);

}  // namespace sitesim::cli
