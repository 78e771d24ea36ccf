#include "SceneRenderer.h"

#include <QFile>
#include <QOpenGLShaderProgram>
#include <QVector4D>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <thread>

// Shaders live in resources/resources.qrc, compiled into this static library; register them once.
static void initOverunderResources() {
    Q_INIT_RESOURCE(resources);
}

namespace ou::ui {

namespace {

QString loadShader(const QString& name) {
    QFile file(":/overunder/shaders/" + name);
    if (!file.open(QIODevice::ReadOnly)) {
        return {};
    }
    return QString::fromUtf8(file.readAll());
}

QString buildProgram(QOpenGLShaderProgram& program, const QString& vertex, const QString& fragment) {
    if (!program.addShaderFromSourceCode(QOpenGLShader::Vertex, loadShader(vertex)) ||
        !program.addShaderFromSourceCode(QOpenGLShader::Fragment, loadShader(fragment)) || !program.link()) {
        return QStringLiteral("shader %1/%2: %3").arg(vertex, fragment, program.log());
    }
    return {};
}

void setColor(QOpenGLShaderProgram& program, const char* name, QColor c) {
    program.setUniformValue(name, QVector3D(float(c.redF()), float(c.greenF()), float(c.blueF())));
}

/// Order a mesh's triangles from the highest down: seen from above (the usual view) the layers of a folded
/// cloth under the top one then fail the depth test before they are shaded.
void drawTopFirst(TriangleMesh& mesh) {
    const std::size_t triangles = mesh.indices.size() / 3;
    std::vector<std::pair<float, std::size_t>> order(triangles);
    for (std::size_t t = 0; t < triangles; ++t) {
        float top = -std::numeric_limits<float>::infinity();
        for (std::size_t k = 0; k < 3; ++k) {
            top = std::max(top, mesh.vertices[mesh.indices[3 * t + k]].position[2]);
        }
        order[t] = {-top, t};
    }
    std::sort(order.begin(), order.end());
    std::vector<std::uint32_t> indices;
    indices.reserve(mesh.indices.size());
    for (const auto& [key, t] : order) {
        indices.insert(indices.end(), mesh.indices.begin() + std::ptrdiff_t(3 * t),
                       mesh.indices.begin() + std::ptrdiff_t(3 * t + 3));
    }
    mesh.indices = std::move(indices);
}

/// Add a small sphere (a pin's head) to the mesh.
void addPinHead(TriangleMesh& mesh, const Vec3& centre, double radius) {
    constexpr int sides = 12, rings = 6;
    const auto first = std::uint32_t(mesh.vertices.size());
    for (int j = 0; j <= rings; ++j) {
        const double polar = std::numbers::pi * j / rings;
        for (int i = 0; i < sides; ++i) {
            const double a = 2.0 * std::numbers::pi * i / sides;
            const Vec3 n(std::sin(polar) * std::cos(a), std::sin(polar) * std::sin(a), std::cos(polar));
            const Vec3 p = centre + radius * n;
            mesh.vertices.push_back(MeshVertex{{float(p.x()), float(p.y()), float(p.z())},
                                               {float(n.x()), float(n.y()), float(n.z())},
                                               -1.0f});
        }
    }
    for (int j = 0; j < rings; ++j) {
        for (int i = 0; i < sides; ++i) {
            const auto a = first + std::uint32_t(j * sides + i),
                       b = first + std::uint32_t(j * sides + (i + 1) % sides);
            const auto c = a + sides, d = b + sides;
            // Wound outwards (counter-clockwise seen from outside).
            for (const std::uint32_t k : {a, c, b, b, c, d}) {
                mesh.indices.push_back(k);
            }
        }
    }
}

} // namespace

SceneRenderer::SceneRenderer() = default;

SceneRenderer::~SceneRenderer() = default;

QString SceneRenderer::initialize() {
    initOverunderResources();
    if (!initializeOpenGLFunctions()) {
        return QStringLiteral("OpenGL 3.3 core profile is not available");
    }
    sceneProgram_ = std::make_unique<QOpenGLShaderProgram>();
    depthProgram_ = std::make_unique<QOpenGLShaderProgram>();
    if (QString error = buildProgram(*sceneProgram_, "scene.vert", "scene.frag"); !error.isEmpty()) {
        return error;
    }
    if (QString error = buildProgram(*depthProgram_, "depth.vert", "depth.frag"); !error.isEmpty()) {
        return error;
    }
    overlayProgram_ = std::make_unique<QOpenGLShaderProgram>();
    if (QString error = buildProgram(*overlayProgram_, "overlay.vert", "overlay.frag"); !error.isEmpty()) {
        return error;
    }
    glGenTextures(1, &layerMapTexture_);

    glGenTextures(1, &heightTexture_);
    glBindTexture(GL_TEXTURE_2D, heightTexture_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, heightMapSize_, heightMapSize_, 0,
                 GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    const float nothingAbove[4] = {1.0f, 1.0f, 1.0f, 1.0f};
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, nothingAbove);
    glGenTextures(1, &groundShadowTexture_);
    glBindTexture(GL_TEXTURE_2D, groundShadowTexture_);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, groundShadowSize_, groundShadowSize_, 0, GL_RED, GL_FLOAT,
                 nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    glGenFramebuffers(1, &heightFbo_);
    glBindFramebuffer(GL_FRAMEBUFFER, heightFbo_);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, heightTexture_, 0);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        return QStringLiteral("the height-map framebuffer is incomplete (0x%1)").arg(status, 0, 16);
    }
    initialized_ = true;
    return {};
}

void SceneRenderer::upload(GpuMesh& gpu, const TriangleMesh& mesh) {
    if (gpu.vao == 0) {
        glGenVertexArrays(1, &gpu.vao);
        glGenBuffers(1, &gpu.vbo);
        glGenBuffers(1, &gpu.ibo);
        glGenBuffers(1, &gpu.occlusionVbo);
    }
    glBindVertexArray(gpu.vao);
    glBindBuffer(GL_ARRAY_BUFFER, gpu.vbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(mesh.vertices.size() * sizeof(MeshVertex)), mesh.vertices.data(),
                 GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(mesh.indices.size() * sizeof(std::uint32_t)),
                 mesh.indices.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex),
                          reinterpret_cast<const void*>(offsetof(MeshVertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(MeshVertex),
                          reinterpret_cast<const void*>(offsetof(MeshVertex, normal)));
    glEnableVertexAttribArray(2);
    glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, sizeof(MeshVertex),
                          reinterpret_cast<const void*>(offsetof(MeshVertex, param)));
    // No shadow until it is baked.
    const std::vector<float> unshaded(mesh.vertices.size(), 0.0f);
    glBindBuffer(GL_ARRAY_BUFFER, gpu.occlusionVbo);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(unshaded.size() * sizeof(float)), unshaded.data(),
                 GL_DYNAMIC_DRAW);
    glEnableVertexAttribArray(3);
    glVertexAttribPointer(3, 1, GL_FLOAT, GL_FALSE, sizeof(float), nullptr);
    glBindVertexArray(0);
    gpu.indexCount = int(mesh.indices.size());
}

void SceneRenderer::destroy(GpuMesh& gpu) {
    if (gpu.vao != 0) {
        glDeleteVertexArrays(1, &gpu.vao);
        glDeleteBuffers(1, &gpu.vbo);
        glDeleteBuffers(1, &gpu.ibo);
        glDeleteBuffers(1, &gpu.occlusionVbo);
    }
    gpu = GpuMesh{};
}

void SceneRenderer::setScene(const Scene& scene) {
    if (!initialized_) {
        return;
    }
    while (meshes_.size() > scene.objects.size()) {
        destroy(meshes_.back());
        meshes_.pop_back();
    }
    meshes_.resize(scene.objects.size());
    cpuMeshes_.resize(scene.objects.size());
    double radiusSum = 0.0;
    int ropes = 0;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const SceneObject& object = scene.objects[i];
        GpuMesh& gpu = meshes_[i];
        cpuMeshes_[i] = buildObjectMesh(object);
        if (object.isCloth()) {
            drawTopFirst(cpuMeshes_[i]);
        }
        upload(gpu, cpuMeshes_[i]);
        gpu.color = QColor(QString::fromStdString(object.color));
        if (!gpu.color.isValid()) {
            gpu.color = QColor(QString::fromStdString(Scene::paletteColor(i)));
        }
        gpu.visible = object.visible;
        gpu.isRope = object.isRope();
        gpu.period = object.isRope() && object.rope().closed ? int(object.rope().points.size()) : 0;
        if (object.isRope()) {
            radiusSum += object.rope().radius;
            ++ropes;
        }
    }
    // Pins: a dark head on top of each pinned point of a visible object.
    TriangleMesh pins;
    const Bounds all = scene.bounds();
    const double span = all.empty() ? 1.0 : (all.max - all.min).head<2>().maxCoeff();
    for (const SceneObject& object : scene.objects) {
        if (!object.visible) {
            continue;
        }
        if (object.isFixed()) {
            continue;
        }
        const double size =
            object.isRope() ? 0.45 * object.rope().radius : std::max(0.008 * span, object.cloth().thickness);
        const double lift = object.isRope() ? 0.75 * object.rope().radius : 0.5 * object.cloth().thickness;
        for (const int p : object.pinned) {
            if (p >= 0 && std::size_t(p) < object.pointCount()) {
                addPinHead(pins, object.points()[std::size_t(p)] + Vec3(0, 0, lift), size);
            }
        }
    }
    upload(pins_, pins);
    pins_.color = pinColor();
    pins_.visible = !pins.indices.empty();
    // Borders and folds of the cloths, so that layers of one colour read apart: darker than a light cloth,
    // lighter than a dark one (a dark tie hid its layers).
    for (GpuMesh& mesh : outlines_) {
        destroy(mesh);
    }
    outlines_.clear();
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const SceneObject& object = scene.objects[i];
        if (object.visible && object.isCloth()) {
            GpuMesh& gpu = outlines_.emplace_back();
            upload(gpu, buildClothOutline(object.cloth()));
            const QColor c = meshes_[i].color;
            gpu.color = c.lightnessF() < 0.4 ? c.lighter(260) : c.darker(260);
        }
    }

    bounds_ = scene.bounds();
    if (bounds_.empty()) {
        bounds_.add(Vec3(-5, -5, 0));
        bounds_.add(Vec3(5, 5, 0));
    }
    const Vec3 extent = bounds_.max - bounds_.min;
    shadowSoftness_ = ropes > 0 ? radiusSum / ropes : 0.02 * std::max(extent.x(), extent.y());

    // The ground: a square well beyond the scene.
    const Vec3 centre = 0.5 * (bounds_.min + bounds_.max);
    const double half = 3.0 * std::max({extent.x(), extent.y(), 1.0});
    TriangleMesh ground;
    for (int k = 0; k < 4; ++k) {
        const double x = centre.x() + ((k == 1 || k == 2) ? half : -half);
        const double y = centre.y() + (k >= 2 ? half : -half);
        ground.vertices.push_back(MeshVertex{{float(x), float(y), 0.0f}, {0, 0, 1}, -1.0f});
    }
    ground.indices = {0, 1, 2, 0, 2, 3};
    upload(ground_, ground);
    groundCentre_ = centre;
    groundHalf_ = half;
    heightMapDirty_ = true;
}

void SceneRenderer::setPreview(const std::optional<Rope>& rope, QColor color) {
    if (!initialized_) {
        return;
    }
    if (!rope || rope->points.empty()) {
        preview_.visible = false;
        return;
    }
    upload(preview_, buildRopeMesh(*rope));
    preview_.color = color;
    preview_.visible = true;
    preview_.isRope = true;
}

void SceneRenderer::setLayerMap(const QImage& image, const QRectF& area) {
    if (!initialized_) {
        return;
    }
    layerMapVisible_ = !image.isNull() && !area.isEmpty();
    if (!layerMapVisible_) {
        return;
    }
    const QImage rgba = image.convertToFormat(QImage::Format_RGBA8888_Premultiplied);
    glBindTexture(GL_TEXTURE_2D, layerMapTexture_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, rgba.width(), rgba.height(), 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 rgba.constBits());
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    layerMapArea_ = area;
    // The quad lies just above the scene, so that in the top view it covers everything.
    const float z = float(std::max(bounds_.empty() ? 0.0 : bounds_.max.z(), 0.0) + 0.01);
    TriangleMesh quad;
    const float x0 = float(area.left()), y0 = float(area.top()), x1 = float(area.right()),
                y1 = float(area.bottom());
    quad.vertices = {MeshVertex{{x0, y0, z}, {0, 0, 1}, 0}, MeshVertex{{x1, y0, z}, {0, 0, 1}, 0},
                     MeshVertex{{x1, y1, z}, {0, 0, 1}, 0}, MeshVertex{{x0, y1, z}, {0, 0, 1}, 0}};
    quad.indices = {0, 1, 2, 0, 2, 3};
    upload(layerMapQuad_, quad);
}

void SceneRenderer::renderHeightMap() {
    const double pad = 4.0 * shadowSoftness_;
    const Vec3 lo = bounds_.min - Vec3(pad, pad, 0), hi = bounds_.max + Vec3(pad, pad, 0);
    const Vec3 centre = 0.5 * (lo + hi);
    shadowTop_ = float(std::max(hi.z(), 0.0) + pad);
    const float bottom = float(std::min(lo.z(), 0.0) - pad);
    shadowRange_ = shadowTop_ - bottom;
    QMatrix4x4 view, projection;
    view.lookAt(QVector3D(float(centre.x()), float(centre.y()), shadowTop_),
                QVector3D(float(centre.x()), float(centre.y()), shadowTop_ - 1.0f), QVector3D(0, 1, 0));
    projection.ortho(float(lo.x() - centre.x()), float(hi.x() - centre.x()), float(lo.y() - centre.y()),
                     float(hi.y() - centre.y()), 0.0f, shadowRange_);
    heightMapMatrix_ = projection * view;

    glBindFramebuffer(GL_FRAMEBUFFER, heightFbo_);
    glViewport(0, 0, heightMapSize_, heightMapSize_);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glClear(GL_DEPTH_BUFFER_BIT);
    depthProgram_->bind();
    depthProgram_->setUniformValue("viewProjection", heightMapMatrix_);
    drawMeshes(*depthProgram_, false);
    depthProgram_->release();
    heightMapDirty_ = false;
}

float SceneRenderer::heightAbove(double u, double v) const {
    // Outside the map nothing is above; inside, bilinear between texels (depth 0 = shadowTop).
    const int n = heightMapSize_;
    const double x = u * n - 0.5, y = v * n - 0.5;
    if (x < 0.0 || y < 0.0 || x > n - 1 || y > n - 1) {
        return shadowTop_ - shadowRange_;
    }
    const int x0 = int(x), y0 = int(y);
    const int x1 = std::min(x0 + 1, n - 1), y1 = std::min(y0 + 1, n - 1);
    const float fx = float(x - x0), fy = float(y - y0);
    auto at = [&](int i, int j) { return heights_[std::size_t(j) * std::size_t(n) + std::size_t(i)]; };
    const float depth =
        (at(x0, y0) * (1 - fx) + at(x1, y0) * fx) * (1 - fy) + (at(x0, y1) * (1 - fx) + at(x1, y1) * fx) * fy;
    return shadowTop_ - depth * shadowRange_;
}

float SceneRenderer::occlusionAt(const Vec3& p) const {
    // A disc of taps around the point (a Vogel spiral): each occluder above darkens, less the higher it is.
    const QVector4D h = heightMapMatrix_ * QVector4D(float(p.x()), float(p.y()), float(p.z()), 1.0f);
    const double u = 0.5 * h.x() + 0.5, v = 0.5 * h.y() + 0.5;
    const double uPerWorld = 0.5 * heightMapMatrix_(0, 0), vPerWorld = 0.5 * heightMapMatrix_(1, 1);
    const double softness = 1.5 * shadowSoftness_, falloff = 3.0 * shadowSoftness_,
                 bias = 0.08 * shadowSoftness_;
    constexpr int taps = 24;
    // The spiral's taps in a unit disc, computed once.
    static const std::array<std::array<double, 2>, taps> spiral = [] {
        std::array<std::array<double, 2>, taps> out{};
        for (int i = 0; i < taps; ++i) {
            const double r = std::sqrt((i + 0.5) / taps), a = i * 2.39996323;
            out[std::size_t(i)] = {r * std::cos(a), r * std::sin(a)};
        }
        return out;
    }();
    double occlusion = 0.0;
    for (const auto& [dx, dy] : spiral) {
        const double dh =
            heightAbove(u + dx * softness * uPerWorld, v + dy * softness * vPerWorld) - p.z() - bias;
        if (dh > 0.0) {
            const double s = std::min(1.0, dh / (2.0 * bias));
            occlusion += s * s * (3.0 - 2.0 * s) * std::exp(-dh / falloff);
        }
    }
    return float(occlusion / taps);
}

namespace {

/// `work(from, to)` over [0, n) in two halves at once, one on a thread of its own: the bake is the part of a
/// changed frame that the processor does alone (the software renderer waits for it), and it is the same
/// sum on any number of threads.
template <class Work>
void inTwo(int n, const Work& work) {
    if (n < 64) {
        work(0, n);
        return;
    }
    std::thread other([&] { work(n / 2, n); });
    work(0, n / 2);
    other.join();
}

} // namespace

void SceneRenderer::bakeShadows() {
    heights_.assign(std::size_t(heightMapSize_) * std::size_t(heightMapSize_), 1.0f);
    glBindFramebuffer(GL_FRAMEBUFFER, heightFbo_);
    glReadPixels(0, 0, heightMapSize_, heightMapSize_, GL_DEPTH_COMPONENT, GL_FLOAT, heights_.data());
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    for (std::size_t i = 0; i < meshes_.size(); ++i) {
        const std::vector<MeshVertex>& vertices = cpuMeshes_[i].vertices;
        std::vector<float> occlusion(vertices.size());
        inTwo(int(vertices.size()), [&](int from, int to) {
            for (int k = from; k < to; ++k) {
                const MeshVertex& vertex = vertices[std::size_t(k)];
                occlusion[std::size_t(k)] =
                    occlusionAt(Vec3(vertex.position[0], vertex.position[1], vertex.position[2]));
            }
        });
        glBindBuffer(GL_ARRAY_BUFFER, meshes_[i].occlusionVbo);
        glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(occlusion.size() * sizeof(float)), occlusion.data());
    }
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    // The ground texture covers the same area as the height map. Most of the ground has nothing above it
    // within the reach of the taps: a summed-area table of the covered height-map texels finds those at
    // once, and only the rest are sampled.
    const int m = heightMapSize_;
    coverage_.assign(std::size_t(m + 1) * std::size_t(m + 1), 0); // kept: baked again in every drag frame
    const auto sat = [&](int i, int j) -> int& {
        return coverage_[std::size_t(j) * std::size_t(m + 1) + std::size_t(i)];
    };
    for (int j = 0; j < m; ++j) {
        for (int i = 0; i < m; ++i) {
            const bool above = heights_[std::size_t(j) * std::size_t(m) + std::size_t(i)] < 1.0f;
            sat(i + 1, j + 1) = int(above) + sat(i, j + 1) + sat(i + 1, j) - sat(i, j);
        }
    }
    const int n = groundShadowSize_;
    std::vector<float> ground(std::size_t(n) * std::size_t(n), 0.0f);
    const QMatrix4x4 inverse = heightMapMatrix_.inverted();
    // The taps reach 1.5 × the softness (occlusionAt), plus a texel for the bilinear lookup; the map is
    // square but its area need not be, so the reach in texels differs along x and y.
    const auto reachAlong = [&](int axis) {
        return int(std::ceil(1.5 * shadowSoftness_ * 0.5 * std::abs(heightMapMatrix_(axis, axis)) * m)) + 2;
    };
    const int reachI = reachAlong(0), reachJ = reachAlong(1);
    inTwo(n, [&](int fromRow, int toRow) {
        for (int j = fromRow; j < toRow; ++j) {
            for (int i = 0; i < n; ++i) {
                const int ci = int((i + 0.5) * m / n), cj = int((j + 0.5) * m / n);
                const int i0 = std::clamp(ci - reachI, 0, m), i1 = std::clamp(ci + reachI + 1, 0, m);
                const int j0 = std::clamp(cj - reachJ, 0, m), j1 = std::clamp(cj + reachJ + 1, 0, m);
                if (sat(i1, j1) - sat(i0, j1) - sat(i1, j0) + sat(i0, j0) == 0) {
                    continue;
                }
                const QVector4D w = inverse * QVector4D(float(2.0 * (i + 0.5) / n - 1.0),
                                                        float(2.0 * (j + 0.5) / n - 1.0), 0, 1);
                ground[std::size_t(j) * std::size_t(n) + std::size_t(i)] =
                    occlusionAt(Vec3(w.x(), w.y(), 0.0));
            }
        }
    });
    glBindTexture(GL_TEXTURE_2D, groundShadowTexture_);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, n, n, GL_RED, GL_FLOAT, ground.data());
    glBindTexture(GL_TEXTURE_2D, 0);

    // The shadowed ground: the tiles of the texture where some texel (or a neighbour the filtering reads)
    // darkens the ground at all (0.002: well under one 8-bit shade). Elsewhere the cleared ground colour is
    // already right.
    const int tiles = 32, size = (n + tiles - 1) / tiles;
    const auto worldAt = [&](int i, int j) {
        const QVector4D w = inverse * QVector4D(float(2.0 * i / n - 1.0), float(2.0 * j / n - 1.0), 0, 1);
        return MeshVertex{{w.x(), w.y(), 0.0f}, {0, 0, 1}, -1.0f};
    };
    TriangleMesh shadowed;
    for (int tj = 0; tj * size < n; ++tj) {
        for (int ti = 0; ti * size < n; ++ti) {
            bool dark = false;
            for (int j = std::max(0, tj * size - 1); j < std::min(n, (tj + 1) * size + 1) && !dark; ++j) {
                for (int i = std::max(0, ti * size - 1); i < std::min(n, (ti + 1) * size + 1) && !dark; ++i) {
                    dark = ground[std::size_t(j) * std::size_t(n) + std::size_t(i)] > 0.002f;
                }
            }
            if (!dark) {
                continue;
            }
            const auto first = std::uint32_t(shadowed.vertices.size());
            const int i0 = ti * size, i1 = std::min(n, i0 + size), j0 = tj * size,
                      j1 = std::min(n, j0 + size);
            shadowed.vertices.push_back(worldAt(i0, j0));
            shadowed.vertices.push_back(worldAt(i1, j0));
            shadowed.vertices.push_back(worldAt(i1, j1));
            shadowed.vertices.push_back(worldAt(i0, j1));
            for (const std::uint32_t k : {0u, 1u, 2u, 0u, 2u, 3u}) {
                shadowed.indices.push_back(first + k);
            }
        }
    }
    upload(shadowedGround_, shadowed);
}

void SceneRenderer::drawMeshes(QOpenGLShaderProgram& program, bool withColor) {
    for (std::size_t i = 0; i < meshes_.size(); ++i) {
        const GpuMesh& gpu = meshes_[i];
        if (!gpu.visible || gpu.indexCount == 0) {
            continue;
        }
        if (withColor) {
            setColor(program, "baseColor", gpu.color);
            const bool hovered = hover_.object == int(i);
            program.setUniformValue("hoverMode", !hovered ? 0 : (gpu.isRope && hover_.param >= 0.0 ? 1 : 2));
            program.setUniformValue("hoverParam", float(hover_.param));
            program.setUniformValue("hoverPeriod", float(gpu.period));
        }
        // A rope's tube is closed and wound outwards: its inside never shows, and the software renderer
        // would fill it all the same. A cloth shows both sides.
        if (gpu.isRope) {
            glEnable(GL_CULL_FACE);
        } else {
            glDisable(GL_CULL_FACE);
        }
        glBindVertexArray(gpu.vao);
        glDrawElements(GL_TRIANGLES, gpu.indexCount, GL_UNSIGNED_INT, nullptr);
    }
    glDisable(GL_CULL_FACE);
    glBindVertexArray(0);
}

void SceneRenderer::render(const Camera& camera, unsigned fbo, QSize pixelSize) {
    if (!initialized_) {
        return;
    }
    if (heightMapDirty_) {
        renderHeightMap();
        bakeShadows();
    }
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, pixelSize.width(), pixelSize.height());
    // Where the ground fills the whole view (the top view, and most orbits), clear to the ground's colour
    // and draw only the shadowed part of it: the software renderer is bound by the pixels it fills.
    bool groundEverywhere = true;
    const QSizeF view = camera.viewportSize();
    for (const QPointF corner : {QPointF(0, 0), QPointF(view.width(), 0), QPointF(0, view.height()),
                                 QPointF(view.width(), view.height())}) {
        const std::optional<Vec3> p = camera.pointOnPlane(corner, 0.0);
        groundEverywhere = groundEverywhere && p && std::abs(p->x() - groundCentre_.x()) <= groundHalf_ &&
                           std::abs(p->y() - groundCentre_.y()) <= groundHalf_;
    }
    const QColor bg = groundEverywhere ? groundColor() : backgroundColor();
    glClearColor(float(bg.redF()), float(bg.greenF()), float(bg.blueF()), 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);

    QOpenGLShaderProgram& program = *sceneProgram_;
    program.bind();
    program.setUniformValue("viewProjection", camera.viewProjection());
    program.setUniformValue("eye", camera.eyePosition());
    program.setUniformValue("groundMatrix", heightMapMatrix_);
    program.setUniformValue("hoverWidth", 5.0f);
    program.setUniformValue("groundShadow", 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, groundShadowTexture_);

    // Objects first, so that the depth test skips the ground hidden under them (llvmpipe is fill bound).
    program.setUniformValue("isGround", false);
    drawMeshes(program, true);
    // The ground, pushed back a little so that what touches it wins the depth test.
    program.setUniformValue("isGround", true);
    program.setUniformValue("hoverMode", 0);
    setColor(program, "baseColor", groundColor());
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
    const GpuMesh& ground = groundEverywhere ? shadowedGround_ : ground_;
    glBindVertexArray(ground.vao);
    glDrawElements(GL_TRIANGLES, ground.indexCount, GL_UNSIGNED_INT, nullptr);
    glDisable(GL_POLYGON_OFFSET_FILL);

    for (const GpuMesh& outline : outlines_) {
        setColor(program, "baseColor", outline.color);
        program.setUniformValue("hoverMode", 0);
        glBindVertexArray(outline.vao);
        glDrawElements(GL_LINES, outline.indexCount, GL_UNSIGNED_INT, nullptr);
        glBindVertexArray(0);
    }
    // Pins and the preview of a rope being drawn: plain meshes in one colour each.
    for (const GpuMesh* mesh : {&pins_, &preview_}) {
        if (mesh->visible && mesh->indexCount > 0) {
            setColor(program, "baseColor", mesh->color);
            program.setUniformValue("hoverMode", 0);
            glBindVertexArray(mesh->vao);
            glDrawElements(GL_TRIANGLES, mesh->indexCount, GL_UNSIGNED_INT, nullptr);
            glBindVertexArray(0);
        }
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    program.release();

    if (layerMapVisible_ && layerMapQuad_.indexCount > 0) {
        glDisable(GL_DEPTH_TEST);
        glEnable(GL_BLEND);
        glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA); // the picture is premultiplied
        overlayProgram_->bind();
        overlayProgram_->setUniformValue("viewProjection", camera.viewProjection());
        overlayProgram_->setUniformValue(
            "area", QVector4D(float(layerMapArea_.left()), float(layerMapArea_.top()),
                              float(layerMapArea_.right()), float(layerMapArea_.bottom())));
        overlayProgram_->setUniformValue("image", 0);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, layerMapTexture_);
        glBindVertexArray(layerMapQuad_.vao);
        glDrawElements(GL_TRIANGLES, layerMapQuad_.indexCount, GL_UNSIGNED_INT, nullptr);
        glBindVertexArray(0);
        glBindTexture(GL_TEXTURE_2D, 0);
        overlayProgram_->release();
        glDisable(GL_BLEND);
        glEnable(GL_DEPTH_TEST);
    }
}

void SceneRenderer::release() {
    if (!initialized_) {
        return;
    }
    for (GpuMesh& gpu : meshes_) {
        destroy(gpu);
    }
    meshes_.clear();
    destroy(preview_);
    destroy(ground_);
    destroy(shadowedGround_);
    destroy(pins_);
    for (GpuMesh& mesh : outlines_) {
        destroy(mesh);
    }
    outlines_.clear();
    destroy(layerMapQuad_);
    glDeleteTextures(1, &layerMapTexture_);
    overlayProgram_.reset();
    glDeleteFramebuffers(1, &heightFbo_);
    glDeleteTextures(1, &heightTexture_);
    glDeleteTextures(1, &groundShadowTexture_);
    sceneProgram_.reset();
    depthProgram_.reset();
    initialized_ = false;
}

} // namespace ou::ui
