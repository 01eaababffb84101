#include "util/located_error.h"

namespace yalta {

std::string locatedError(const std::string &file, const std::string &error) {
    const std::size_t colon = error.find(": ");
    if (colon == std::string::npos)
        return file + ": error: " + error;
    return file + ":" + error.substr(0, colon) + ": error: " + error.substr(colon + 2);
}

} // namespace yalta
