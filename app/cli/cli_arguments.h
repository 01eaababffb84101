#pragma once

#include <charconv>
#include <ostream>
#include <string>

namespace yalta::cli {

// A whole option value as a number: "12" yes, "12x" or "" no.
template<class Number>
bool parseNumber(const std::string &text, Number &out) {
    auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
    return ec == std::errc() && end == text.data() + text.size();
}

// A core error "LINE:COL: message" printed as a diagnostic of file:
// "file:LINE:COL: error: message" (without a place, "file: error: message").
void printLocated(std::ostream &err, const std::string &file, const std::string &error);

} // namespace yalta::cli
