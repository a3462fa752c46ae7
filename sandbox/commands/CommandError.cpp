#include "sandbox/commands/CommandError.h"

#include <cerrno>
#include <cstring>

namespace tether::sandbox {

std::string systemErrorText() { return std::strerror(errno); }

}  // namespace tether::sandbox
