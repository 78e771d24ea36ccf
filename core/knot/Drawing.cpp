#include "knot/Drawing.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace ou::knot {

namespace {

Vec2 xy(const Vec3& p) {
    return {p.x(), p.y()};
}

} // namespace

double largestRopeRadius(const Scene& scene) {
    double r = 0.0;
    for (const SceneObject& o : scene.objects) {
        if (o.isRope()) {
            r = std::max(r, o.rope().radius);
        }
    }
    return r;
}

DiagramDrawing drawDiagram(const Diagram& d, double ropeRadius, const DrawingOptions& options) {
    DiagramDrawing out;
    Bounds box;
    for (const DiagramComponent& c : d.components) {
        for (std::size_t i = 0; i < c.points.size(); ++i) {
            if (c.sources[i].object >= 0) {
                box.add(c.points[i]);
            }
        }
        out.colors.push_back(c.color);
    }
    if (box.empty()) {
        return out;
    }
    const double size = std::max((xy(box.max) - xy(box.min)).norm(), 1e-9);
    out.gap = options.gap > 0.0 ? options.gap : ropeRadius > 0.0 ? 1.6 * ropeRadius : 0.015 * size;

    for (std::size_t ci = 0; ci < d.components.size(); ++ci) {
        const DiagramComponent& c = d.components[ci];
        const std::size_t n = c.points.size();
        std::vector<double> s(n + 1, 0.0);
        for (std::size_t i = 0; i < n; ++i) {
            s[i + 1] = s[i] + (xy(c.points[(i + 1) % n]) - xy(c.points[i])).norm();
        }
        const double length = s[n];
        // Cuts around the under-passages, as arc-length intervals (a cut may wrap past the start).
        std::vector<std::pair<double, double>> cuts;
        const auto& passages = d.passages[ci];
        std::vector<double> where;
        for (const Passage& p : passages) {
            where.push_back(s[p.at.segment] + p.at.t * (s[p.at.segment + 1] - s[p.at.segment]));
        }
        for (std::size_t k = 0; k < passages.size(); ++k) {
            const Passage& p = passages[k];
            if (p.over || d.crossings[p.crossing].onClosure) {
                continue;
            }
            ++out.gapCount;
            const double at = where[k];
            // A gap never reaches halfway to the next passage, so that every crossing keeps its own gap.
            double half = out.gap;
            if (passages.size() > 1) {
                const std::size_t m = passages.size();
                const double next = std::fmod(where[(k + 1) % m] - at + 2.0 * length, length);
                const double prev = std::fmod(at - where[(k + m - 1) % m] + 2.0 * length, length);
                half =
                    std::min(half, 0.45 * std::min(next > 0.0 ? next : length, prev > 0.0 ? prev : length));
            }
            double a = at - half, b = at + half;
            if (a < 0.0) {
                cuts.push_back({a + length, length});
                a = 0.0;
            }
            if (b > length) {
                cuts.push_back({0.0, b - length});
                b = length;
            }
            cuts.push_back({a, b});
        }
        std::sort(cuts.begin(), cuts.end());
        const auto cutAt = [&](double x) {
            for (const auto& [a, b] : cuts) {
                if (x > a && x < b) {
                    return true;
                }
            }
            return false;
        };
        // Walk the segments, splitting them at cut boundaries; keep what is outside cuts and not closing.
        std::vector<DrawnStrand> pieces;
        DrawnStrand current{int(ci), -1, {}};
        const auto flush = [&] {
            if (current.points.size() >= 2) {
                pieces.push_back(current);
            }
            current.points.clear();
        };
        const auto pointAt = [&](std::size_t i, double x) {
            const double len = s[i + 1] - s[i];
            const double t = len > 0.0 ? (x - s[i]) / len : 0.0;
            return Vec2(xy(c.points[i]) + t * (xy(c.points[(i + 1) % n]) - xy(c.points[i])));
        };
        for (std::size_t i = 0; i < n; ++i) {
            if (c.isClosingSegment(i)) {
                flush();
                continue;
            }
            std::vector<double> marks{s[i]};
            for (const auto& [a, b] : cuts) {
                if (a > s[i] && a < s[i + 1]) {
                    marks.push_back(a);
                }
                if (b > s[i] && b < s[i + 1]) {
                    marks.push_back(b);
                }
            }
            marks.push_back(s[i + 1]);
            std::sort(marks.begin(), marks.end());
            for (std::size_t k = 0; k + 1 < marks.size(); ++k) {
                const double a = marks[k], b = marks[k + 1];
                if (b <= a) {
                    continue;
                }
                if (cutAt(0.5 * (a + b))) {
                    flush();
                    continue;
                }
                if (current.points.empty()) {
                    current.object = c.sources[i].object;
                    current.points.push_back(pointAt(i, a));
                }
                current.points.push_back(pointAt(i, b));
            }
        }
        flush();
        // A closed curve drawn from its first point: join the last piece to the first when they meet there.
        if (pieces.size() >= 2 &&
            (pieces.back().points.back() - pieces.front().points.front()).norm() < 1e-12 &&
            !c.isClosingSegment(n - 1) && !cutAt(0.0)) {
            auto& last = pieces.back().points;
            last.insert(last.end(), pieces.front().points.begin() + 1, pieces.front().points.end());
            pieces.front() = std::move(pieces.back());
            pieces.pop_back();
        }
        // The arrow: in the middle of the longest piece.
        std::optional<OrientationArrow> arrow;
        double best = -1.0;
        for (const DrawnStrand& piece : pieces) {
            double len = 0.0;
            for (std::size_t k = 1; k < piece.points.size(); ++k) {
                len += (piece.points[k] - piece.points[k - 1]).norm();
            }
            if (len <= best) {
                continue;
            }
            best = len;
            double walked = 0.0;
            for (std::size_t k = 1; k < piece.points.size(); ++k) {
                const Vec2 step = piece.points[k] - piece.points[k - 1];
                if (walked + step.norm() >= 0.5 * len && step.norm() > 0.0) {
                    const double t = (0.5 * len - walked) / step.norm();
                    arrow = OrientationArrow{int(ci), piece.points[k - 1] + t * step, step.normalized()};
                    break;
                }
                walked += step.norm();
            }
        }
        if (arrow) {
            out.arrows.push_back(*arrow);
        }
        for (DrawnStrand& piece : pieces) {
            out.strands.push_back(std::move(piece));
        }
    }
    out.min = xy(box.min);
    out.max = xy(box.max);
    for (std::size_t k = 0; k < d.crossings.size(); ++k) {
        if (!d.crossings[k].onClosure) {
            out.crossings.push_back({int(k) + 1, d.crossings[k].point, d.crossings[k].sign});
        }
    }
    return out;
}

} // namespace ou::knot
