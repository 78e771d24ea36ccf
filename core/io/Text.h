#pragma once

// Numbers as text: short for messages, exact (round-trip) for files.

#include <string>

namespace ou {

/// A number for a person to read (up to 6 significant digits).
std::string formatNumber(double x);

/// The shortest text that parses back to exactly the same double (negative zero kept as "-0.0").
std::string formatNumberExact(double x);

} // namespace ou
