#include "export/Bands.h"

#include <QtGui/QPainter>
#include <QtGui/QPainterPath>
#include <algorithm>
#include <cmath>

namespace ou::exporters::detail {

namespace {

QColor mixed(const QColor& a, const QColor& b, double t) {
    return QColor::fromRgbF(float(a.redF() + t * (b.redF() - a.redF())),
                            float(a.greenF() + t * (b.greenF() - a.greenF())),
                            float(a.blueF() + t * (b.blueF() - a.blueF())));
}

double distance(const QPointF& a, const QPointF& b) {
    return std::hypot(a.x() - b.x(), a.y() - b.y());
}

QPainterPath pathThrough(const std::vector<QPointF>& points, std::size_t from, std::size_t to) {
    QPainterPath path(points[from]);
    for (std::size_t i = from + 1; i <= to; ++i) {
        path.lineTo(points[i]);
    }
    return path;
}

bool workingAt(const BandStrand& s, std::size_t i) {
    return s.working.empty() || s.working[std::min(i, s.working.size() - 1)];
}

/// The light stripe along the middle of a band: what makes it read as rope rather than ribbon.
double highlightWidth(const BandStyle& style) {
    return 0.3 * style.width;
}

void strokeOutline(QPainter& painter, const BandStrand& s, const BandStyle& style, Qt::PenCapStyle cap) {
    painter.setPen(
        QPen(style.outlineColor, style.width + 2.0 * style.outline, Qt::SolidLine, cap, Qt::RoundJoin));
    painter.setBrush(Qt::NoBrush);
    painter.drawPath(pathThrough(s.points, 0, s.points.size() - 1));
}

/// The fill and the stripe, one run of points per part (working or standing). Runs meet with flat ends, the
/// later run starting a point early so that no wedge opens at the join; `roundEnds`: the strand's own two
/// ends are rounded (a rope's end, or where it goes under another), otherwise cut square (a patch).
void strokeFills(QPainter& painter, const BandStrand& s, const BandStyle& style, bool roundEnds) {
    const std::size_t n = s.points.size();
    for (const bool stripe : {false, true}) {
        const double width = stripe ? highlightWidth(style) : style.width;
        const auto colourAt = [&](std::size_t i) {
            const auto fills = bandFills(s.color, workingAt(s, i));
            return stripe ? fills.second : fills.first;
        };
        std::size_t start = 0;
        while (start + 1 < n) {
            std::size_t end = start + 1;
            while (end + 1 < n && workingAt(s, end) == workingAt(s, start)) {
                ++end;
            }
            painter.setPen(QPen(colourAt(start), width, Qt::SolidLine, Qt::FlatCap, Qt::RoundJoin));
            painter.setBrush(Qt::NoBrush);
            painter.drawPath(pathThrough(s.points, start > 0 ? start - 1 : 0, end));
            start = end;
        }
        if (roundEnds) {
            painter.setPen(Qt::NoPen);
            for (const std::size_t i : {std::size_t(0), n - 1}) {
                painter.setBrush(colourAt(i));
                painter.drawEllipse(s.points[i], 0.5 * width, 0.5 * width);
            }
        }
    }
}

/// Arc length at each point of a polyline.
std::vector<double> lengthsAlong(const std::vector<QPointF>& points) {
    std::vector<double> s(points.size(), 0.0);
    for (std::size_t i = 1; i < points.size(); ++i) {
        s[i] = s[i - 1] + distance(points[i - 1], points[i]);
    }
    return s;
}

/// The stretch of `s` between arc lengths a < b (clamped to the strand).
BandStrand stretch(const BandStrand& s, const std::vector<double>& along, double a, double b) {
    a = std::max(a, 0.0);
    b = std::min(b, along.back());
    BandStrand out{s.color, {}, {}, s.width};
    const auto pointAt = [&](double x, std::size_t& segment) {
        segment = 0;
        while (segment + 2 < along.size() && along[segment + 1] < x) {
            ++segment;
        }
        const double length = along[segment + 1] - along[segment];
        const double t = length > 0.0 ? std::clamp((x - along[segment]) / length, 0.0, 1.0) : 0.0;
        return s.points[segment] + t * (s.points[segment + 1] - s.points[segment]);
    };
    std::size_t first = 0, last = 0;
    const QPointF from = pointAt(a, first), to = pointAt(b, last);
    out.points.push_back(from);
    out.working.push_back(workingAt(s, first));
    for (std::size_t i = first + 1; i <= last; ++i) {
        out.points.push_back(s.points[i]);
        out.working.push_back(workingAt(s, i));
    }
    out.points.push_back(to);
    out.working.push_back(workingAt(s, last));
    return out;
}

/// Where a crossing lies on the strand that passes it unbroken: the strand and the arc length there.
struct OverPassage {
    std::size_t strand = 0;
    double at = 0.0;
};

/// The one strand that passes within a third of a band's width of `c` (the under-strand is broken well
/// away from it), or none when no strand or more than one does (a crossing left out of the picture).
std::optional<OverPassage> overPassage(const std::vector<BandStrand>& strands,
                                       const std::vector<std::vector<double>>& along, const QPointF& c,
                                       double near) {
    std::optional<OverPassage> found;
    for (std::size_t k = 0; k < strands.size(); ++k) {
        const auto& p = strands[k].points;
        double best = INFINITY, at = 0.0;
        for (std::size_t i = 0; i + 1 < p.size(); ++i) {
            const QPointF d = p[i + 1] - p[i];
            const double length2 = d.x() * d.x() + d.y() * d.y();
            const double t =
                length2 > 0.0
                    ? std::clamp(((c.x() - p[i].x()) * d.x() + (c.y() - p[i].y()) * d.y()) / length2, 0.0,
                                 1.0)
                    : 0.0;
            const double dist = distance(c, p[i] + t * d);
            if (dist < best) {
                best = dist;
                at = along[k][i] + t * std::sqrt(length2);
            }
        }
        if (best < near) {
            if (found) {
                return std::nullopt;
            }
            found = OverPassage{k, at};
        }
    }
    return found;
}

/// Where the halo at crossing `c` may paint: the bands of the strands other than `over` near it, widened by
/// the outline and the halo (where the broken strand's ends reach). Never the over-strand's own band where it
/// bends back near the crossing: a halo there cut a white crescent into it.
QPainterPath haloRegion(const std::vector<BandStrand>& strands, std::size_t over, const QPointF& c,
                        double radius, double width) {
    QPainterPath region;
    region.setFillRule(Qt::WindingFill);
    QPainterPathStroker stroker;
    stroker.setWidth(width);
    stroker.setCapStyle(Qt::RoundCap);
    stroker.setJoinStyle(Qt::RoundJoin);
    for (std::size_t k = 0; k < strands.size(); ++k) {
        const auto& p = strands[k].points;
        if (k == over || p.empty()) {
            continue;
        }
        // Each run of points near the crossing, with one point either side.
        std::size_t i = 0;
        while (i < p.size()) {
            while (i < p.size() && distance(p[i], c) > radius) {
                ++i;
            }
            if (i == p.size()) {
                break;
            }
            const std::size_t from = i > 0 ? i - 1 : 0;
            while (i < p.size() && distance(p[i], c) <= radius) {
                ++i;
            }
            const std::size_t to = std::min(i, p.size() - 1);
            QPainterPath run = pathThrough(p, from, to);
            if (from == to) {
                run.lineTo(p[to] + QPointF(1e-3, 0.0));
            }
            region = region.united(stroker.createStroke(run));
        }
    }
    return region;
}

} // namespace

std::pair<QColor, QColor> bandFills(const QColor& color, bool working) {
    const QColor white(Qt::white);
    return working ? std::pair(color, mixed(color, white, 0.45))
                   : std::pair(mixed(color, white, 0.5), mixed(color, white, 0.72));
}

std::vector<QColor> bandColors(const QColor& color) {
    const auto strong = bandFills(color, true), pale = bandFills(color, false);
    return {strong.first, strong.second, pale.first, pale.second};
}

void paintBands(QPainter& painter, const std::vector<BandStrand>& strands,
                const std::vector<QPointF>& crossings, const BandStyle& ropeStyle) {
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing);
    const auto styleOf = [&](const BandStrand& s) {
        BandStyle own = ropeStyle;
        own.width = s.width > 0.0 ? s.width : ropeStyle.width;
        return own;
    };
    std::vector<std::vector<double>> along;
    for (const BandStrand& s : strands) {
        along.push_back(lengthsAlong(s.points));
        if (s.points.size() < 2) {
            continue;
        }
        strokeOutline(painter, s, styleOf(s), Qt::RoundCap);
        strokeFills(painter, s, styleOf(s), true);
    }
    // The over-strand again at each crossing, over a stretch as long as the under-strand's ends can reach
    // into it at a shallow angle, with its halo: a margin of page white between it and them. The stretch
    // stays a band's width and a half from the strand's own ends, where it may pass under another strand
    // whose band its halo would cut. The outline runs a little past the halo and the fill past the outline,
    // so that no seam shows where the stretch joins the band painted before.
    for (const QPointF& c : crossings) {
        const auto over = overPassage(strands, along, c, ropeStyle.width / 3.0);
        if (!over) {
            continue;
        }
        const BandStrand& s = strands[over->strand];
        const BandStyle style = styleOf(s);
        const double reach = 2.0 * style.width, keepOff = 1.5 * style.width, overlap = 0.25 * style.width;
        const double length = along[over->strand].back();
        const double a = std::max(over->at - reach, std::min(keepOff, over->at));
        const double b = std::min(over->at + reach, std::max(length - keepOff, over->at));
        if (!(b > a)) {
            continue;
        }
        const BandStrand halo = stretch(s, along[over->strand], a, b);
        const double haloWidth = style.width + 2.0 * (style.outline + style.halo);
        // Only over the strands it separates the over-strand from; the over-strand is painted again there.
        const double regionRadius = reach + style.width, regionWidth = haloWidth + 2.0 * style.halo;
        painter.save();
        painter.setClipPath(haloRegion(strands, over->strand, c, regionRadius, regionWidth));
        painter.setPen(QPen(style.background, haloWidth, Qt::SolidLine, Qt::FlatCap, Qt::RoundJoin));
        painter.setBrush(Qt::NoBrush);
        painter.drawPath(pathThrough(halo.points, 0, halo.points.size() - 1));
        // Each layer reaches past the one before, so that no soft edge of one is left uncovered by the next.
        painter.setClipPath(
            haloRegion(strands, over->strand, c, regionRadius, regionWidth + 4.0 * style.outline));
        strokeOutline(painter, stretch(s, along[over->strand], a - overlap, b + overlap), style, Qt::FlatCap);
        painter.setClipPath(
            haloRegion(strands, over->strand, c, regionRadius, regionWidth + 8.0 * style.outline));
        strokeFills(painter, stretch(s, along[over->strand], a - 2.0 * overlap, b + 2.0 * overlap), style,
                    false);
        painter.restore();
    }
    painter.restore();
}

void paintDiscs(QPainter& painter, const std::vector<BandDisc>& discs, const BandStyle& style) {
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing);
    for (const BandDisc& d : discs) {
        const auto fills = bandFills(d.color, true);
        painter.setPen(QPen(style.outlineColor, style.outline));
        painter.setBrush(fills.first);
        painter.drawEllipse(d.centre, d.radius, d.radius);
        painter.setPen(Qt::NoPen);
        painter.setBrush(fills.second);
        painter.drawEllipse(d.centre, 0.6 * d.radius, 0.6 * d.radius);
    }
    painter.restore();
}

} // namespace ou::exporters::detail
