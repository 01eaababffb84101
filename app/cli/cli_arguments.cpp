#include "cli/cli_arguments.h"

namespace yalta::cli {

void printLocated(std::ostream &err, const std::string &file, const std::string &error) {
    std::size_t colon = error.find(": ");
    if (colon == std::string::npos)
        err << file << ": error: " << error << "\n";
    else
        err << file << ":" << error.substr(0, colon) << ": error: " << error.substr(colon + 2)
            << "\n";
}

} // namespace yalta::cli
