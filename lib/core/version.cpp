#include "lib/core/version.hpp"

namespace abut {

const char* abutVersion() { return ABUT_VERSION; }

}  // namespace abut
