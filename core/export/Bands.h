#pragma once

// Inside core/export: rope drawn as knot books draw it, a band of the rope's width with a dark outline and a
// clean white gap where it passes under another strand. Shared by the step sheets, the animations and the
// band style of the diagram pictures.

#include <QtCore/QPointF>
#include <QtGui/QColor>
#include <vector>

class QPainter;

namespace ou::exporters::detail {

/// The widths of a band, in page units.
struct BandStyle {
    /// The rope's width on the page (its diameter at the picture's scale).
    double width = 10.0;
    /// The dark edge on each side of the band.
    double outline = 1.5;
    /// The white margin kept round a strand where it passes over another: the gap the reader sees.
    double halo = 2.0;
    QColor outlineColor = QColor(24, 24, 24);
    /// The page under the picture: the halo is painted in it.
    QColor background = Qt::white;
};

/// One unbroken stretch of rope on the page.
struct BandStrand {
    /// The rope's own colour.
    QColor color;
    /// The centreline, in page units.
    std::vector<QPointF> points;
    /// Per point: true where it is the rope's working part (the end that moves; painted in the rope's full
    /// colour), false on the standing part (paler). Empty: all of it working.
    std::vector<bool> working;
    /// Its own width on the page where it is not the rope's (a rail's or a ring's tube); 0: the style's.
    double width = 0.0;
};

/// A post seen from above: a disc of its radius, under the ropes that lie round it.
struct BandDisc {
    QColor color;
    QPointF centre;
    double radius = 1.0;
};

/// The two fills of a band of `color` on its working part ({band, highlight}) or its standing part.
std::pair<QColor, QColor> bandFills(const QColor& color, bool working);

/// Every colour a band of `color` is painted in (for a GIF's palette): the fills and highlights of both
/// parts.
std::vector<QColor> bandColors(const QColor& color);

/// Paint the strands as bands: each an outline and a fill with a light stripe along its middle, in the order
/// given; then, at each of `crossings` (page units), the strand that passes there unbroken is painted again
/// over a short stretch with its halo, so that the ends of the strand broken under it, wherever they reach,
/// stop a clean margin short of its outline (a strand's order alone cannot do this: in an alternating knot
/// every strand passes over one it also passes under).
void paintBands(QPainter& painter, const std::vector<BandStrand>& strands,
                const std::vector<QPointF>& crossings, const BandStyle& style);

/// Paint the posts as discs with the bands' outline and a paler top: first, so that the ropes lie round (or
/// over) them.
void paintDiscs(QPainter& painter, const std::vector<BandDisc>& discs, const BandStyle& style);

} // namespace ou::exporters::detail
