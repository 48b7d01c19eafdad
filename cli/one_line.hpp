// The last guarantee behind "every error is one line": control characters
// become spaces and a long message is cut. Every quoted input is already short.
#pragma once

#include <string>

namespace mrta::cli {

// `message` as one line of at most 1000 bytes: control characters (a newline in
// a file name or a quoted field) become spaces, and a longer message is cut at
// a UTF-8 character boundary, ending in "...".
std::string one_line(std::string message);

}  // namespace mrta::cli
