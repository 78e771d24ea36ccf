#include "export/TextFormats.h"

#include "export/Picture.h"
#include "knot/Codes.h"
#include "model/Fixture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace ou::exporters::detail {

namespace {

std::string fixed(double x, int digits) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, x);
    std::string s = buf;
    if (s == "-0" || s.rfind("-0.", 0) == 0) {
        // "-0.00" reads badly and differs between platforms: print zero without a sign.
        bool allZero = true;
        for (char c : s) {
            allZero = allZero && (c == '-' || c == '0' || c == '.');
        }
        if (allZero) {
            s.erase(0, 1);
        }
    }
    return s;
}

std::string general(double x) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g", x);
    return buf;
}

} // namespace

std::string xmlEscaped(const std::string& text) {
    std::string out;
    for (const char c : text) {
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        default:
            out += c;
        }
    }
    return out;
}

std::string svgText(const Scene& scene, const ExportOptions& options) {
    const Picture p = layOut(scene, options, double(options.imageWidth));
    const auto pt = [](const Vec2& v) { return fixed(v.x(), 2) + " " + fixed(v.y(), 2); };
    std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    s += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + fixed(p.width, 0) + "\" height=\"" +
         fixed(p.height, 0) + "\" viewBox=\"0 0 " + fixed(p.width, 2) + " " + fixed(p.height, 2) + "\">\n";
    s += "  <title>" + xmlEscaped(pictureTitle(scene, options)) + "</title>\n";
    s += "  <desc>Exported by Overunder: the ropes seen from above, each under-strand broken at its "
         "crossing (" +
         std::to_string(p.gapCount) + " crossings).</desc>\n";
    s += "  <rect width=\"100%\" height=\"100%\" fill=\"#ffffff\"/>\n";
    for (const Picture::Disc& d : p.discs) {
        s += "  <circle class=\"post\" cx=\"" + fixed(d.centre.x(), 2) + "\" cy=\"" + fixed(d.centre.y(), 2) +
             "\" r=\"" + fixed(d.radius, 2) + "\" fill=\"" + d.color +
             "\" stroke=\"#5c5c5c\" stroke-width=\"" + fixed(0.5 * p.lineWidth, 2) + "\"/>\n";
    }
    s += "  <g fill=\"none\" stroke-linecap=\"round\" stroke-linejoin=\"round\" stroke-width=\"" +
         fixed(p.lineWidth, 2) + "\">\n";
    for (const Picture::Strand& strand : p.strands) {
        s += "    <path class=\"strand\" data-component=\"" + std::to_string(strand.component + 1) +
             "\" stroke=\"" + strand.color + "\" d=\"M " + pt(strand.points.front());
        for (std::size_t i = 1; i < strand.points.size(); ++i) {
            s += " L " + pt(strand.points[i]);
        }
        s += "\"/>\n";
    }
    s += "  </g>\n";
    if (!p.arrows.empty()) {
        s += "  <g class=\"arrows\" stroke=\"none\">\n";
        for (const Picture::Arrow& a : p.arrows) {
            s += "    <path fill=\"" + a.color + "\" d=\"M " + pt(a.tip) + " L " + pt(a.left) + " L " +
                 pt(a.right) + " Z\"/>\n";
        }
        s += "  </g>\n";
    }
    if (!p.labels.empty()) {
        s += "  <g class=\"crossing-numbers\" font-family=\"sans-serif\" font-size=\"" +
             fixed(p.fontSize, 2) +
             "\" text-anchor=\"middle\" dominant-baseline=\"central\" fill=\"#000000\">\n";
        for (const Picture::Label& l : p.labels) {
            s += "    <text x=\"" + fixed(l.at.x(), 2) + "\" y=\"" + fixed(l.at.y(), 2) + "\">" + l.text +
                 "</text>\n";
        }
        s += "  </g>\n";
    }
    return s + "</svg>\n";
}

std::string tikzText(const Scene& scene, const ExportOptions& options) {
    // 8 cm wide; TikZ's y axis points up, so flip the page's y back.
    const Picture p = layOut(scene, options, 8.0);
    const auto pt = [&](const Vec2& v) {
        std::string r("(");
        r += fixed(v.x(), 3);
        r += ",";
        r += fixed(p.height - v.y(), 3);
        r += ")";
        return r;
    };
    std::string s =
        "% Knot diagram exported by Overunder (\\usepackage{tikz}; each under-strand is broken at its "
        "crossing)\n";
    if (options.nameConvention) {
        s += "% " + pictureTitle(scene, options) + "\n";
    }
    s += "\\begin{tikzpicture}[x=1cm, y=1cm, line cap=round, line join=round]\n";
    // One TikZ colour per rope colour, named in order of appearance.
    std::vector<std::string> palette;
    const auto name = [&](const std::string& color) {
        auto it = std::find(palette.begin(), palette.end(), color);
        const std::size_t k = std::size_t(it - palette.begin());
        return "ropecolor" + std::string(1, char('A' + k % 26)) + (k >= 26 ? std::to_string(k / 26) : "");
    };
    const auto define = [&](const std::string& color) {
        if (std::find(palette.begin(), palette.end(), color) == palette.end()) {
            palette.push_back(color);
            std::string hex = color.substr(1);
            for (char& ch : hex) {
                ch = char(std::toupper(static_cast<unsigned char>(ch)));
            }
            s += "\\definecolor{" + name(color) + "}{HTML}{" + hex + "}\n";
        }
    };
    for (const Picture::Disc& d : p.discs) {
        define(d.color);
    }
    for (const Picture::Strand& strand : p.strands) {
        define(strand.color);
    }
    const double pt_per_cm = 72.27 / 2.54;
    for (const Picture::Disc& d : p.discs) {
        s += "\\filldraw[fill=" + name(d.color) +
             ", draw=black!60, line width=" + fixed(0.5 * p.lineWidth * pt_per_cm, 2) + "pt] " +
             pt(d.centre) + " circle (" + fixed(d.radius, 3) + ");\n";
    }
    for (const Picture::Strand& strand : p.strands) {
        s += "\\draw[" + name(strand.color) + ", line width=" + fixed(p.lineWidth * pt_per_cm, 2) + "pt] " +
             pt(strand.points.front());
        for (std::size_t i = 1; i < strand.points.size(); ++i) {
            s += i % 6 == 0 ? "\n    -- " : " -- ";
            s += pt(strand.points[i]);
        }
        s += ";\n";
    }
    for (const Picture::Arrow& a : p.arrows) {
        s += "\\fill[" + name(a.color) + "] " + pt(a.tip) + " -- " + pt(a.left) + " -- " + pt(a.right) +
             " -- cycle;\n";
    }
    for (const Picture::Label& l : p.labels) {
        s += "\\node[font=\\footnotesize] at " + pt(l.at) + " {" + l.text + "};\n";
    }
    return s + "\\end{tikzpicture}\n";
}

std::string pdFileText(const Scene& scene, const ExportOptions& options) {
    const knot::Diagram d = knot::buildDiagram(scene, options.diagram);
    std::string s = knot::pdText(knot::pdCode(d)) + "\n";
    int bare = 0;
    for (const auto& list : d.passages) {
        bare += list.empty() ? 1 : 0;
    }
    if (bare > 0) {
        s += "# and " + std::to_string(bare) +
             " component(s) without crossings, which a PD code cannot show\n";
    }
    return s;
}

std::string gaussFileText(const Scene& scene, const ExportOptions& options) {
    return knot::gaussText(knot::buildDiagram(scene, options.diagram));
}

std::optional<std::string> dtFileText(const Scene& scene, const ExportOptions& options, std::string& error) {
    const knot::Diagram d = knot::buildDiagram(scene, options.diagram);
    if (d.components.size() != 1) {
        error = "a DT code describes a knot, and this scene's ropes form " +
                std::to_string(d.components.size()) + " components";
        return std::nullopt;
    }
    if (d.crossings.empty()) {
        return std::string("\n");
    }
    return *knot::dtCode(d) + "\n";
}

namespace {

/// An OBJ text as it is written: the vertices are counted from 1 across all its objects.
class ObjWriter {
public:
    explicit ObjWriter(std::string header) : text_(std::move(header)) {}

    void object(const std::string& id) { text_ += "o " + id + "\n"; }
    void vertex(const Vec3& v) {
        text_ += "v " + general(v.x()) + " " + general(v.y()) + " " + general(v.z()) + "\n";
    }
    void face(std::size_t a, std::size_t b, std::size_t c) {
        text_ += "f " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(c) + "\n";
    }
    /// The number of the current object's first vertex.
    std::size_t base() const { return base_; }
    /// The next object's vertices are numbered after the current object's `count`.
    void advance(std::size_t count) { base_ += count; }
    const std::string& text() const { return text_; }

private:
    std::string text_;
    std::size_t base_ = 1; // OBJ counts vertices from 1
};

/// The unit vector nearest `hint` perpendicular to the unit `t` (the x or y axis where `hint` is along it).
Vec3 perpendicularTo(const Vec3& t, const Vec3& hint) {
    Vec3 v = hint - hint.dot(t) * t;
    if (v.norm() < 1e-6) {
        v = Vec3::UnitX() - t.x() * t;
        if (v.norm() < 1e-6) {
            v = Vec3::UnitY() - t.y() * t;
        }
    }
    return Vec3(v.normalized());
}

/// A tube's frame at each of its points.
struct TubeFrames {
    std::vector<Vec3> tangent, normal;
};

/// The tube's frames along the points: unit tangents, and normals by parallel transport (a closed rope's
/// leftover twist spread along it).
TubeFrames tubeFrames(const std::vector<Vec3>& points, bool closed) {
    const std::size_t n = points.size();
    TubeFrames frames{std::vector<Vec3>(n), std::vector<Vec3>(n)};
    std::vector<Vec3>& tangent = frames.tangent;
    std::vector<Vec3>& normal = frames.normal;
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3& prev = closed ? points[(i + n - 1) % n] : points[i == 0 ? 0 : i - 1];
        const Vec3& next = closed ? points[(i + 1) % n] : points[std::min(i + 1, n - 1)];
        Vec3 t = next - prev;
        tangent[i] = t.norm() > 0.0 ? t.normalized() : Vec3::UnitX();
    }
    normal[0] = perpendicularTo(tangent[0], Vec3::UnitZ());
    for (std::size_t i = 1; i < n; ++i) {
        normal[i] = perpendicularTo(tangent[i], normal[i - 1]);
    }
    if (closed) {
        const Vec3 back = perpendicularTo(tangent[0], normal[n - 1]);
        const double twist = std::atan2(tangent[0].dot(normal[0].cross(back)), normal[0].dot(back));
        for (std::size_t i = 1; i < n; ++i) {
            const double a = -twist * double(i) / double(n);
            const Vec3 b = tangent[i].cross(normal[i]);
            normal[i] = std::cos(a) * normal[i] + std::sin(a) * b;
        }
    }
    return frames;
}

/// A rope (of at least two points) as the tube of `sides` round its sphere centres, an open one capped by a
/// fan at each end.
void writeTube(ObjWriter& obj, const std::string& id, const Rope& rope, int sides) {
    const std::size_t n = rope.points.size();
    const bool closed = rope.closed && n >= 3;
    obj.object(id);
    const auto [tangent, normal] = tubeFrames(rope.points, closed);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3 b = tangent[i].cross(normal[i]);
        for (int j = 0; j < sides; ++j) {
            const double a = 2.0 * std::numbers::pi * double(j) / double(sides);
            obj.vertex(rope.points[i] + rope.radius * (std::cos(a) * normal[i] + std::sin(a) * b));
        }
    }
    const std::size_t base = obj.base();
    const auto ring = [&](std::size_t i, int j) { return base + (i % n) * sides + std::size_t(j % sides); };
    const std::size_t segments = closed ? n : n - 1;
    for (std::size_t i = 0; i < segments; ++i) {
        for (int j = 0; j < sides; ++j) {
            obj.face(ring(i, j), ring(i, j + 1), ring(i + 1, j + 1));
            obj.face(ring(i, j), ring(i + 1, j + 1), ring(i + 1, j));
        }
    }
    std::size_t count = n * sides;
    if (!closed) {
        obj.vertex(rope.points.front());
        obj.vertex(rope.points.back());
        const std::size_t c0 = base + count, c1 = base + count + 1;
        for (int j = 0; j < sides; ++j) {
            obj.face(c0, ring(0, j + 1), ring(0, j));
            obj.face(c1, ring(n - 1, j), ring(n - 1, j + 1));
        }
        count += 2;
    }
    obj.advance(count);
}

} // namespace

std::string objText(const Scene& scene, const ExportOptions& options) {
    const int sides = std::max(3, options.tubeSides);
    ObjWriter obj("# Exported by Overunder: ropes as tubes around their sphere centres, cloths as their "
                  "mid-surface. z is up.\n");
    for (const SceneObject& o : scene.objects) {
        if (!o.visible) {
            continue;
        }
        if (o.isCloth()) {
            const Cloth& cloth = o.cloth();
            obj.object(o.id);
            for (const Vec3& v : cloth.vertices) {
                obj.vertex(v);
            }
            for (const Face& f : cloth.faces) {
                obj.face(obj.base() + f[0], obj.base() + f[1], obj.base() + f[2]);
            }
            obj.advance(cloth.vertices.size());
            continue;
        }
        // A rod or ring as the tube of the spheres that stand for it, a post as the tube up its axis.
        Rope standIn;
        if (o.isFixed()) {
            const Fixture& f = o.fixture();
            standIn = f.kind == FixtureKind::Post ? Rope{f.radius, false, fixtureAxis(f, f.height), 0.0}
                                                  : fixtureAsRope(f);
        }
        const Rope& rope = o.isFixed() ? standIn : o.rope();
        if (rope.points.size() >= 2) {
            writeTube(obj, o.id, rope, sides);
        }
    }
    return obj.text();
}

} // namespace ou::exporters::detail
