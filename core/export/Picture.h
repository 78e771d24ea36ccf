#pragma once

// Inside core/export: the knot drawing placed on a page, shared by the picture exporters.

#include "export/Exporter.h"
#include "knot/Drawing.h"

#include <string>
#include <vector>

namespace ou::exporters::detail {

/// The drawing in page coordinates: origin top left, y down, units of the page (px, pt or cm).
struct Picture {
    double width = 0.0, height = 0.0;
    /// Page units per scene unit.
    double scale = 1.0;
    double lineWidth = 1.0;
    double fontSize = 10.0;
    struct Strand {
        int component = 0;
        /// "#rrggbb": the colour of the rope the strand belongs to.
        std::string color;
        std::vector<Vec2> points;
        /// The band's own width on the page where it is not a rope's (a rail's or a ring's tube), else 0.
        double width = 0.0;
    };
    std::vector<Strand> strands;
    /// The posts seen from above (their axes are not strands): discs on the page.
    struct Disc {
        Vec2 centre;
        double radius = 1.0;
        std::string color;
    };
    std::vector<Disc> discs;
    struct Label {
        Vec2 at;
        std::string text;
    };
    std::vector<Label> labels;
    struct Arrow {
        int component = 0;
        std::string color;
        Vec2 tip, left, right;
    };
    std::vector<Arrow> arrows;
    std::vector<std::string> colors;
    int gapCount = 0;
    /// The rope's width on the page (the largest rope's diameter), for the band style.
    double ropeWidth = 1.0;
    /// Where the strands cross, on the page.
    std::vector<Vec2> crossings;
};

/// A post seen from above, in world units: pictures draw it as a disc (the strand of its axis is left out).
struct PostDisc {
    Vec2 centre = Vec2::Zero();
    double radius = 1.0;
    std::string color;
};

/// The posts among `objects` that the diagram takes (knot::inDiagram).
std::vector<PostDisc> postDiscs(const std::vector<SceneObject>& objects, const knot::DiagramOptions& options);

/// The fixture a strand of the knot drawing of `objects` belongs to (a rod's or ring's tube, a post's axis),
/// or nullptr (a rope's strand).
const Fixture* fixtureOf(const std::vector<SceneObject>& objects, const knot::DrawnStrand& strand);

/// Lay the scene's knot drawing out on a page `pageWidth` units wide (y flipped so that the page shows the
/// view from above).
Picture layOut(const Scene& scene, const ExportOptions& options, double pageWidth);

} // namespace ou::exporters::detail
