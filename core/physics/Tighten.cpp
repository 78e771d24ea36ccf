#include "physics/Tighten.h"

#include "geometry/BroadPhase.h"
#include "geometry/Closest.h"
#include "model/Fixture.h"
#include "model/Polyline.h"
#include "physics/TightenParts.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace ou::physics {

using detail::secondsSince;
using detail::touchingSpheres;
using geometry::Box;
using geometry::closestOnSegments;
using geometry::SpatialHash;
namespace {

using Clock = std::chrono::steady_clock;

int segmentCountOf(int n, bool closed) {
    return closed ? n : n - 1;
}

double polylineLength(const std::vector<Vec3>& x, bool closed) {
    return x.size() < 2 ? 0.0 : arcLengths(x, closed).back();
}

/// `count` points at equal arc lengths along the polyline.
std::vector<Vec3> resample(const std::vector<Vec3>& x, bool closed, int count) {
    return resampleSegments(x, closed, std::size_t(closed ? count : count - 1));
}

Vec3 centroid(const std::vector<Vec3>& x) {
    Vec3 c = Vec3::Zero();
    for (const Vec3& p : x) {
        c += p;
    }
    return c / double(std::max<std::size_t>(x.size(), 1));
}

/// Turn the ropes so that their widest plane lies level (the least spread along z), keeping their
/// centroid in x and y where `centre` is, and lift them so that the lowest sphere rests on the ground
/// (`radius[i]` the radius of point i). `axis`, when not zero, is kept along x (a line of pull).
void layOnGround(std::vector<Vec3>& x, const std::vector<double>& radius, const Vec2& centre,
                 const Vec3& axis) {
    const Vec3 mean = centroid(x);
    Eigen::Matrix3d frame;
    if (axis.norm() > 0) {
        const Vec3 u = axis.normalized();
        // Spread across the line of pull: the level direction is the widest one of the plane normal to u.
        Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
        for (const Vec3& p : x) {
            Vec3 q = p - mean;
            q -= u * u.dot(q);
            cov += q * q.transpose();
        }
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(cov);
        Vec3 wide = eigen.eigenvectors().col(2);
        wide -= u * u.dot(wide);
        if (!(wide.norm() > 1e-9)) {
            wide = u.unitOrthogonal();
        }
        wide.normalize();
        frame.row(0) = u.transpose();
        frame.row(1) = wide.transpose();
        frame.row(2) = u.cross(wide).transpose();
    } else {
        Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
        for (const Vec3& p : x) {
            cov += (p - mean) * (p - mean).transpose();
        }
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(cov);
        // Eigenvalues ascending: the normal of the widest plane is the first.
        Vec3 up = eigen.eigenvectors().col(0);
        if (up.z() < 0) {
            up = -up; // keep the side that was up on top, so that the crossings read as they did
        }
        const Vec3 e0 = eigen.eigenvectors().col(2);
        frame.row(0) = e0.transpose();
        frame.row(1) = up.cross(e0).transpose();
        frame.row(2) = up.transpose();
    }
    double lowest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < x.size(); ++i) {
        x[i] = frame * (x[i] - mean);
        lowest = std::min(lowest, x[i].z() - radius[i]);
    }
    for (Vec3& p : x) {
        p += Vec3(centre.x(), centre.y(), -lowest);
    }
}

/// One rope of the points a TightEnergy moves: where its points start in the whole vector, how many, and
/// how its segments behave.
struct Chain {
    int first = 0;
    int count = 0;
    bool closed = false;
    double radius = 0.5;
    /// The rope keeps this segment length (springs); 0: it shrinks (its length is part of the energy).
    double restEdge = 0.0;
    // Set by TightEnergy::prepare: the segment length the bends are measured at, and the chord of a bend
    // round the radius.
    double edge = 0.0;
    double bendChord = 0.0;

    int segments() const { return segmentCountOf(count, closed); }
    int point(int i) const { return first + (i % count); }
};

/// The energy tight ropes minimise, at a given stiffness. A rope shrinking (a closed knot tightening): its
/// length, and a little of the sum of its squared segments (which at a given length is least when they are
/// even, so the points keep their spacing). A rope pulled: its segments as stiff springs at their rest
/// length, and the pull, a unit tension on each pulled point along its line of pull. Every rope: the squared
/// overlaps of the constraints as penalties of stiffness `stiffness` per unit of its diameter: two segments
/// closer than the sum of their radii (of one rope, only where their closest points lie more than π r apart
/// along it), the neighbours of a point closer than a bend round the radius puts them (2a cos(a / 2r) for
/// segments of length a), a sphere inside a fixture, and, with fixtures, a sphere below the ground.
class TightEnergy {
public:
    TightEnergy(std::vector<Chain> chains, std::vector<Fixture> fixtures)
        : chains_(std::move(chains)), fixtures_(std::move(fixtures)) {
        for (int c = 0; c < int(chains_.size()); ++c) {
            for (int i = 0; i < chains_[c].segments(); ++i) {
                segments_.push_back({c, i});
            }
            points_ += chains_[c].count;
        }
        chainOf_.resize(points_);
        for (int c = 0; c < int(chains_.size()); ++c) {
            for (int i = 0; i < chains_[c].count; ++i) {
                chainOf_[chains_[c].first + i] = c;
            }
        }
    }

    const std::vector<Chain>& chains() const { return chains_; }

    /// Pull point `i` along `direction` (unit) for each pull, and keep the `held` points where they are.
    void pull(std::vector<std::pair<int, Vec3>> pulls, std::vector<int> held) {
        pulls_ = std::move(pulls);
        held_ = std::move(held);
    }

    /// Fix what the next solve holds constant: each rope's segment length and the stiffness.
    void prepare(const Eigen::VectorXd& xv, double stiffness) {
        stiffness_ = stiffness;
        for (Chain& c : chains_) {
            if (c.restEdge > 0) {
                c.edge = c.restEdge;
            } else {
                double length = 0.0;
                for (int i = 0; i < c.segments(); ++i) {
                    length += (xv.segment<3>(3 * c.point(i + 1)) - xv.segment<3>(3 * c.point(i))).norm();
                }
                c.edge = length / c.segments();
            }
            // A hair inside k·r 1 (0.97), so that what the penalty leaves of a bend pulled round a point
            // stays within it.
            c.bendChord =
                2.0 * c.edge * std::cos(std::min(0.5 * 0.97 * c.edge / c.radius, 0.5 * std::numbers::pi));
        }
    }

    /// Gather the pairs of segments near enough (within the sum of their radii and `margin`) to touch, and
    /// the points near a fixture. What is left out has no energy (it is farther apart than contact) until it
    /// comes within the margin.
    void gather(const Eigen::VectorXd& xv, double margin) {
        const auto x = [&](int i) -> Vec3 { return xv.segment<3>(3 * i); };
        std::vector<Box> boxes(segments_.size());
        double largest = 0.0;
        for (std::size_t s = 0; s < segments_.size(); ++s) {
            const Chain& c = chains_[segments_[s].chain];
            const Vec3 a = x(c.point(segments_[s].index)), b = x(c.point(segments_[s].index + 1));
            const double pad = c.radius + 0.5 * margin;
            boxes[s] = {a.cwiseMin(b).array() - pad, a.cwiseMax(b).array() + pad};
            largest = std::max(largest, c.radius);
        }
        SpatialHash hash;
        hash.build(boxes, 2.0 * largest);
        pairs_.clear();
        hash.selfPairs([&](int p, int q) {
            const Segment &a = segments_[p], &b = segments_[q];
            double weight = 1.0;
            if (a.chain == b.chain) {
                const Chain& c = chains_[a.chain];
                int gap = std::abs(a.index - b.index);
                if (c.closed) {
                    gap = std::min(gap, c.segments() - gap);
                }
                // Two segments of one rope are a contact by how far apart along the rope they are: their
                // closest points lie between (gap - 1) and (gap + 1) segments apart, so a pair is in full
                // once the nearer is more than π r, and not at all while the farther is not; between, the
                // weight rises smoothly. Weighed by the segments and not by where their closest points fall,
                // the energy is continuous: a cut where the closest points pass π r apart is a step the
                // descent sticks at (a bight pulled tight sat on it, bent sharper than the rope can go).
                const double t = std::clamp(
                    (double(gap + 1) * c.edge - std::numbers::pi * c.radius) / (2.0 * c.edge), 0.0, 1.0);
                weight = t * t * (3.0 - 2.0 * t);
                if (gap < 2 || weight == 0.0) {
                    return;
                }
            }
            pairs_.push_back({p, q, weight});
        });
        nearFixtures_.clear();
        for (int f = 0; f < int(fixtures_.size()); ++f) {
            for (int i = 0; i < points_; ++i) {
                if (fixtureDistance(fixtures_[f], x(i)).distance < chains_[chainOf_[i]].radius + margin) {
                    nearFixtures_.emplace_back(i, f);
                }
            }
        }
    }

    /// The energy at x and its gradient.
    double operator()(const Eigen::VectorXd& xv, Eigen::VectorXd& grad) const {
        const auto X = [&](int i) { return xv.segment<3>(3 * i); };
        grad.setZero(xv.size());
        const auto G = [&](int i) { return grad.segment<3>(3 * i); };
        double value = 0.0;
        for (const Chain& c : chains_) {
            const double k = stiffness_ / (2.0 * c.radius);
            const double even = 0.1 / c.edge;
            for (int s = 0; s < c.segments(); ++s) {
                const int i = c.point(s), j = c.point(s + 1);
                const Vec3 e = X(j) - X(i);
                const double l = e.norm();
                if (!(l > 0)) {
                    continue;
                }
                Vec3 g;
                if (c.restEdge > 0) {
                    const double v = l - c.restEdge;
                    value += 0.5 * k * v * v;
                    g = (k * v / l) * e;
                } else {
                    value += l + 0.5 * even * l * l;
                    g = (1.0 + even * l) / l * e;
                }
                G(j) += g;
                G(i) -= g;
            }
            for (int b = c.closed ? 0 : 1; b < (c.closed ? c.count : c.count - 1); ++b) {
                const int i = c.point(b + c.count - 1), j = c.point(b + 1);
                const Vec3 chord = X(j) - X(i);
                const double l = chord.norm();
                if (l >= c.bendChord || !(l > 0)) {
                    continue;
                }
                const double v = c.bendChord - l;
                value += 0.5 * k * v * v;
                const Vec3 g = (k * v / l) * chord;
                G(j) -= g;
                G(i) += g;
            }
        }
        for (const auto& [i, direction] : pulls_) {
            value -= direction.dot(X(i));
            G(i) -= direction;
        }
        for (const auto& [p, q, weight] : pairs_) {
            const Segment &sa = segments_[p], &sb = segments_[q];
            const Chain &ca = chains_[sa.chain], &cb = chains_[sb.chain];
            const int a = ca.point(sa.index), a1 = ca.point(sa.index + 1);
            const int b = cb.point(sb.index), b1 = cb.point(sb.index + 1);
            double s = 0.0, t = 0.0;
            const Vec3 xa = X(a), xa1 = X(a1), xb = X(b), xb1 = X(b1);
            closestOnSegments(xa, xa1, xb, xb1, s, t);
            const double contact = ca.radius + cb.radius;
            const Vec3 pq = (xa + s * (xa1 - xa)) - (xb + t * (xb1 - xb));
            const double d = pq.norm();
            if (d >= contact || !(d > 0)) {
                continue;
            }
            const double k = weight * stiffness_ / contact;
            const double v = contact - d;
            value += 0.5 * k * v * v;
            const Vec3 g = (-k * v / d) * pq; // the gradient at p; at q it is the opposite
            G(a) += (1 - s) * g;
            G(a1) += s * g;
            G(b) -= (1 - t) * g;
            G(b1) -= t * g;
        }
        for (const auto& [i, f] : nearFixtures_) {
            const double r = chains_[chainOf_[i]].radius;
            const double k = stiffness_ / (2.0 * r);
            const FixtureDistance d = fixtureDistance(fixtures_[f], X(i));
            if (d.distance < r) {
                const double v = r - d.distance;
                value += 0.5 * k * v * v;
                G(i) -= k * v * d.normal;
            }
        }
        if (!fixtures_.empty()) {
            // What a rope lies round stands on the ground: the rope must not pass under it.
            for (int i = 0; i < points_; ++i) {
                const double r = chains_[chainOf_[i]].radius;
                if (X(i).z() < r) {
                    const double k = stiffness_ / (2.0 * r);
                    const double v = r - X(i).z();
                    value += 0.5 * k * v * v;
                    G(i).z() -= k * v;
                }
            }
        }
        for (const int i : held_) {
            G(i).setZero();
        }
        return value;
    }

private:
    struct Segment {
        int chain, index;
    };
    std::vector<Chain> chains_;
    std::vector<Fixture> fixtures_;
    std::vector<Segment> segments_;
    std::vector<int> chainOf_;
    int points_ = 0;
    double stiffness_ = 1.0;
    std::vector<std::pair<int, Vec3>> pulls_;
    std::vector<int> held_;
    struct Pair {
        int a, b;
        double weight;
    };
    std::vector<Pair> pairs_;
    std::vector<std::pair<int, int>> nearFixtures_;
};

/// Limited-memory BFGS (Nocedal and Wright, algorithm 7.4) with a backtracking line search whose steps move
/// no point farther than `maxMove`, so that no strand is carried through another within one step; the
/// touching pairs are gathered again (energy.gather, within `margin`) as often as the points can have moved
/// half the margin. Returns the iterations taken.
int minimise(TightEnergy& energy, Eigen::VectorXd& x, int iterations, double maxMove, double margin,
             Clock::time_point deadline) {
    const int gatherEvery = std::max(1, int(0.5 * margin / maxMove));
    energy.gather(x, margin);
    const int memory = 8;
    std::vector<Eigen::VectorXd> S, Y;
    std::vector<double> rho;
    Eigen::VectorXd g, gNew, xNew, d;
    double f = energy(x, g);
    int it = 0;
    for (; it < iterations; ++it) {
        if ((it & 15) == 0 && Clock::now() >= deadline) {
            break;
        }
        if (it > 0 && it % gatherEvery == 0) {
            // Only pairs farther apart than D were left out, so the energy is the same; read it again
            // exactly.
            energy.gather(x, margin);
            f = energy(x, g);
        }
        // Two-loop recursion: d = −H g.
        d = -g;
        std::vector<double> alpha(S.size());
        for (int i = int(S.size()) - 1; i >= 0; --i) {
            alpha[i] = rho[i] * S[i].dot(d);
            d -= alpha[i] * Y[i];
        }
        if (!S.empty()) {
            d *= S.back().dot(Y.back()) / Y.back().squaredNorm();
        }
        for (std::size_t i = 0; i < S.size(); ++i) {
            const double beta = rho[i] * Y[i].dot(d);
            d += (alpha[i] - beta) * S[i];
        }
        if (!(d.dot(g) < 0)) {
            d = -g; // not a descent direction: start the memory again
            S.clear();
            Y.clear();
            rho.clear();
        }
        double largest = 0.0;
        for (int i = 0; i < int(d.size() / 3); ++i) {
            largest = std::max(largest, d.segment<3>(3 * i).norm());
        }
        if (!(largest > 0)) {
            break;
        }
        double step = std::min(1.0, maxMove / largest);
        const double slope = d.dot(g);
        double fNew = 0.0;
        bool accepted = false;
        for (int tries = 0; tries < 30; ++tries) {
            xNew = x + step * d;
            fNew = energy(xNew, gNew);
            if (fNew <= f + 1e-4 * step * slope) {
                accepted = true;
                break;
            }
            step *= 0.5;
        }
        if (!accepted) {
            break;
        }
        Eigen::VectorXd s = xNew - x, y = gNew - g;
        const double sy = s.dot(y);
        if (sy > 1e-12 * s.norm() * y.norm()) {
            if (int(S.size()) == memory) {
                S.erase(S.begin());
                Y.erase(Y.begin());
                rho.erase(rho.begin());
            }
            S.push_back(std::move(s));
            Y.push_back(std::move(y));
            rho.push_back(1.0 / sy);
        }
        const bool still = f - fNew <= 1e-12 * std::abs(f);
        x.swap(xNew);
        g.swap(gNew);
        f = fNew;
        if (still) {
            ++it;
            break;
        }
    }
    return it;
}

Eigen::VectorXd flatten(const std::vector<Vec3>& x) {
    Eigen::VectorXd v(3 * x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        v.segment<3>(3 * i) = x[i];
    }
    return v;
}

std::vector<Vec3> unflatten(const Eigen::VectorXd& v) {
    std::vector<Vec3> x(v.size() / 3);
    for (std::size_t i = 0; i < x.size(); ++i) {
        x[i] = v.segment<3>(3 * i);
    }
    return x;
}

} // namespace

RopeThickness measureThickness(const std::vector<Vec3>& points, bool closed, double radius) {
    RopeThickness t;
    const int n = int(points.size());
    const int m = segmentCountOf(n, closed);
    t.halfClosestApproach = std::numeric_limits<double>::infinity();
    t.smallestCurvatureRadius = std::numeric_limits<double>::infinity();
    if (m < 1) {
        t.length = 0.0;
        t.thickness = radius;
        return t;
    }
    const std::vector<double> arc = arcLengths(points, closed); // m + 1 entries
    t.length = arc.back();
    for (int i = closed ? 0 : 1; i < (closed ? n : n - 1); ++i) {
        const Vec3 u = points[i] - points[(i + n - 1) % n];
        const Vec3 v = points[(i + 1) % n] - points[i];
        const double angle = std::atan2(u.cross(v).norm(), u.dot(v));
        if (angle > 0) {
            t.smallestCurvatureRadius =
                std::min(t.smallestCurvatureRadius, 0.5 * (u.norm() + v.norm()) / angle);
        }
    }
    std::vector<Box> boxes(m);
    for (int i = 0; i < m; ++i) {
        const Vec3& a = points[i];
        const Vec3& b = points[(i + 1) % n];
        boxes[i] = {a.cwiseMin(b).array() - radius, a.cwiseMax(b).array() + radius};
    }
    SpatialHash hash;
    hash.build(boxes, 2.0 * radius);
    const double limit = std::numbers::pi * radius;
    hash.selfPairs([&](int a, int b) {
        double s = 0.0, u = 0.0;
        const Vec3 &a0 = points[a], &a1 = points[(a + 1) % n], &b0 = points[b], &b1 = points[(b + 1) % n];
        closestOnSegments(a0, a1, b0, b1, s, u);
        const double sa = arc[a] + s * (arc[a + 1] - arc[a]);
        const double sb = arc[b] + u * (arc[b + 1] - arc[b]);
        double along = std::abs(sa - sb);
        if (closed) {
            along = std::min(along, t.length - along);
        }
        if (along <= limit) {
            return;
        }
        const double d = ((a0 + s * (a1 - a0)) - (b0 + u * (b1 - b0))).norm();
        t.halfClosestApproach = std::min(t.halfClosestApproach, 0.5 * d);
    });
    t.thickness = std::min({radius, t.halfClosestApproach, t.smallestCurvatureRadius});
    return t;
}

namespace {

/// The points of each rope, from the whole vector.
std::vector<std::vector<Vec3>> split(const Eigen::VectorXd& v, const std::vector<Chain>& chains) {
    std::vector<std::vector<Vec3>> out;
    for (const Chain& c : chains) {
        std::vector<Vec3> x(c.count);
        for (int i = 0; i < c.count; ++i) {
            x[i] = v.segment<3>(3 * (c.first + i));
        }
        out.push_back(std::move(x));
    }
    return out;
}

/// Minimise the energy from x through the stiffnesses (a continuation: each stage starts where the last one
/// stopped, and the overlaps it leaves, about the rope's tension over the stiffness, shrink with each). A
/// round is 100 iterations; a stage ends when a round lowers the energy by less than `still` of it (a
/// millionth for a closed knot, whose last per cent is its ropelength; a ten-thousandth for a pull, which
/// after that only creeps, the tails drawn out by the stretch of the rope's springs). `round`,
/// when given, is called after each with the state and may change it (a shrinking rope resampled: it then
/// returns a new energy). Returns false when cancelled.
template <class EnergyOf, class Round>
bool descend(EnergyOf energyOf, Eigen::VectorXd& x, double r, double maxMove, double still,
             const TightenOptions& options, TightenResult& result, Round round) {
    const double stiffnesses[] = {30.0, 100.0, 300.0, 1000.0, 3000.0, 10000.0, 30000.0};
    for (const double stiffness : stiffnesses) {
        // The last stage settles fully whatever `still` is, so that the constraints hold as the penalties
        // stiffen (a stage's first round may not have taken up its stiffness yet).
        const bool last = stiffness == stiffnesses[std::size(stiffnesses) - 1];
        const double enough = last ? std::min(still, 1e-6) : still;
        double lastEnergy = std::numeric_limits<double>::infinity();
        for (int rounds = 0; rounds < 400; ++rounds) {
            TightEnergy& energy = energyOf();
            energy.prepare(x, stiffness);
            result.steps += minimise(energy, x, 100, maxMove * r, 3.0 * r, options.deadline);
            Eigen::VectorXd g;
            const double e = energy(x, g);
            const double tightness = round(x);
            // (The round may have put a new energy in place of the old: ask for it again.)
            if (options.progress && !options.progress(split(x, energyOf().chains()), tightness)) {
                result.cancelled = true;
                result.error = "cancelled";
                return false;
            }
            if (Clock::now() >= options.deadline || result.steps >= options.maxSteps) {
                result.timedOut = Clock::now() >= options.deadline;
                return true;
            }
            if (lastEnergy - e < enough * std::abs(e)) {
                break;
            }
            lastEnergy = e;
        }
    }
    return true;
}

} // namespace

TightenResult tightenClosed(const Rope& rope, const TightenOptions& options) {
    TightenResult result;
    const auto start = Clock::now();
    if (!rope.closed) {
        result.error = "only a closed rope can be tightened alone; pull an open one tight by its ends";
        return result;
    }
    if (rope.points.size() < 8) {
        result.error = "the rope is too short to tighten (fewer than 8 spheres)";
        return result;
    }
    const double r = rope.radius;
    const double spacing = options.spacing > 0 ? options.spacing * r : rope.restSpacing();
    const Vec2 centre = centroid(rope.points).head<2>();
    const double length = polylineLength(rope.points, true);
    const auto chainOf = [&](int count) {
        Chain c;
        c.count = count;
        c.closed = true;
        c.radius = r;
        return c;
    };
    std::vector<Vec3> start0 = resample(rope.points, true, std::max(8, int(std::lround(length / spacing))));
    auto energy = std::make_unique<TightEnergy>(std::vector<Chain>{chainOf(int(start0.size()))},
                                                std::vector<Fixture>{});
    Eigen::VectorXd x = flatten(start0);
    std::vector<Vec3> best = start0;
    double bestRopelength = measureThickness(best, true, r).ropelength();
    const bool ok = descend(
        [&]() -> TightEnergy& { return *energy; }, x, r, 0.05, 1e-6, options, result,
        [&](Eigen::VectorXd& v) {
            std::vector<Vec3> now = unflatten(v);
            if (const double l = measureThickness(now, true, r).ropelength(); l < bestRopelength) {
                bestRopelength = l;
                best = now;
            }
            // Keep the resolution: as the rope shortens, fewer points of the same spacing.
            if (polylineLength(now, true) / double(now.size()) < 0.9 * spacing && now.size() > 8) {
                now = resample(now, true, std::max(8, int(std::lround(polylineLength(now, true) / spacing))));
                v = flatten(now);
                energy = std::make_unique<TightEnergy>(std::vector<Chain>{chainOf(int(now.size()))},
                                                       std::vector<Fixture>{});
            }
            return bestRopelength;
        });
    if (!ok) {
        return result;
    }
    // Scale to the rope's radius, a hair over, so that the thickness read is r (a ropelength is scale-free).
    const double scale = r / measureThickness(best, true, r).thickness * (1.0 + 1e-9);
    const Vec3 mean = centroid(best);
    for (Vec3& p : best) {
        p = mean + scale * (p - mean);
    }
    layOnGround(best, std::vector<double>(best.size(), r), centre, Vec3::Zero());
    Rope tight = rope;
    tight.points = std::move(best);
    tight.spacing = polylineLength(tight.points, true) / double(tight.points.size());
    tight.tight = true;
    result.thickness = measureThickness(tight.points, true, r);
    result.ropes.push_back(std::move(tight));
    result.seconds = secondsSince(start);
    return result;
}

namespace detail {

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::vector<std::vector<bool>> touchingSpheres(const std::vector<Rope>& ropes,
                                               const std::vector<Fixture>& fixtures, double nearFixture) {
    std::vector<Box> boxes;
    std::vector<std::pair<int, int>> owner;
    double largest = 0.0;
    for (int k = 0; k < int(ropes.size()); ++k) {
        for (int i = 0; i < int(ropes[k].points.size()); ++i) {
            const double pad = 1.1 * ropes[k].radius;
            boxes.push_back({ropes[k].points[i].array() - pad, ropes[k].points[i].array() + pad});
            owner.emplace_back(k, i);
        }
        largest = std::max(largest, ropes[k].radius);
    }
    std::vector<std::vector<bool>> touching(ropes.size());
    for (std::size_t k = 0; k < ropes.size(); ++k) {
        touching[k].assign(ropes[k].points.size(), false);
    }
    if (boxes.empty()) {
        return touching;
    }
    SpatialHash hash;
    hash.build(boxes, 2.2 * largest);
    hash.selfPairs([&](int a, int b) {
        const auto [k, i] = owner[a];
        const auto [l, j] = owner[b];
        const Rope &p = ropes[k], &q = ropes[l];
        if (k == l) {
            int gap = std::abs(i - j);
            if (p.closed) {
                gap = std::min(gap, int(p.points.size()) - gap);
            }
            if (double(gap) * p.restSpacing() <= std::numbers::pi * p.radius) {
                return;
            }
        }
        if ((p.points[i] - q.points[j]).norm() < 1.1 * (p.radius + q.radius)) {
            touching[k][i] = touching[l][j] = true;
        }
    });
    for (std::size_t k = 0; k < ropes.size(); ++k) {
        for (std::size_t i = 0; i < ropes[k].points.size(); ++i) {
            for (const Fixture& f : fixtures) {
                if (fixtureDistance(f, ropes[k].points[i]).distance < nearFixture) {
                    touching[k][i] = true;
                }
            }
        }
    }
    return touching;
}

namespace {

/// Each pulled point's index in the ropes' points laid one after another, and the unit force on it: away
/// from the knot's centre `centre3`, or for one rope with both ends pulled and far apart, along the line
/// between its ends. Nothing when a pulled point is not on the ropes.
std::optional<std::vector<std::pair<int, Vec3>>>
pullForces(const std::vector<Rope>& ropes, const std::vector<Chain>& chains,
           const std::vector<Fixture>& fixtures, const std::vector<RopePoint>& pulled, const Vec3& centre3) {
    std::vector<std::pair<int, Vec3>> pulls;
    for (const RopePoint& p : pulled) {
        if (p.rope < 0 || p.rope >= int(ropes.size()) || p.point < 0 ||
            p.point >= int(ropes[p.rope].points.size())) {
            return std::nullopt;
        }
        const std::vector<Vec3>& x = ropes[p.rope].points;
        const int n = int(x.size());
        Vec3 direction = x[p.point] - centre3;
        const Vec3 across = x.back() - x.front();
        const bool bothEnds = std::count_if(pulled.begin(), pulled.end(), [&](const RopePoint& q) {
                                  return q.rope == p.rope && (q.point == 0 || q.point == n - 1);
                              }) == 2;
        if (ropes.size() == 1 && fixtures.empty() && bothEnds && across.norm() > 4.0 * ropes[p.rope].radius &&
            (p.point == 0 || p.point == n - 1)) {
            direction = p.point == 0 ? Vec3(-across) : across;
        }
        direction.z() = 0.0; // pulled along the table
        if (!(direction.norm() > 1e-9)) {
            direction = Vec3::UnitX();
        }
        if (p.point == 0 || p.point == n - 1 || ropes[p.rope].closed) {
            pulls.emplace_back(chains[p.rope].first + p.point, direction.normalized());
        } else {
            // A bight is pulled as a hand or a hook holds one: over a rope's width, not at a point (a point
            // load would bend it sharper than the rope can go).
            const int from = std::max(1, p.point - 2), to = std::min(n - 2, p.point + 2);
            for (int i = from; i <= to; ++i) {
                pulls.emplace_back(chains[p.rope].first + i, direction.normalized() / double(to - from + 1));
            }
        }
    }
    return pulls;
}

/// The points held still, as indices into the ropes' points laid one after another: those `options` holds,
/// and of an open rope with only one end pulled, the other end, as a hand holds the standing part.
std::vector<int> heldPoints(const std::vector<Rope>& ropes, const std::vector<Chain>& chains,
                            const std::vector<RopePoint>& pulled, const TightenOptions& options) {
    std::vector<int> held;
    for (const RopePoint& p : options.held) {
        if (p.rope >= 0 && p.rope < int(ropes.size()) && p.point >= 0 && p.point < chains[p.rope].count) {
            held.push_back(chains[p.rope].first + p.point);
        }
    }
    for (int k = 0; k < int(ropes.size()); ++k) {
        const int n = chains[k].count;
        if (ropes[k].closed) {
            continue;
        }
        const auto pulls_ = [&](int point) {
            return std::any_of(pulled.begin(), pulled.end(),
                               [&](const RopePoint& q) { return q.rope == k && q.point == point; });
        };
        if (pulls_(0) != pulls_(n - 1)) {
            held.push_back(chains[k].first + (pulls_(0) ? n - 1 : 0));
        }
    }
    return held;
}

/// Where each rope touches itself (more than π r along it) or another: the knot, as the first and last
/// sphere of it (-1, -1 for a rope that touches nothing); the rest is tail.
std::vector<std::pair<int, int>> findKnotSpans(const std::vector<Rope>& ropes) {
    std::vector<std::pair<int, int>> spans;
    for (const std::vector<bool>& touching : touchingSpheres(ropes, {}, 0.0)) {
        const auto first = std::find(touching.begin(), touching.end(), true);
        const auto last = std::find(touching.rbegin(), touching.rend(), true);
        spans.emplace_back(first == touching.end() ? -1 : int(first - touching.begin()),
                           first == touching.end() ? -1 : int(touching.rend() - last) - 1);
    }
    return spans;
}

} // namespace

TightenResult pullTogether(const std::vector<Rope>& ropes, const std::vector<Fixture>& fixtures,
                           const TightenOptions& options) {
    TightenResult result;
    const auto start = Clock::now();
    if (ropes.empty()) {
        result.error = "no rope to pull tight";
        return result;
    }
    std::vector<Chain> chains;
    std::vector<Vec3> all; // every rope's points, one after another
    std::vector<double> radii;
    double smallest = std::numeric_limits<double>::infinity();
    int first = 0;
    for (const Rope& rope : ropes) {
        if (rope.points.size() < 8) {
            result.error = "a rope is too short to pull tight (fewer than 8 spheres)";
            return result;
        }
        Chain c;
        c.first = first;
        c.count = int(rope.points.size());
        c.closed = rope.closed;
        c.radius = rope.radius;
        c.restEdge = rope.closed ? 0.0 : rope.restSpacing();
        chains.push_back(c);
        all.insert(all.end(), rope.points.begin(), rope.points.end());
        radii.insert(radii.end(), rope.points.size(), rope.radius);
        smallest = std::min(smallest, rope.radius);
        first += c.count;
    }
    const Vec3 centre3 = centroid(all);

    // What is pulled, and which way: each pulled point away from the knot (the centroid of all the rope), or
    // for one rope with both ends pulled and far apart, along the line between its ends.
    std::vector<RopePoint> pulled = options.pull;
    if (pulled.empty()) {
        for (int k = 0; k < int(ropes.size()); ++k) {
            if (!ropes[k].closed) {
                pulled.push_back({k, 0});
                pulled.push_back({k, int(ropes[k].points.size()) - 1});
            }
        }
    }
    const std::optional<std::vector<std::pair<int, Vec3>>> forces =
        pullForces(ropes, chains, fixtures, pulled, centre3);
    if (!forces) {
        result.error = "no such point to pull";
        return result;
    }
    const std::vector<std::pair<int, Vec3>>& pulls = *forces;
    const std::vector<int> held = heldPoints(ropes, chains, pulled, options);
    TightEnergy energy(chains, fixtures);
    energy.pull(pulls, held);
    Eigen::VectorXd x = flatten(all);
    const bool ok =
        descend([&]() -> TightEnergy& { return energy; }, x, smallest, 0.05, 1e-4, options, result,
                [&](Eigen::VectorXd& v) {
                    double score = 0.0;
                    for (const auto& [i, direction] : pulls) {
                        score -= direction.dot(Vec3(v.segment<3>(3 * i)));
                    }
                    return score;
                });
    if (!ok) {
        return result;
    }
    // The stiffest stage's ropes: the earlier ones are pulled farther only by deeper overlaps.
    all = unflatten(x);
    if (fixtures.empty()) {
        Vec3 axis = Vec3::Zero();
        for (const auto& [i, direction] : pulls) {
            axis += direction.x() < 0 ? Vec3(-direction) : direction;
        }
        layOnGround(all, radii, centre3.head<2>(), axis.norm() > 0 ? axis : Vec3::UnitX());
    }
    for (std::size_t k = 0; k < ropes.size(); ++k) {
        Rope tight = ropes[k];
        tight.points.assign(all.begin() + chains[k].first, all.begin() + chains[k].first + chains[k].count);
        tight.tight = true;
        result.ropes.push_back(std::move(tight));
    }
    result.knotSpans = findKnotSpans(result.ropes);
    result.thickness =
        measureThickness(result.ropes[0].points, result.ropes[0].closed, result.ropes[0].radius);
    result.seconds = secondsSince(start);
    return result;
}

} // namespace detail

Bounds viewBounds(const Scene& scene) {
    std::vector<Rope> ropes;
    std::vector<std::size_t> tight;
    for (std::size_t k = 0; k < scene.objects.size(); ++k) {
        const SceneObject& o = scene.objects[k];
        if (o.isRope() && o.rope().tight && !o.rope().closed) {
            tight.push_back(k);
        }
        if (o.isRope()) {
            ropes.push_back(o.rope());
        }
    }
    if (tight.empty()) {
        return scene.bounds();
    }
    const std::vector<std::pair<int, int>> knots = detail::findKnotSpans(ropes);
    Bounds out;
    std::size_t rope = 0; // the place of object k among the ropes
    for (std::size_t k = 0; k < scene.objects.size(); ++k) {
        const SceneObject& o = scene.objects[k];
        if (!o.isRope()) {
            out.add(objectBounds(o));
            continue;
        }
        const auto [first, last] = knots[rope++];
        if (std::find(tight.begin(), tight.end(), k) == tight.end() || first < 0) {
            out.add(objectBounds(o));
            continue;
        }
        // A rope pulled tight: its knot, and four diameters of each tail.
        const Rope& r = o.rope();
        const int reach = int(std::ceil(8.0 * r.radius / std::max(r.restSpacing(), 1e-9)));
        const int lo = std::max(0, first - reach);
        const int hi = std::min(int(r.points.size()) - 1, last + reach);
        for (int i = lo; i <= hi; ++i) {
            out.add(r.points[i] - Vec3::Constant(r.radius));
            out.add(r.points[i] + Vec3::Constant(r.radius));
        }
    }
    return out;
}

} // namespace ou::physics
