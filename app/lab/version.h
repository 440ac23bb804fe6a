// The version recorded in run folders and printed by --version.
#pragma once

namespace lab {
/// The rlpr-lab version string, e.g. "0.1.0".
const char* version();
}  // namespace lab
