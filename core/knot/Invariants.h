#pragma once

// Polynomial invariants of a knot diagram, computed by Regina's engine (regina-normal).
//
// Text forms: the Jones polynomial in t, terms by increasing degree, e.g. "t + t^3 - t^4" for the
// right-handed trefoil and "-t^(1/2) - t^(5/2)" for a Hopf link (links have half-integer degrees); the
// HOMFLY-PT polynomial in Regina's (a, z) variables, with a^-2 z^2 + 2 a^-2 - a^-4 for the right-handed
// trefoil; the Kauffman bracket in A.

#include "knot/Codes.h"
#include "knot/Diagram.h"

#include <string>

namespace ou::knot {

struct Polynomials {
    std::string jones;
    std::string homfly;
    std::string bracket;
};

/// The polynomials of the diagram (the empty diagram has none: all three strings empty).
Polynomials polynomials(const Diagram& diagram);

/// The polynomials of the link that Regina reads from this PD code (regina::Link::fromPD). Returns false
/// and sets `error` when Regina refuses the code.
bool polynomialsFromPd(const PdCode& code, Polynomials& out, std::string& error);

/// The PD code Regina writes for the same diagram (regina::Link::pd()), to check pdCode() against.
std::string reginaPdText(const Diagram& diagram);

/// The number of crossings after Regina's simplification moves (a crossing count of some diagram of the
/// same link; the crossing number is at most this).
int simplifiedCrossings(const Diagram& diagram);

} // namespace ou::knot
