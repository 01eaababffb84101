#include "cli/cli_arguments.h"

#include "util/located_error.h"

namespace yalta::cli {

void printLocated(std::ostream &err, const std::string &file, const std::string &error) {
    err << locatedError(file, error) << "\n";
}

} // namespace yalta::cli
