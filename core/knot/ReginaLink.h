#pragma once

// Inside core/knot only: the bridge from Diagram to regina::Link. Regina is linked privately, so no public
// header includes this one.

#include "knot/Diagram.h"

#include <link/link.h>
#include <string>

namespace ou::knot::detail {

/// The link of the diagram, crossing k of the diagram becoming Regina's crossing k (regina::Link::fromData,
/// which, unlike a PD code, keeps components without crossings and the orientation of every component).
regina::Link toRegina(const Diagram& diagram);

/// The Jones polynomial (Regina's, in √t) as text in t.
std::string jonesText(const regina::Laurent<regina::Integer>& jones);
std::string homflyText(const regina::Laurent2<regina::Integer>& homfly);
std::string bracketText(const regina::Laurent<regina::Integer>& bracket);

} // namespace ou::knot::detail
