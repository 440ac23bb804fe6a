#include "app/lab/version.h"

namespace lab {
const char* version() { return RLPR_VERSION; }
}  // namespace lab
