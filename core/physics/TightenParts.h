#pragma once

// Inside core/physics only: what Tighten.cpp (a closed knot shrunk, ropes pulled together) shares with
// PullTight.cpp (the free tails cut before a pull and laid out again after it).

#include "model/Fixture.h"
#include "physics/Tighten.h"

#include <chrono>
#include <vector>

namespace ou::physics::detail {

/// For each sphere of each rope: whether it touches another rope, or its own rope more than π r along it
/// (within 1.1 times their contact), or lies within `nearFixture` of a fixture's surface. Spheres hashed in
/// cells, so that it takes time in the number of spheres.
std::vector<std::vector<bool>> touchingSpheres(const std::vector<Rope>& ropes,
                                               const std::vector<Fixture>& fixtures, double nearFixture);

/// pullTight on ropes whose free tails have been trimmed (see pullTight).
TightenResult pullTogether(const std::vector<Rope>& ropes, const std::vector<Fixture>& fixtures,
                           const TightenOptions& options);

/// Seconds since `start`, on the steady clock.
double secondsSince(std::chrono::steady_clock::time_point start);

} // namespace ou::physics::detail
