#include "drag/LayerDrag.h"

#include "check/SceneCheck.h"
#include "layers/ApparentLayers.h"
#include "model/Fixture.h"
#include "model/Polyline.h"
#include "swap/LayerOrder.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <tuple>

namespace ou::drag {
namespace {

bool insideTriangle(const Vec2& p, const Vec2& a, const Vec2& b, const Vec2& c) {
    const double d1 = cross2(b - a, p - a), d2 = cross2(c - b, p - b), d3 = cross2(a - c, p - c);
    return (d1 >= 0 && d2 >= 0 && d3 >= 0) || (d1 <= 0 && d2 <= 0 && d3 <= 0);
}

/// The height at `p` of the cloth's faces among `faces` (all of them when empty) that cover it in the top
/// view, the highest; nothing where none does.
std::optional<double> clothHeightAt(const Cloth& cloth, const std::vector<int>& faces, const Vec2& p) {
    std::optional<double> height;
    const auto visit = [&](const Face& f) {
        const Vec3 &a = cloth.vertices[std::size_t(f[0])], &b = cloth.vertices[std::size_t(f[1])],
                   &c = cloth.vertices[std::size_t(f[2])];
        const double area = cross2(b.head<2>() - a.head<2>(), c.head<2>() - a.head<2>());
        if (!(std::abs(area) > 1e-300) || !insideTriangle(p, a.head<2>(), b.head<2>(), c.head<2>())) {
            return;
        }
        const double u = cross2(b.head<2>() - p, c.head<2>() - p) / area;
        const double v = cross2(c.head<2>() - p, a.head<2>() - p) / area;
        const double z = u * a.z() + v * b.z() + (1.0 - u - v) * c.z();
        height = height ? std::max(*height, z) : z;
    };
    if (faces.empty()) {
        for (const Face& f : cloth.faces) {
            visit(f);
        }
    } else {
        for (const int f : faces) {
            visit(cloth.faces[std::size_t(f)]);
        }
    }
    return height;
}

// Projections overlap by more than a sliver: strands lying side by side, touching, do not overlap.
bool discOverlapsDisc(const Vec2& c1, double r1, const Vec2& c2, double r2) {
    const double reach = r1 + r2 - 0.1 * std::min(r1, r2);
    return (c1 - c2).squaredNorm() < reach * reach;
}

bool discOverlapsTriangle(const Vec2& c, double r, const Vec2& a, const Vec2& b, const Vec2& d) {
    if (insideTriangle(c, a, b, d)) {
        return true;
    }
    const double reach = 0.9 * r;
    return distanceToSegment(c, a, b) < reach || distanceToSegment(c, b, d) < reach ||
           distanceToSegment(c, d, a) < reach;
}

bool trianglesOverlap(const std::array<Vec2, 3>& t, const std::array<Vec2, 3>& u) {
    // Separating axes: the edge normals of both triangles; a sliver of overlap does not count.
    double scale = 0;
    for (int i = 0; i < 3; ++i) {
        scale = std::max({scale, (t[i] - t[(i + 1) % 3]).norm(), (u[i] - u[(i + 1) % 3]).norm()});
    }
    const double eps = 1e-3 * scale;
    for (const auto* tri : {&t, &u}) {
        for (int i = 0; i < 3; ++i) {
            const Vec2 e = (*tri)[(i + 1) % 3] - (*tri)[i];
            const Vec2 n(-e.y(), e.x());
            const double len = n.norm();
            if (!(len > 0)) {
                continue;
            }
            double a0 = std::numeric_limits<double>::infinity(), a1 = -a0, b0 = a0, b1 = -a0;
            for (int k = 0; k < 3; ++k) {
                a0 = std::min(a0, t[k].dot(n) / len);
                a1 = std::max(a1, t[k].dot(n) / len);
                b0 = std::min(b0, u[k].dot(n) / len);
                b1 = std::max(b1, u[k].dot(n) / len);
            }
            if (a1 <= b0 + eps || b1 <= a0 + eps) {
                return false;
            }
        }
    }
    return true;
}

int ropeIndexDistance(const Rope& rope, int i, int j) {
    const int n = static_cast<int>(rope.points.size());
    int d = std::abs(i - j);
    if (rope.closed) {
        d = std::min(d, n - d);
    }
    return d;
}

bool facesShareVertex(const Face& f, const Face& g) {
    for (int a : f) {
        for (int b : g) {
            if (a == b) {
                return true;
            }
        }
    }
    return false;
}

// Two fractions of one object that continue into each other: neighbouring spheres, faces sharing a vertex.
bool connected(const Scene& scene, const FractionRef& a, const FractionRef& b) {
    if (a.object != b.object) {
        return false;
    }
    const SceneObject& o = scene.objects[a.object];
    if (o.isFixed()) {
        return std::abs(a.index - b.index) <= 2; // spheres of the chain that stands for it
    }
    if (o.isRope()) {
        return ropeIndexDistance(o.rope(), a.index, b.index) <= 2;
    }
    return facesShareVertex(o.cloth().faces[a.index], o.cloth().faces[b.index]);
}

} // namespace

/// The fractions of an object at one of its points: the sphere, or the faces round the vertex.
std::vector<int> fractionsAround(const SceneObject& object, int point) {
    if (object.isRope()) {
        return {point};
    }
    std::vector<int> faces;
    const auto& all = object.cloth().faces;
    for (std::size_t f = 0; f < all.size(); ++f) {
        if (all[f][0] == point || all[f][1] == point || all[f][2] == point) {
            faces.push_back(int(f));
        }
    }
    return faces;
}

// --- ProjectedFractions
// --------------------------------------------------------------------------------------

void ProjectedFractions::update(const Scene& scene) {
    Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    double extent = 0;
    fractions_.clear();
    cellStart_.clear();
    cellItems_.clear();
    columns_ = rows_ = 0;
    std::vector<std::pair<Vec2, Vec2>>& boxes = boxes_;
    boxes.clear();
    for (std::size_t k = 0; k < scene.objects.size(); ++k) {
        const SceneObject& o = scene.objects[k];
        if (!o.active) {
            continue;
        }
        if (o.isRope() || o.isFixed()) {
            // A rod or ring as the chain of spheres that stands for it (a post stands for none: nothing
            // passes over or under it).
            const Rope standIn = o.isFixed() ? fixtureAsRope(o.fixture()) : Rope();
            const Rope& rope = o.isFixed() ? standIn : o.rope();
            for (std::size_t i = 0; i < rope.points.size(); ++i) {
                Fraction f;
                f.ref = {static_cast<int>(k), static_cast<int>(i)};
                f.depth = rope.points[i].z();
                f.halfThickness = rope.radius;
                f.sphere = true;
                f.a = rope.points[i].head<2>();
                f.radius = rope.radius;
                fractions_.push_back(f);
                boxes.emplace_back(f.a - Vec2::Constant(f.radius), f.a + Vec2::Constant(f.radius));
            }
        } else {
            const Cloth& cloth = o.cloth();
            for (std::size_t i = 0; i < cloth.faces.size(); ++i) {
                const Face& face = cloth.faces[i];
                Fraction f;
                f.ref = {static_cast<int>(k), static_cast<int>(i)};
                f.depth = (cloth.vertices[face[0]].z() + cloth.vertices[face[1]].z() +
                           cloth.vertices[face[2]].z()) /
                          3;
                f.halfThickness = 0.5 * cloth.thickness;
                f.sphere = false;
                f.a = cloth.vertices[face[0]].head<2>();
                f.b = cloth.vertices[face[1]].head<2>();
                f.c = cloth.vertices[face[2]].head<2>();
                fractions_.push_back(f);
                boxes.emplace_back(f.a.cwiseMin(f.b).cwiseMin(f.c), f.a.cwiseMax(f.b).cwiseMax(f.c));
            }
        }
    }
    for (const auto& [bmin, bmax] : boxes) {
        lo = lo.cwiseMin(bmin);
        hi = hi.cwiseMax(bmax);
        extent += (bmax - bmin).maxCoeff();
    }
    if (fractions_.empty() || !lo.allFinite() || !hi.allFinite()) {
        fractions_.clear();
        return;
    }
    origin_ = lo;
    cell_ = std::max(extent / static_cast<double>(fractions_.size()), 1e-9);
    // At most a few cells per fraction.
    const double width = hi.x() - lo.x(), height = hi.y() - lo.y();
    while ((width / cell_ + 1) * (height / cell_ + 1) > 4.0 * static_cast<double>(fractions_.size()) + 16) {
        cell_ *= 2;
    }
    columns_ = static_cast<int>(width / cell_) + 1;
    rows_ = static_cast<int>(height / cell_) + 1;
    cellStart_.assign(static_cast<std::size_t>(columns_) * rows_ + 1, 0);
    auto cellRange = [&](const Vec2& bmin, const Vec2& bmax, int& x0, int& y0, int& x1, int& y1) {
        x0 = std::clamp(static_cast<int>((bmin.x() - origin_.x()) / cell_), 0, columns_ - 1);
        y0 = std::clamp(static_cast<int>((bmin.y() - origin_.y()) / cell_), 0, rows_ - 1);
        x1 = std::clamp(static_cast<int>((bmax.x() - origin_.x()) / cell_), 0, columns_ - 1);
        y1 = std::clamp(static_cast<int>((bmax.y() - origin_.y()) / cell_), 0, rows_ - 1);
    };
    for (const auto& [bmin, bmax] : boxes) {
        int x0, y0, x1, y1;
        cellRange(bmin, bmax, x0, y0, x1, y1);
        for (int y = y0; y <= y1; ++y) {
            for (int x = x0; x <= x1; ++x) {
                ++cellStart_[static_cast<std::size_t>(y) * columns_ + x + 1];
            }
        }
    }
    for (std::size_t c = 1; c < cellStart_.size(); ++c) {
        cellStart_[c] += cellStart_[c - 1];
    }
    cellItems_.resize(static_cast<std::size_t>(cellStart_.back()));
    std::vector<int>& next = next_;
    next.assign(cellStart_.begin(), cellStart_.end() - 1);
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        int x0, y0, x1, y1;
        cellRange(boxes[i].first, boxes[i].second, x0, y0, x1, y1);
        for (int y = y0; y <= y1; ++y) {
            for (int x = x0; x <= x1; ++x) {
                cellItems_[next[static_cast<std::size_t>(y) * columns_ + x]++] = static_cast<int>(i);
            }
        }
    }
}

template <class Overlaps>
std::vector<int> ProjectedFractions::query(const Vec2& lo, const Vec2& hi, Overlaps overlaps) const {
    std::vector<int> out;
    if (fractions_.empty() || !lo.allFinite() || !hi.allFinite()) {
        return out;
    }
    const double fx0 = (lo.x() - origin_.x()) / cell_, fy0 = (lo.y() - origin_.y()) / cell_;
    const double fx1 = (hi.x() - origin_.x()) / cell_, fy1 = (hi.y() - origin_.y()) / cell_;
    if (fx1 < 0 || fy1 < 0 || fx0 >= columns_ || fy0 >= rows_) {
        return out;
    }
    const int x0 = std::max(0, static_cast<int>(fx0)), y0 = std::max(0, static_cast<int>(fy0));
    const int x1 = std::min(columns_ - 1, static_cast<int>(fx1)),
              y1 = std::min(rows_ - 1, static_cast<int>(fy1));
    for (int y = y0; y <= y1; ++y) {
        for (int x = x0; x <= x1; ++x) {
            const std::size_t c = static_cast<std::size_t>(y) * columns_ + x;
            for (int k = cellStart_[c]; k < cellStart_[c + 1]; ++k) {
                out.push_back(cellItems_[k]);
            }
        }
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    std::erase_if(out, [&](int i) { return !overlaps(fractions_[i]); });
    return out;
}

std::vector<int> ProjectedFractions::overlappingDisc(const Vec2& centre, double radius) const {
    return query(centre - Vec2::Constant(radius), centre + Vec2::Constant(radius), [&](const Fraction& f) {
        return f.sphere ? discOverlapsDisc(centre, radius, f.a, f.radius)
                        : discOverlapsTriangle(centre, radius, f.a, f.b, f.c);
    });
}

std::vector<int> ProjectedFractions::overlappingTriangle(const Vec2& a, const Vec2& b, const Vec2& c) const {
    return query(a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c), [&](const Fraction& f) {
        return f.sphere ? discOverlapsTriangle(f.a, f.radius, a, b, c)
                        : trianglesOverlap({a, b, c}, {f.a, f.b, f.c});
    });
}

// --- Section 4.2
// ---------------------------------------------------------------------------------------------

namespace {

/// The dragged fraction (the sphere, or the faces around the vertex) and what of the same object belongs to
/// it (chain neighbours; faces sharing a vertex with it), which are no layers of it.
class DraggedFraction {
public:
    DraggedFraction(const Scene& scene, const ProjectedFractions& projected, int object, int point,
                    const Vec2& from)
        : projected_(projected), dragged_(scene.objects[object]), object_(object), point_(point),
          from_(from) {
        if (dragged_.isRope()) {
            const Rope& r = dragged_.rope();
            const double spacing =
                r.segmentCount() > 0 ? r.length() / static_cast<double>(r.segmentCount()) : r.radius;
            neighbourhood_ =
                static_cast<int>(std::ceil(3.0 * r.radius / std::max(spacing, 1e-12 * r.radius)));
        } else {
            const auto& faces = dragged_.cloth().faces;
            for (std::size_t f = 0; f < faces.size(); ++f) {
                if (faces[f][0] == point || faces[f][1] == point || faces[f][2] == point) {
                    ownFaces_.push_back(static_cast<int>(f));
                }
            }
        }
    }

    /// The fractions of other parts whose projection overlaps the dragged fraction moved by `shift`.
    std::vector<int> layersAt(const Vec2& shift) const {
        std::vector<int> found;
        if (dragged_.isRope()) {
            found = projected_.overlappingDisc(from_ + shift, dragged_.halfThickness());
        } else {
            const Cloth& cloth = dragged_.cloth();
            for (int g : ownFaces_) {
                const Face& face = cloth.faces[g];
                const auto part = projected_.overlappingTriangle(cloth.vertices[face[0]].head<2>() + shift,
                                                                 cloth.vertices[face[1]].head<2>() + shift,
                                                                 cloth.vertices[face[2]].head<2>() + shift);
                found.insert(found.end(), part.begin(), part.end());
            }
            std::sort(found.begin(), found.end());
            found.erase(std::unique(found.begin(), found.end()), found.end());
        }
        std::erase_if(found, [&](int i) { return partOfDragged(projected_.fractions()[i]); });
        return found;
    }

private:
    bool partOfDragged(const ProjectedFractions::Fraction& f) const {
        if (f.ref.object != object_) {
            return false;
        }
        if (dragged_.isRope()) {
            return ropeIndexDistance(dragged_.rope(), f.ref.index, point_) <= neighbourhood_;
        }
        const auto& faces = dragged_.cloth().faces;
        for (int g : ownFaces_) {
            if (facesShareVertex(faces[g], faces[f.ref.index])) {
                return true;
            }
        }
        return false;
    }

    const ProjectedFractions& projected_;
    const SceneObject& dragged_;
    int object_;
    int point_;
    Vec2 from_;
    std::vector<int> ownFaces_;
    int neighbourhood_ = 0;
};

/// L′ and its counterpart at the target (fractions of `there`, -1 for none): the highest that continues a
/// layer below the dragged fraction here and the lowest that continues one above, after the mode's
/// adjustment (pass over, or under, what the dragged fraction newly meets).
std::pair<int, int> layersAround(const Scene& scene, const ProjectedFractions& projected,
                                 const std::vector<int>& here, const std::vector<int>& there, double depth,
                                 DragMode mode) {
    const auto& fr = projected.fractions();
    // L and the fractions above.
    std::vector<int> below, above;
    for (int i : here) {
        (fr[i].depth <= depth ? below : above).push_back(i);
    }
    auto continuesFrom = [&](int i, const std::vector<int>& set) {
        for (int j : set) {
            if (i == j || connected(scene, fr[i].ref, fr[j].ref)) {
                return true;
            }
        }
        return false;
    };
    int lower = -1, upper = -1;
    for (int i : there) {
        if (continuesFrom(i, below) && (lower < 0 || fr[i].depth > fr[lower].depth)) {
            lower = i;
        }
        if (continuesFrom(i, above) && (upper < 0 || fr[i].depth < fr[upper].depth)) {
            upper = i;
        }
    }
    if (mode == DragMode::Over) {
        for (int i : there) {
            if ((upper < 0 || fr[i].depth < fr[upper].depth) &&
                (lower < 0 || fr[i].depth > fr[lower].depth)) {
                lower = i;
            }
        }
    } else {
        for (int i : there) {
            if ((lower < 0 || fr[i].depth > fr[lower].depth) &&
                (upper < 0 || fr[i].depth < fr[upper].depth)) {
                upper = i;
            }
        }
    }
    return {lower, upper};
}

} // namespace

DepthDecision dragDepth(const Scene& scene, const ProjectedFractions& projected, int object, int point,
                        const Vec2& from, double depth, const Vec2& target, DragMode mode) {
    const double half = scene.objects[object].halfThickness();
    const auto& fr = projected.fractions();
    const DraggedFraction dragged(scene, projected, object, point, from);
    const std::vector<int> there = dragged.layersAt(target - from);
    auto [lower, upper] = layersAround(scene, projected, dragged.layersAt(Vec2::Zero()), there, depth, mode);

    DepthDecision decision;
    double z = depth;
    if (lower < 0) {
        // Nothing below at the target: the dragged fraction comes down towards the ground, a quarter of its
        // thickness per step (the paper keeps the previous depth; the simulation would bring it down later).
        z = depth - 0.5 * half;
    }
    const double lo = lower >= 0 ? fr[lower].depth + half + fr[lower].halfThickness : -1e300;
    const double hi = upper >= 0 ? fr[upper].depth - half - fr[upper].halfThickness : 1e300;
    if (lower >= 0 && upper >= 0 && fr[lower].depth > fr[upper].depth) {
        const bool over = mode == DragMode::Over;
        z = over ? lo : hi;
        (over ? upper : lower) = -1;
    } else if (lower >= 0 && upper >= 0 && hi < lo) {
        z = 0.5 * (fr[lower].depth + fr[upper].depth);
        decision.squeezed = true;
    } else {
        z = std::clamp(z, lo, hi);
    }
    decision.depth = std::max(z, half);
    for (int i : there) {
        if (lower >= 0 && fr[i].depth <= fr[lower].depth) {
            decision.passesOver.push_back(fr[i].ref);
        } else if (upper >= 0 && fr[i].depth >= fr[upper].depth) {
            decision.passesUnder.push_back(fr[i].ref);
        }
    }
    if (lower >= 0) {
        decision.lower = fr[lower].ref;
    }
    if (upper >= 0) {
        decision.upper = fr[upper].ref;
    }
    return decision;
}

// --- LayerDrag
// -----------------------------------------------------------------------------------------------

/// The order a drag means for the contacts of cloth: what overlapped when the drag began keeps its order
/// (the scene's apparent layers then); what the dragged object newly meets, it passes over, or under. The
/// simulation resolves contacts towards it, so that a card dragged across others never ends through one.
class LayerDrag::Order final : public physics::ContactOrder {
public:
    /// `start`, the scene when the drag began, must outlive the order.
    Order(const Scene& start, int dragged, DragMode mode)
        : layers_(start), order_(start, layers_), dragged_(dragged), mode_(mode) {}

    void setMode(DragMode mode) { mode_ = mode; }

    /// A pair that gave way: the dragged object's order against the other (+1 above), and where.
    struct GiveWay {
        int above = 1;
        std::set<int> fractions; ///< of the dragged object
    };

    int above(const Vec2& at, int objectA, int a, int objectB, int b) const override {
        const bool draggedA = objectA == dragged_, draggedB = objectB == dragged_;
        if (draggedA != draggedB) {
            const auto it = gaveWay_.find(draggedA ? objectB : objectA);
            if (it != gaveWay_.end() && it->second.fractions.count(draggedA ? a : b)) {
                return draggedA ? it->second.above : -it->second.above;
            }
        }
        if (const int o = order_.above(at, objectA, a, objectB, b); o != 0) {
            return o;
        }
        if (draggedA == draggedB) {
            return 0;
        }
        const int over = mode_ == DragMode::Over ? 1 : -1;
        return draggedA ? over : -over;
    }

    /// A drag step's decision for the dragged `point` at `target`: what it passes over and under there.
    struct Step {
        int point;
        Vec2 target;
        const DepthDecision* decision;
    };

    /// Where a step puts the dragged object over an object it lay under when the drag began, or under one it
    /// lay over (DepthDecision::passesOver and passesUnder against the scene's order then), that pair gives
    /// way: the two take the step's order over the whole of their overlap that holds the point (the overlap
    /// as the scene now projects), and keep it as the overlap grows. Elsewhere pairs keep the order they had.
    /// True when anything changed.
    bool giveWay(const Scene& scene, const ProjectedFractions& projected, const std::vector<Step>& steps) {
        const SceneObject& dragged = scene.objects[std::size_t(dragged_)];
        std::map<int, GiveWay> start;   // the object that gives way -> the order and fractions to grow from
        std::map<int, GiveWay> decided; // what the steps put the dragged object over or under, and where
        for (const auto& [object, way] : gaveWay_) {
            start[object] = {way.above, way.fractions};
        }
        for (const Step& step : steps) {
            const std::vector<int> own = fractionsAround(dragged, step.point);
            if (own.empty()) {
                continue;
            }
            auto contradicts = [&](const std::vector<FractionRef>& refs, int sign) {
                for (const FractionRef& f : refs) {
                    if (f.object == dragged_) {
                        continue;
                    }
                    // Only the mode's way: a drag over never takes the dragged object under what it lay over.
                    const bool against =
                        sign == (mode_ == DragMode::Over ? 1 : -1) &&
                        order_.above(step.target, dragged_, own.front(), f.object, f.index) == -sign;
                    for (auto* ways : {&decided, against ? &start : nullptr}) {
                        if (ways) {
                            GiveWay& way = (*ways)[f.object];
                            if (way.above != sign) {
                                way = {sign, {}};
                            }
                            way.fractions.insert(own.begin(), own.end());
                        }
                    }
                }
            };
            contradicts(step.decision->passesOver, 1);
            contradicts(step.decision->passesUnder, -1);
        }
        for (auto& [object, way] : start) {
            const std::set<int> grown = overlapHolding(scene, projected, object, way.fractions);
            way.fractions.insert(grown.begin(), grown.end());
        }
        // Passing under X where X lies under Y is passing under Y there (and over likewise): what the steps
        // decided and what gave way, through the objects they lie on.
        for (auto& [object, way] : start) {
            decided[object] = way;
        }
        for (auto& [object, way] : decided) {
            const std::set<int> grown = overlapHolding(scene, projected, object, way.fractions);
            way.fractions.insert(grown.begin(), grown.end());
        }
        for (std::size_t round = 0; round < scene.objects.size() && implied(scene, projected, decided, start);
             ++round) {
        }
        bool changed = start.size() != gaveWay_.size();
        for (auto& [object, way] : start) {
            const auto kept = gaveWay_.find(object);
            changed = changed || kept == gaveWay_.end() || kept->second.fractions != way.fractions ||
                      kept->second.above != way.above;
        }
        gaveWay_ = std::move(start);
        return changed;
    }

    /// Where cloth gave way to cloth, the one now meant on top lifted over the other where they overlap,
    /// before the contacts resolve the rest: the cloth that gives way changes sides with the dragged one
    /// over their whole overlap at once, and left to the contacts the two pushed each other up in turn,
    /// layers 30 thicknesses high (a card dragged under the place where the other two overlap). Pinned
    /// points stay.
    void liftToOrder(Scene& scene) const {
        SceneObject& dragged = scene.objects[std::size_t(dragged_)];
        if (!dragged.isCloth()) {
            return;
        }
        for (const auto& [object, way] : gaveWay_) {
            SceneObject& other = scene.objects[std::size_t(object)];
            if (!other.isCloth() || way.fractions.empty()) {
                continue;
            }
            const double gap = 0.5 * (dragged.cloth().thickness + other.cloth().thickness);
            const std::vector<int> faces(way.fractions.begin(), way.fractions.end());
            SceneObject& upper = way.above > 0 ? dragged : other;
            const Cloth& lower = way.above > 0 ? other.cloth() : dragged.cloth();
            const std::vector<int> lowerFaces = way.above > 0 ? std::vector<int>{} : faces;
            std::set<int> lifted; // of the upper cloth: the vertices of the faces that gave way, or all
            if (way.above > 0) {
                for (const int f : faces) {
                    const Face& face = upper.cloth().faces[std::size_t(f)];
                    lifted.insert(face.begin(), face.end());
                }
            } else {
                for (int v = 0; v < int(upper.cloth().vertices.size()); ++v) {
                    lifted.insert(v);
                }
            }
            for (const int v : lifted) {
                if (std::binary_search(upper.pinned.begin(), upper.pinned.end(), v)) {
                    continue;
                }
                Vec3& x = upper.cloth().vertices[std::size_t(v)];
                if (const auto below = clothHeightAt(lower, lowerFaces, x.head<2>())) {
                    x.z() = std::max(x.z(), *below + gap);
                }
            }
        }
    }

private:
    /// One round of what the pairs that gave way imply (see giveWay): where a fraction of the dragged object
    /// lies on X and Y, the dragged object takes its new order against X, X lies on the same side of Y, and
    /// the dragged object was on the other side of Y, Y gives way too from that fraction on. True when
    /// anything was added.
    bool implied(const Scene& scene, const ProjectedFractions& projected, std::map<int, GiveWay>& decided,
                 std::map<int, GiveWay>& ways) const {
        const SceneObject& dragged = scene.objects[std::size_t(dragged_)];
        const auto& fr = projected.fractions();
        std::vector<std::tuple<int, int, int>> found; // (Y, its order against the dragged, fraction)
        for (const auto& [x, way] : decided) {
            for (const int f : way.fractions) {
                std::vector<int> under;
                Vec2 at;
                if (dragged.isRope()) {
                    at = dragged.points()[std::size_t(f)].head<2>();
                    under = projected.overlappingDisc(at, dragged.rope().radius);
                } else {
                    const Face& face = dragged.cloth().faces[std::size_t(f)];
                    const auto& v = dragged.cloth().vertices;
                    at = (v[face[0]] + v[face[1]] + v[face[2]]).head<2>() / 3.0;
                    under = projected.overlappingTriangle(v[face[0]].head<2>(), v[face[1]].head<2>(),
                                                          v[face[2]].head<2>());
                }
                for (const int i : under) {
                    for (const int j : under) {
                        const FractionRef &xi = fr[i].ref, &yj = fr[j].ref;
                        if (xi.object != x || yj.object == x || yj.object == dragged_) {
                            continue;
                        }
                        const auto known = decided.find(yj.object);
                        if ((known != decided.end() && known->second.fractions.count(f)) ||
                            order_.above(at, xi.object, xi.index, yj.object, yj.index) != way.above ||
                            order_.above(at, dragged_, f, yj.object, yj.index) != -way.above) {
                            continue;
                        }
                        found.emplace_back(yj.object, way.above, f);
                    }
                }
            }
        }
        for (auto* map : {&ways, &decided}) {
            for (const auto& [y, above, f] : found) {
                GiveWay& way = (*map)[y];
                if (way.above != above) {
                    way = {above, {}};
                }
                way.fractions.insert(f);
            }
            for (const auto& [y, above, f] : found) {
                const std::set<int> grown = overlapHolding(scene, projected, y, (*map)[y].fractions);
                (*map)[y].fractions.insert(grown.begin(), grown.end());
            }
        }
        return !found.empty();
    }

    /// The fractions of the dragged object whose projection overlaps one of `object`, connected (neighbouring
    /// spheres, faces sharing a vertex) through such fractions to one of `from`.
    std::set<int> overlapHolding(const Scene& scene, const ProjectedFractions& projected, int object,
                                 const std::set<int>& from) const {
        const SceneObject& dragged = scene.objects[std::size_t(dragged_)];
        const auto& fr = projected.fractions();
        auto meets = [&](int index) {
            std::vector<int> found;
            if (dragged.isRope()) {
                found = projected.overlappingDisc(dragged.points()[std::size_t(index)].head<2>(),
                                                  dragged.rope().radius);
            } else {
                const Face& f = dragged.cloth().faces[std::size_t(index)];
                const auto& v = dragged.cloth().vertices;
                found =
                    projected.overlappingTriangle(v[f[0]].head<2>(), v[f[1]].head<2>(), v[f[2]].head<2>());
            }
            return std::any_of(found.begin(), found.end(), [&](int i) { return fr[i].ref.object == object; });
        };
        std::vector<std::vector<int>> pointFaces;
        if (dragged.isCloth()) {
            pointFaces.resize(dragged.pointCount());
            const auto& faces = dragged.cloth().faces;
            for (std::size_t f = 0; f < faces.size(); ++f) {
                for (int v : faces[f]) {
                    pointFaces[std::size_t(v)].push_back(int(f));
                }
            }
        }
        std::set<int> seen, held;
        std::vector<int> todo(from.begin(), from.end());
        while (!todo.empty()) {
            const int i = todo.back();
            todo.pop_back();
            if (!seen.insert(i).second || !meets(i)) {
                continue;
            }
            held.insert(i);
            if (dragged.isRope()) {
                const int n = int(dragged.pointCount());
                for (int j : {i - 1, i + 1}) {
                    if (dragged.rope().closed || (j >= 0 && j < n)) {
                        todo.push_back((j + n) % n);
                    }
                }
            } else {
                for (int v : dragged.cloth().faces[std::size_t(i)]) {
                    todo.insert(todo.end(), pointFaces[std::size_t(v)].begin(),
                                pointFaces[std::size_t(v)].end());
                }
            }
        }
        return held;
    }

    layers::ApparentLayers layers_;
    swap::LayerOrder order_;
    int dragged_;
    DragMode mode_;
    std::map<int, GiveWay> gaveWay_; // by the other object
};

LayerDrag::LayerDrag(Scene& scene, int object, int point, const LayerDragOptions& options)
    : scene_(scene), start_(scene.clone()), object_(object), point_(point), options_(options) {
    if (object < 0 || object >= static_cast<int>(scene.objects.size()) || point < 0 ||
        point >= static_cast<int>(scene.objects[object].pointCount())) {
        throw std::invalid_argument("no such object or point");
    }
    if (scene.objects[object].isFixed()) {
        throw std::invalid_argument("a fixed object is not dragged through the layers (move it as a whole)");
    }
    simulator_ = std::make_unique<physics::Simulator>(scene, options.simulation);
    if (std::any_of(scene.objects.begin(), scene.objects.end(),
                    [](const SceneObject& o) { return o.isCloth(); })) {
        order_ = std::make_unique<Order>(start_, object, options.mode);
        simulator_->setContactOrder(order_.get());
    }
    depth_ = scene.objects[object].points()[point].z();
}

LayerDrag::~LayerDrag() = default;

void LayerDrag::setMode(DragMode mode) {
    options_.mode = mode;
    if (order_) {
        order_->setMode(mode);
        simulator_->setContactOrder(order_.get()); // the contacts take the new order
    }
}

namespace {

/// The advancing front of an object dragged along `dir` (a unit vector) by its point `dragged`: the other
/// points whose motion leads out of the object's own footprint, in order. Of a rope, the spheres whose
/// leading edge no neighbour within three covers; of a cloth, the border vertices whose lead leaves every
/// face round them.
std::vector<int> advancingFront(const SceneObject& o, int dragged, const Vec2& dir) {
    std::vector<int> front;
    const auto& pts = o.points();
    if (o.isRope()) {
        const Rope& rope = o.rope();
        for (int i = 0; i < static_cast<int>(pts.size()); ++i) {
            const Vec2 lead = pts[i].head<2>() + rope.radius * dir;
            bool covered = false;
            for (int j = std::max(0, i - 3); j <= std::min<int>(static_cast<int>(pts.size()) - 1, i + 3);
                 ++j) {
                covered = covered || (j != i && (pts[j].head<2>() - lead).norm() < 0.9 * rope.radius);
            }
            if (!covered && i != dragged) {
                front.push_back(i);
            }
        }
        return front;
    }
    const Cloth& cloth = o.cloth();
    std::vector<char> leads(pts.size(), 1);
    double edge = 0;
    for (const Face& f : cloth.faces) {
        edge = std::max(edge, (pts[f[0]] - pts[f[1]]).head<2>().norm());
    }
    std::vector<char> boundary(pts.size(), 0);
    std::vector<std::array<int, 2>> edges;
    for (const Face& f : cloth.faces) {
        for (int e = 0; e < 3; ++e) {
            edges.push_back({std::min(f[e], f[(e + 1) % 3]), std::max(f[e], f[(e + 1) % 3])});
        }
    }
    std::sort(edges.begin(), edges.end());
    for (std::size_t e = 0; e < edges.size(); ++e) {
        const bool shared =
            (e > 0 && edges[e] == edges[e - 1]) || (e + 1 < edges.size() && edges[e] == edges[e + 1]);
        if (!shared) {
            boundary[edges[e][0]] = boundary[edges[e][1]] = 1;
        }
    }
    for (const Face& f : cloth.faces) {
        for (int k = 0; k < 3; ++k) {
            const Vec2 lead = pts[f[k]].head<2>() + 1e-3 * edge * dir;
            if (insideTriangle(lead, pts[f[0]].head<2>(), pts[f[1]].head<2>(), pts[f[2]].head<2>())) {
                leads[f[k]] = 0;
            }
        }
    }
    for (int i = 0; i < static_cast<int>(pts.size()); ++i) {
        if (boundary[i] && leads[i] && i != dragged) {
            front.push_back(i);
        }
    }
    return front;
}

} // namespace

DepthDecision LayerDrag::moveTo(const Vec2& target, int simulationSteps) {
    const SceneObject& o = scene_.objects[object_];
    const Vec3 at = o.points()[point_];
    if (!target.allFinite()) {
        return {at.z(), {}, {}, false, {}, {}};
    }
    projected_.update(scene_);
    const ProjectedFractions& projected = projected_;
    const DepthDecision decision =
        dragDepth(scene_, projected, object_, point_, at.head<2>(), at.z(), target, options_.mode);
    noteFixturesPassedOver(decision, target);
    physics::DragTarget drag;
    drag.object = object_;
    drag.point = point_;
    drag.target = Vec3(target.x(), target.y(), decision.depth);
    drag.intact = options_.intact;
    drag.passUnder = options_.mode == DragMode::Under;
    drag.overFixtures = overFixtures_;
    std::vector<std::pair<int, DepthDecision>> heldDecisions; // of the advancing front
    const Vec2 motion = target - at.head<2>();
    if (options_.intact && motion.norm() > 0) {
        for (int i : advancingFront(o, point_, motion / motion.norm())) {
            const auto& pts = o.points();
            const DepthDecision d = dragDepth(scene_, projected, object_, i, pts[i].head<2>(), pts[i].z(),
                                              pts[i].head<2>() + motion, options_.mode);
            drag.heldDepths.emplace_back(i, d.depth);
            heldDecisions.emplace_back(i, d);
        }
    }
    if (order_) {
        std::vector<Order::Step> steps{{point_, target, &decision}};
        for (const auto& [i, held] : heldDecisions) {
            steps.push_back({i, o.points()[std::size_t(i)].head<2>() + (target - at.head<2>()), &held});
        }
        if (order_->giveWay(scene_, projected, steps)) {
            simulator_->setContactOrder(order_.get()); // the contacts take the new order
            order_->liftToOrder(scene_);
        }
    }
    simulator_->setDrag(drag);
    for (int k = 0; k < std::max(1, simulationSteps); ++k) {
        simulator_->step();
    }
    depth_ = decision.depth;
    return decision;
}

void LayerDrag::noteFixturesPassedOver(const DepthDecision& decision, const Vec2& target) {
    const SceneObject& dragged = scene_.objects[std::size_t(object_)];
    if (!dragged.isRope() || options_.intact) {
        return;
    }
    // Per fixture passed over: the point of its stand-in chain nearest the target, and the chain's direction
    // there; the crossing is the target's foot on that line.
    std::vector<std::pair<int, int>> nearest; // fixture object, stand-in sphere
    for (const FractionRef& f : decision.passesOver) {
        const SceneObject& o = scene_.objects[std::size_t(f.object)];
        if (!o.isFixed()) {
            continue;
        }
        const Rope chain = fixtureAsRope(o.fixture());
        auto it =
            std::find_if(nearest.begin(), nearest.end(), [&](const auto& n) { return n.first == f.object; });
        if (it == nearest.end()) {
            nearest.emplace_back(f.object, f.index);
        } else if ((chain.points[std::size_t(f.index)].head<2>() - target).squaredNorm() <
                   (chain.points[std::size_t(it->second)].head<2>() - target).squaredNorm()) {
            it->second = f.index;
        }
    }
    const double radius = dragged.rope().radius;
    for (const auto& [fixture, index] : nearest) {
        const Rope chain = fixtureAsRope(scene_.objects[std::size_t(fixture)].fixture());
        const std::size_t n = chain.points.size();
        const std::size_t i = std::size_t(index);
        const std::size_t before = i > 0 ? i - 1 : (chain.closed ? n - 1 : i);
        const std::size_t after = i + 1 < n ? i + 1 : (chain.closed ? 0 : i);
        const Vec2 span = chain.points[after].head<2>() - chain.points[before].head<2>();
        if (!(span.norm() > 0.0)) {
            continue; // seen end on: nothing to slip under
        }
        const Vec2 along = span.normalized(), p = chain.points[i].head<2>();
        const Vec2 at = p + along * (target - p).dot(along);
        const bool known =
            std::any_of(overFixtures_.begin(), overFixtures_.end(), [&, fixture = fixture](const auto& c) {
                return c.fixture == fixture && std::abs((at - c.at).dot(c.along)) < radius;
            });
        if (!known) {
            overFixtures_.push_back({fixture, at, along});
        }
    }
}

physics::SettleReport LayerDrag::finish(const physics::SettleOptions& options) {
    simulator_->clearDrag();
    physics::SettleOptions settleOptions = options;
    settleOptions.simulation = options_.simulation;
    if (order_ && !settleOptions.order) {
        settleOptions.order = order_.get();
    }
    // A dragged cloth comes to rest in its own shape as it was before the drag (its edge lengths), not in
    // the one the drag pulled it into; a rope's shape is what the drag made of it.
    const bool cloth = scene_.objects[std::size_t(object_)].isCloth();
    const physics::SettleReport report = physics::settle(scene_, settleOptions, cloth ? &start_ : nullptr);
    if (cloth) {
        lengthenPressedCloth();
    }
    // As the swap does: the scene as a person sees it.
    problems_ = check::problemsIntroduced(scene_, start_);
    return report;
}

void LayerDrag::lengthenPressedCloth() {
    Cloth& cloth = scene_.objects[std::size_t(object_)].cloth();
    const std::vector<Vec3> settled = cloth.vertices;
    const auto crossings = [&] {
        std::set<int> faces;
        for (const check::FacePair& pair : check::checkScene(scene_).facePairs) {
            for (const auto& [o, f] :
                 {std::pair{pair.objectA, pair.faceA}, std::pair{pair.objectB, pair.faceB}}) {
                if (o == object_) {
                    faces.insert(f);
                }
            }
        }
        return faces;
    };
    Cloth lengthened = cloth;
    if (!lengthenPressedEdges(lengthened, start_.objects[std::size_t(object_)].cloth(),
                              scene_.objects[std::size_t(object_)].pinned)) {
        return; // nothing pressed short: no check needed
    }
    const std::set<int> before = crossings();
    cloth.vertices = std::move(lengthened.vertices);
    // Where a pressed vertex lay under a face sloping down to the ground, lengthening in the view alone moves
    // it into that face: such vertices go back to where the settle left them.
    for (int round = 0; round < 4; ++round) {
        bool reverted = false;
        for (const int f : crossings()) {
            if (before.count(f) == 0) {
                for (const int v : cloth.faces[std::size_t(f)]) {
                    reverted = reverted || cloth.vertices[std::size_t(v)] != settled[std::size_t(v)];
                    cloth.vertices[std::size_t(v)] = settled[std::size_t(v)];
                }
            }
        }
        if (!reverted) {
            break;
        }
    }
}

} // namespace ou::drag
