#include "drag/Lead.h"

#include "check/SceneCheck.h"
#include "model/Fixture.h"
#include "model/Polyline.h"
#include "model/RopeSketch.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace ou::drag {

namespace {

/// The sharpest turn the end takes, as k·r: inside the simulation's bend limit (0.5), as a drawn rope's
/// corners are rounded to (RopeSketch).
constexpr double kTurn = 0.45;
/// Rope within this many radii of the end, along the rope, is the end's own neighbourhood, never a crossing:
/// the end turning as sharply as it can comes back within a diameter of itself only 11.7 radii on.
constexpr double kOwnReach = 4.0;
/// A strand the end touches again within this many radii of trail after it last touched it is the crossing it
/// made there still (a trail running on beside a strand it crossed), not a new one.
constexpr double kRegrip = 8.0;

Vec2 xy(const Vec3& p) {
    return {p.x(), p.y()};
}

} // namespace

Lead::Lead(Scene& scene, int object, RopeEnd end) : scene_(scene), object_(object), end_(end) {
    if (object < 0 || std::size_t(object) >= scene.objects.size() ||
        !scene.objects[std::size_t(object)].isRope()) {
        throw std::invalid_argument("lead: no rope with that index");
    }
    const SceneObject& o = scene.objects[std::size_t(object)];
    const Rope& rope = o.rope();
    if (rope.closed) {
        throw std::invalid_argument("'" + o.id + "' is a closed rope: it has no end to lead");
    }
    if (rope.points.size() < 3) {
        throw std::invalid_argument("'" + o.id + "' is too short to lead (fewer than three spheres)");
    }
    start_ = scene.clone();
    radius_ = rope.radius;
    spacing_ = rope.restSpacing();
    line_ = rope.points;
    if (end_ == RopeEnd::First) {
        std::reverse(line_.begin(), line_.end());
    }
    standing_ = line_.size();
    low_.assign(line_.size(), false);
    arc_ = arcLengths(line_, false);
    along_ = arc_;
    const Vec2 d = xy(line_.back()) - xy(line_[line_.size() - 2]);
    heading_ = d.norm() > 1e-12 ? Vec2(d.normalized()) : Vec2::UnitX();

    // The standing part slides in up to the first place it is held: a pinned sphere, or where it lies across
    // rope or cloth (a loop laid earlier), so that the lead never pulls what was laid before.
    limit_ = arc_.back();
    for (std::size_t i = 0; i < line_.size(); ++i) {
        const int sphere = end_ == RopeEnd::First ? int(line_.size() - 1 - i) : int(i);
        if (o.isPinned(sphere) || heldAt(i)) {
            limit_ = std::max(0.0, arc_[i] - 2.0 * radius_);
            break;
        }
    }
}

bool Lead::heldAt(std::size_t i) const {
    const Vec2 p = xy(line_[i]);
    // Its own rope, farther along it than the end's neighbourhood.
    for (std::size_t j = 0; j < line_.size(); ++j) {
        if (std::abs(arc_[j] - arc_[i]) > kOwnReach * radius_ && (xy(line_[j]) - p).norm() < 2.0 * radius_) {
            return true;
        }
    }
    for (std::size_t k = 0; k < scene_.objects.size(); ++k) {
        const SceneObject& other = scene_.objects[k];
        if (int(k) == object_ || !other.visible) {
            continue;
        }
        if (other.isRope()) {
            for (const Vec3& q : other.rope().points) {
                if ((xy(q) - p).norm() < radius_ + other.rope().radius) {
                    return true;
                }
            }
        } else if (other.isCloth()) {
            if (clothTopAt(other.cloth(), p) > -1e300) {
                return true;
            }
        } else if (restHeightOver(other.fixture(), p, radius_)) {
            return true;
        }
    }
    return false;
}

Vec2 Lead::endPoint() const {
    return xy(line_.back());
}

double Lead::laidLength() const {
    return arc_.back() - arc_[standing_ - 1];
}

double Lead::tailArc() const {
    return arc_.back() - (along_.back() - along_.front());
}

double Lead::spareLength() const {
    return std::max(0.0, limit_ - tailArc());
}

bool Lead::moveTo(const Vec2& target) {
    if (!target.allFinite() || ranOut_) {
        return !ranOut_;
    }
    const double turnRadius = radius_ / kTurn;
    const double distance = (target - endPoint()).norm();
    const int steps =
        int(std::ceil(distance / spacing_ + 2.0 * std::numbers::pi * turnRadius / spacing_)) + 4;
    bool reached = false;
    for (int s = 0; s < steps; ++s) {
        if ((target - endPoint()).norm() <= 0.5 * spacing_) {
            reached = true;
            break;
        }
        if (!stepTowards(target)) {
            break;
        }
    }
    reached = reached || (target - endPoint()).norm() <= 0.5 * spacing_;
    placeSpheres();
    return reached;
}

bool Lead::follow(const std::vector<Vec2>& path) {
    for (const Vec2& p : path) {
        moveTo(p);
        if (ranOut_) {
            return false;
        }
    }
    return true;
}

bool Lead::stepTowards(const Vec2& target) {
    const Vec2 e = endPoint();
    const Vec2 d = target - e;
    const double distance = d.norm();
    const double turnRadius = radius_ / kTurn;
    const double side = cross2(heading_, d);
    const double angle = std::atan2(side, heading_.dot(d));
    // A target inside the circle the end turns round at its tightest cannot be reached yet: it would need a
    // sharper bend than the rope takes.
    if (std::abs(angle) > 1e-6) {
        const Vec2 normal = side > 0 ? Vec2(-heading_.y(), heading_.x()) : Vec2(heading_.y(), -heading_.x());
        if ((target - (e + turnRadius * normal)).norm() < turnRadius) {
            return false;
        }
    }
    const double length = std::min(spacing_, distance);
    if (tailArc() + length > limit_) {
        ranOut_ = true;
        return false;
    }
    const double turn = std::clamp(angle, -length / turnRadius, length / turnRadius);
    const double c = std::cos(turn), s = std::sin(turn);
    heading_ = Vec2(c * heading_.x() - s * heading_.y(), s * heading_.x() + c * heading_.y()).normalized();
    const Vec2 p = e + length * heading_;
    const double z = heightAt(p);
    line_.emplace_back(p.x(), p.y(), z);
    low_.resize(line_.size(), false);
    low_.back() = underNow_;
    arc_.push_back(arc_.back() + (line_.back() - line_[line_.size() - 2]).norm());
    // The ramp up to what the end passes over: the last stretch of trail smoothed upwards, never the points
    // that pass under something.
    const std::size_t window = std::size_t(std::ceil(4.0 * radius_ / spacing_)) + 2;
    const std::size_t from = line_.size() > window ? line_.size() - window : 0;
    std::vector<bool> mask(line_.size(), false);
    for (std::size_t i = std::max(from, standing_); i + 1 < line_.size(); ++i) {
        mask[i] = !low_[i];
    }
    smoothUpwards(line_, false, 3, mask);
    updateArcs(from);
    return true;
}

/// Something under a new trail point: a rope sphere (the led rope's own line beyond the end's neighbourhood),
/// a cloth or a fixture, with the height at which the point would rest on it.
struct Lead::UnderItem {
    int object;
    /// Where on the strand: the point of the led rope's own line (which does not slide along as the
    /// spheres do), or the sphere of another rope; -1 for a cloth or a fixture.
    int key;
    int sphere;
    double rest, distance;
};

std::vector<Lead::UnderItem> Lead::itemsUnder(const Vec2& p, double& fixtures) const {
    const double r = radius_;
    const double ownEnd = arc_.back() - kOwnReach * r;
    const double tail = tailArc();
    std::vector<UnderItem> items;
    for (std::size_t j = 0; j < line_.size(); ++j) {
        if (arc_[j] < tail - 1e-9 || arc_[j] > ownEnd) {
            continue;
        }
        const double d = (xy(line_[j]) - p).norm();
        if (d < 2.0 * r) {
            items.push_back({object_, int(j), sphereAt(arc_[j]), restingHeight(line_[j].z(), r, r, d), d});
        }
    }
    fixtures = r;
    for (std::size_t k = 0; k < scene_.objects.size(); ++k) {
        const SceneObject& other = scene_.objects[k];
        if (int(k) == object_ || !other.visible) {
            continue;
        }
        if (other.isRope()) {
            const Rope& rope = other.rope();
            for (std::size_t i = 0; i < rope.points.size(); ++i) {
                const double d = (xy(rope.points[i]) - p).norm();
                if (d < r + rope.radius) {
                    items.push_back(
                        {int(k), int(i), int(i), restingHeight(rope.points[i].z(), rope.radius, r, d), d});
                }
            }
        } else if (other.isCloth()) {
            const double top = clothTopAt(other.cloth(), p);
            if (top > -1e300) {
                items.push_back({int(k), -1, -1, top + r, r});
            }
        } else if (const auto z = restHeightOver(other.fixture(), p, r)) {
            items.push_back({int(k), -1, -1, *z, r});
            fixtures = std::max(fixtures, *z);
        }
    }
    return items;
}

std::vector<int> Lead::crossingsOf(const std::vector<UnderItem>& items, const Vec2& p) {
    // The same object near the same place on it is one strand, which a trail running on beside it may
    // leave and touch again.
    const double r = radius_;
    const double here = arc_.back();
    const int reach = int(std::ceil(4.0 * r / spacing_)) + 2;
    const auto sameStrand = [&](const Active& a, const UnderItem& item) {
        return a.object == item.object &&
               (item.key < 0 || (item.key >= a.lo - reach && item.key <= a.hi + reach));
    };
    std::vector<int> active, itemCrossing(items.size(), -1);
    for (std::size_t m = 0; m < items.size(); ++m) {
        const UnderItem& item = items[m];
        int found = -1;
        for (int c = int(crossings_.size()) - 1; c >= 0 && found < 0; --c) {
            const Active& a = activeRanges_[std::size_t(c)];
            if (a.lastArc < here - kRegrip * r) {
                break; // crossings are met in order along the trail: the older ones are older still
            }
            if (sameStrand(a, item)) {
                found = c;
            }
        }
        if (found < 0) {
            LeadCrossing crossing;
            crossing.number = int(crossings_.size()) + 1;
            crossing.object = scene_.objects[std::size_t(item.object)].id;
            crossing.sphere = item.sphere;
            crossing.under = (mode_ == DragMode::Under || under_.count(crossing.number) > 0) &&
                             !scene_.objects[std::size_t(item.object)].isFixed();
            crossing.at = p;
            crossings_.push_back(crossing);
            activeRanges_.push_back({item.object, item.key, item.key, here});
            found = int(crossings_.size()) - 1;
        }
        Active& a = activeRanges_[std::size_t(found)];
        if (item.key >= 0) {
            a.lo = std::min(a.lo, item.key);
            a.hi = std::max(a.hi, item.key);
        }
        a.lastArc = here;
        itemCrossing[m] = found;
        if (std::find(active.begin(), active.end(), found) == active.end()) {
            active.push_back(found);
        }
    }
    active_ = active;
    return itemCrossing;
}

double Lead::heightAt(const Vec2& p) {
    double fixtures = 0;
    const std::vector<UnderItem> items = itemsUnder(p, fixtures);
    const std::vector<int> itemCrossing = crossingsOf(items, p);
    // On what it passes over; then what it passes under is lifted over it.
    double z = fixtures;
    bool under = false;
    for (std::size_t m = 0; m < items.size(); ++m) {
        if (crossings_[std::size_t(itemCrossing[m])].under) {
            under = true;
        } else {
            z = std::max(z, items[m].rest);
        }
    }
    if (under) {
        std::vector<int> lifted;
        for (const int c : active_) {
            if (crossings_[std::size_t(c)].under) {
                lifted.push_back(c);
            }
        }
        liftOver(p, z, lifted);
    }
    underNow_ = under;
    return z;
}

void Lead::liftOver(const Vec2& p, double z, const std::vector<int>& lifted) {
    const double r = radius_;
    const int reach = int(std::ceil(4.0 * r / spacing_)) + 2;
    auto passedUnder = [&](int object, int sphere) {
        for (const int c : lifted) {
            const Active& a = activeRanges_[std::size_t(c)];
            if (a.object == object && (sphere < 0 || (sphere >= a.lo - reach && sphere <= a.hi + reach))) {
                return true;
            }
        }
        return false;
    };
    // The led rope's own line: what was laid and the standing part.
    const double ownEnd = arc_.back() - kOwnReach * r;
    const double tail = tailArc();
    std::size_t lo = line_.size(), hi = 0;
    for (std::size_t j = 0; j < line_.size(); ++j) {
        if (arc_[j] < tail - 1e-9 || arc_[j] > ownEnd) {
            continue;
        }
        const double d = (xy(line_[j]) - p).norm();
        const double h = restingHeight(z, r, r, d);
        if (h > line_[j].z() && passedUnder(object_, int(j))) {
            line_[j].z() = h;
            lo = std::min(lo, j);
            hi = std::max(hi, j);
        }
    }
    if (lo <= hi) {
        const std::size_t window = std::size_t(std::ceil(4.0 * r / spacing_)) + 2;
        std::vector<bool> mask(line_.size(), false);
        for (std::size_t i = lo > window ? lo - window : 0; i <= std::min(hi + window, line_.size() - 1);
             ++i) {
            mask[i] = arc_[i] <= ownEnd && !low_[i];
        }
        smoothUpwards(line_, false, 3, mask);
        updateArcs(lo > window ? lo - window : 0);
    }
    for (std::size_t k = 0; k < scene_.objects.size(); ++k) {
        SceneObject& other = scene_.objects[k];
        if (int(k) == object_ || !other.visible || other.isFixed()) {
            continue;
        }
        if (other.isRope()) {
            Rope& rope = other.rope();
            std::vector<bool> mask(rope.points.size(), false);
            bool raised = false;
            for (std::size_t i = 0; i < rope.points.size(); ++i) {
                const double d = (xy(rope.points[i]) - p).norm();
                const double h = restingHeight(z, r, rope.radius, d);
                if (h > rope.points[i].z() && passedUnder(int(k), int(i))) {
                    rope.points[i].z() = h;
                    raised = true;
                    const std::size_t n = rope.points.size(), w = 8;
                    for (std::size_t m = i > w ? i - w : 0; m < std::min(n, i + w + 1); ++m) {
                        mask[m] = true;
                    }
                }
            }
            if (raised) {
                smoothUpwards(rope.points, rope.closed, 3, mask);
            }
        } else if (passedUnder(int(k), -1)) {
            Cloth& cloth = other.cloth();
            for (Vec3& v : cloth.vertices) {
                const double d = (xy(v) - p).norm();
                const double reachCloth = r + 0.5 * cloth.thickness;
                if (d < 2.0 * reachCloth) {
                    // A tent over the rope: full height above it, down to where it lay two reaches away.
                    const double top = z + reachCloth;
                    v.z() = std::max(v.z(), top - (top - v.z()) * std::max(0.0, d - reachCloth) / reachCloth);
                }
            }
        }
    }
}

int Lead::sphereAt(double arc) const {
    const double offset = arc_.back() - along_.back();
    const auto it = std::lower_bound(along_.begin(), along_.end(), arc - offset);
    std::size_t i =
        std::size_t(std::min<std::ptrdiff_t>(it - along_.begin(), std::ptrdiff_t(along_.size()) - 1));
    if (i > 0 && std::abs(along_[i - 1] + offset - arc) < std::abs(along_[i] + offset - arc)) {
        --i;
    }
    return end_ == RopeEnd::First ? int(along_.size() - 1 - i) : int(i);
}

void Lead::updateArcs(std::size_t from) {
    for (std::size_t j = std::max<std::size_t>(from, 1); j < line_.size(); ++j) {
        arc_[j] = arc_[j - 1] + (line_[j] - line_[j - 1]).norm();
    }
}

void Lead::placeSpheres() {
    std::vector<Vec3>& points = scene_.objects[std::size_t(object_)].rope().points;
    const std::size_t n = along_.size();
    const double offset = arc_.back() - along_.back();
    std::size_t segment = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double s = std::clamp(along_[i] + offset, 0.0, arc_.back());
        while (segment + 2 < line_.size() && arc_[segment + 1] < s) {
            ++segment;
        }
        const double length = arc_[segment + 1] - arc_[segment];
        const double t = length > 0 ? std::clamp((s - arc_[segment]) / length, 0.0, 1.0) : 0.0;
        const Vec3 q = line_[segment] + t * (line_[segment + 1] - line_[segment]);
        points[end_ == RopeEnd::First ? n - 1 - i : i] = q;
    }
}

void Lead::cancel() {
    scene_ = start_.clone();
    line_.clear();
}

physics::SettleReport Lead::finish(std::chrono::steady_clock::time_point deadline) {
    problems_.clear();
    problemsInWords_.clear();
    // What stretch is measured against: the scene as led (the led rope's spheres keep their spacing along
    // its line; what was passed under is lifted, its segments up the ramps drawn out).
    const Scene rest = scene_.clone();
    physics::SettleOptions options;
    options.deadline = deadline;
    const physics::SettleReport settle = physics::settle(scene_, options, &rest);
    if (settle.timedOut) {
        return settle;
    }
    if (check::checkScene(start_).whole()) {
        const check::CheckReport report = check::checkScene(scene_, {}, &rest);
        if (!report.whole()) {
            problems_ = report.problems(scene_);
            problemsInWords_ = report.problems(scene_, check::Wording::Plain);
        }
    }
    return settle;
}

LeadReport leadAlong(Scene& scene, int object, RopeEnd end, const std::vector<Vec2>& path,
                     const std::set<int>& under, std::chrono::steady_clock::time_point deadline,
                     DragMode mode) {
    LeadReport report;
    Lead lead(scene, object, end);
    lead.setUnder(under);
    lead.setMode(mode);
    const bool reached = lead.follow(path);
    report.crossings = lead.crossings();
    report.laidLength = lead.laidLength();
    report.spareLength = lead.spareLength();
    if (!reached) {
        report.ranOut = true;
        lead.cancel();
        return report;
    }
    report.settle = lead.finish(deadline);
    report.problems = lead.problems();
    if (report.settle.timedOut || !report.problems.empty()) {
        lead.cancel();
    }
    return report;
}

} // namespace ou::drag
