#include "io/Text.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace ou {

std::string formatNumber(double x) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", x);
    return buffer;
}

std::string formatNumberExact(double x) {
    if (x == 0.0) {
        // JSON readers turn "-0" into the integer 0 and lose the sign.
        return std::signbit(x) ? "-0.0" : "0";
    }
    char buffer[32];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, x);
    return std::string(buffer, ec == std::errc() ? end : buffer);
}

} // namespace ou
