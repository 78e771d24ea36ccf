#include "io/Curves.h"

#include "io/Text.h"
#include "model/Polyline.h"

#include <QtGui/QColor>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace ou::io {

namespace {

/// The numbers of one line (commas or white space between them, a # comment ignored); false when a word is
/// not a finite number.
bool numbersOf(std::string line, std::vector<double>& out) {
    out.clear();
    if (const auto hash = line.find('#'); hash != std::string::npos) {
        line.erase(hash);
    }
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream in(line);
    std::string word;
    while (in >> word) {
        std::size_t used = 0;
        double v = 0;
        try {
            v = std::stod(word, &used);
        } catch (const std::exception&) {
            return false;
        }
        if (used != word.size() || !std::isfinite(v) || word.find_first_of("xX") != std::string::npos) {
            return false;
        }
        out.push_back(v);
    }
    return true;
}

void dropRepeatedEnd(Curve& c) {
    if (c.points.size() > 2 &&
        (c.points.front() - c.points.back()).norm() < 1e-9 * (1.0 + c.points.front().norm())) {
        c.points.pop_back();
    }
}

CurvesReadResult readXyz(std::string_view text, const std::string& name) {
    CurvesReadResult result;
    std::istringstream in{std::string(text)};
    std::string line;
    std::vector<double> v;
    Curve current;
    int number = 0;
    const auto finish = [&] {
        if (!current.points.empty()) {
            dropRepeatedEnd(current);
            result.curves.push_back(std::move(current));
            current = Curve{};
        }
    };
    while (std::getline(in, line)) {
        ++number;
        if (!numbersOf(line, v)) {
            result.error =
                name + ": line " + std::to_string(number) + ": expected x y z, got \"" + line + "\"";
            return result;
        }
        if (v.empty()) {
            // A blank line (or one of comment only) ends a component, when it was blank.
            if (line.find('#') == std::string::npos) {
                finish();
            }
            continue;
        }
        if (v.size() != 3) {
            result.error = name + ": line " + std::to_string(number) +
                           ": expected three numbers x y z, got " + std::to_string(v.size());
            return result;
        }
        current.points.emplace_back(v[0], v[1], v[2]);
    }
    finish();
    return result;
}

CurvesReadResult readVect(std::string_view text, const std::string& name) {
    CurvesReadResult result;
    // All the numbers after the VECT keyword, in order (the format is free-form).
    std::istringstream in{std::string(text)};
    std::string line;
    std::vector<double> numbers, v;
    int number = 0;
    bool keyword = false;
    while (std::getline(in, line)) {
        ++number;
        if (!keyword) {
            const auto start = line.find_first_not_of(" \t\r");
            if (start == std::string::npos || line[start] == '#') {
                continue;
            }
            if (line.compare(start, 4, "VECT") != 0) {
                result.error = name + ": line " + std::to_string(number) + ": expected VECT";
                return result;
            }
            keyword = true;
            line = line.substr(start + 4);
        }
        if (!numbersOf(line, v)) {
            result.error =
                name + ": line " + std::to_string(number) + ": expected numbers, got \"" + line + "\"";
            return result;
        }
        numbers.insert(numbers.end(), v.begin(), v.end());
    }
    const auto whole = [](double x) { return std::floor(x) == x && std::abs(x) < 1e8; };
    if (numbers.size() < 3 || !whole(numbers[0]) || !whole(numbers[1]) || !whole(numbers[2]) ||
        numbers[0] < 1 || numbers[1] < 1 || numbers[2] < 0) {
        result.error = name + ": expected the counts NPolylines NVertices NColors after VECT";
        return result;
    }
    const std::size_t lines = std::size_t(numbers[0]), vertices = std::size_t(numbers[1]),
                      colors = std::size_t(numbers[2]);
    const std::size_t need = 3 + 2 * lines + 3 * vertices + 4 * colors;
    if (numbers.size() < need) {
        result.error = name + ": the VECT ends early: its counts need " + std::to_string(need) +
                       " numbers, it has " + std::to_string(numbers.size());
        return result;
    }
    std::size_t total = 0;
    for (std::size_t i = 0; i < lines; ++i) {
        const double n = numbers[3 + i];
        if (!whole(n) || n == 0) {
            result.error =
                name + ": polyline " + std::to_string(i + 1) + "'s vertex count is not a whole number";
            return result;
        }
        total += std::size_t(std::abs(n));
    }
    if (total != vertices) {
        result.error = name + ": the polylines' vertex counts add up to " + std::to_string(total) + ", not " +
                       std::to_string(vertices);
        return result;
    }
    std::size_t at = 3 + 2 * lines;
    for (std::size_t i = 0; i < lines; ++i) {
        const double n = numbers[3 + i];
        Curve c;
        c.closed = n < 0; // a negative count: the polyline closes
        for (std::size_t k = 0; k < std::size_t(std::abs(n)); ++k, at += 3) {
            c.points.emplace_back(numbers[at], numbers[at + 1], numbers[at + 2]);
        }
        if (c.closed) {
            dropRepeatedEnd(c);
        }
        result.curves.push_back(std::move(c));
    }
    return result;
}

/// The least distance between two points of the curves farther apart along their curve than `skip` (or on
/// different curves), from samples `step` apart.
double closestApproach(const std::vector<std::vector<Vec3>>& sampled, const std::vector<bool>& closed,
                       double step, double skip) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t a = 0; a < sampled.size(); ++a) {
        for (std::size_t b = a; b < sampled.size(); ++b) {
            const auto& p = sampled[a];
            const auto& q = sampled[b];
            for (std::size_t i = 0; i < p.size(); ++i) {
                for (std::size_t j = a == b ? i + 1 : 0; j < q.size(); ++j) {
                    if (a == b) {
                        double along = double(j - i) * step;
                        if (closed[a]) {
                            along = std::min(along, double(p.size()) * step - along);
                        }
                        if (along <= skip) {
                            continue;
                        }
                    }
                    best = std::min(best, (p[i] - q[j]).norm());
                }
            }
        }
    }
    return best;
}

} // namespace

CurvesReadResult readCurves(std::string_view text, const std::string& name) {
    const auto start = text.find_first_not_of(" \t\r\n");
    CurvesReadResult result = start != std::string_view::npos && text.substr(start, 4) == "VECT"
                                  ? readVect(text, name)
                                  : readXyz(text, name);
    if (result.error.empty()) {
        if (result.curves.empty()) {
            result.error = name + ": no curve in it";
        }
        for (std::size_t i = 0; i < result.curves.size() && result.error.empty(); ++i) {
            if (result.curves[i].points.size() < (result.curves[i].closed ? 3u : 2u)) {
                result.error =
                    name + ": curve " + std::to_string(i + 1) + " has too few points to be a curve";
            }
            for (const Vec3& p : result.curves[i].points) {
                if (p.cwiseAbs().maxCoeff() > 1e6) {
                    result.error = name + ": curve " + std::to_string(i + 1) + " has a point beyond 1e6";
                    break;
                }
            }
        }
    }
    if (!result.error.empty()) {
        result.curves.clear();
    }
    return result;
}

CurvesReadResult loadCurves(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        return {{}, file.string() + ": cannot read the file"};
    }
    std::error_code ec;
    if (const auto size = std::filesystem::file_size(file, ec); !ec && size > (std::uintmax_t(1) << 28)) {
        return {{}, file.string() + ": larger than 256 MiB, more than a curve file holds"};
    }
    std::stringstream text;
    text << in.rdbuf();
    return readCurves(text.str(), file.string());
}

Scene ropesFromCurves(const std::vector<Curve>& curves, double radius) {
    // The scale: coarse samples of each curve, their closest approach beyond a little along the curve.
    double length = 0;
    for (const Curve& c : curves) {
        length += arcLengths(c.points, c.closed).back();
    }
    const double step = length / 1500.0;
    std::vector<std::vector<Vec3>> sampled;
    std::vector<bool> closed;
    for (const Curve& c : curves) {
        sampled.push_back(resampleEvenly(c.points, c.closed, step));
        closed.push_back(c.closed);
    }
    // Parts closer along the curve than a twentieth of its length are its own neighbourhood.
    const double approach = closestApproach(sampled, closed, step, std::max(3.0 * step, length / 20.0));
    const double wanted = 2.4 * radius;
    double scale = approach > 0 && std::isfinite(approach) ? std::max(1.0, wanted / approach) : 1.0;
    // Never so small that a curve is a stub of a few spheres: at least 40 spheres round.
    scale = std::max(scale, 40.0 * 0.5 * radius / std::max(length, 1e-12));
    Vec3 centre = Vec3::Zero();
    std::size_t count = 0;
    for (const Curve& c : curves) {
        for (const Vec3& p : c.points) {
            centre += p;
            ++count;
        }
    }
    centre /= double(std::max<std::size_t>(count, 1));
    Scene scene;
    double lowest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < curves.size(); ++i) {
        std::vector<Vec3> points;
        for (const Vec3& p : curves[i].points) {
            points.push_back(scale * (p - centre));
        }
        Rope rope;
        rope.radius = radius;
        rope.closed = curves[i].closed;
        rope.points = resampleEvenly(points, rope.closed, 0.5 * radius);
        rope.spacing = 0.0;
        for (const Vec3& p : rope.points) {
            lowest = std::min(lowest, p.z());
        }
        SceneObject o;
        o.id = "curve-" + std::to_string(i + 1);
        o.name = "Curve " + std::to_string(i + 1);
        o.color = Scene::paletteColor(i);
        o.shape = std::move(rope);
        scene.objects.push_back(std::move(o));
    }
    for (SceneObject& o : scene.objects) {
        for (Vec3& p : o.rope().points) {
            p.z() += radius - lowest;
        }
    }
    return scene;
}

std::string xyzText(const Scene& scene) {
    std::string out = "# Overunder: the ropes' centrelines, x y z a line, a blank line between ropes\n";
    bool first = true;
    for (const SceneObject& o : scene.objects) {
        if (!o.isRope()) {
            continue;
        }
        if (!first) {
            out += "\n";
        }
        first = false;
        out += "# " + o.name + (o.rope().closed ? " (closed)" : " (open)") + "\n";
        for (const Vec3& p : o.rope().points) {
            out += formatNumberExact(p.x()) + " " + formatNumberExact(p.y()) + " " +
                   formatNumberExact(p.z()) + "\n";
        }
    }
    return out;
}

std::string vectText(const Scene& scene) {
    std::vector<const SceneObject*> ropes;
    std::size_t vertices = 0;
    for (const SceneObject& o : scene.objects) {
        if (o.isRope()) {
            ropes.push_back(&o);
            vertices += o.rope().points.size();
        }
    }
    std::string out = "VECT\n# Overunder: the ropes' centrelines; a negative count closes the polyline\n";
    out += std::to_string(ropes.size()) + " " + std::to_string(vertices) + " " +
           std::to_string(ropes.size()) + "\n";
    for (const SceneObject* o : ropes) {
        const long n = long(o->rope().points.size());
        out += std::to_string(o->rope().closed ? -n : n) + " ";
    }
    out += "\n";
    for (std::size_t i = 0; i < ropes.size(); ++i) {
        out += "1 ";
    }
    out += "\n";
    for (const SceneObject* o : ropes) {
        for (const Vec3& p : o->rope().points) {
            out += formatNumberExact(p.x()) + " " + formatNumberExact(p.y()) + " " +
                   formatNumberExact(p.z()) + "\n";
        }
    }
    for (const SceneObject* o : ropes) {
        const QColor c(QString::fromStdString(o->color));
        out +=
            formatNumber(c.redF()) + " " + formatNumber(c.greenF()) + " " + formatNumber(c.blueF()) + " 1\n";
    }
    return out;
}

} // namespace ou::io
