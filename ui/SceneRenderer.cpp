#include "SceneRenderer.h"

#include <QFile>
#include <QOpenGLShaderProgram>
#include <algorithm>
#include <cstddef>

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
    glBindVertexArray(0);
    gpu.indexCount = int(mesh.indices.size());
}

void SceneRenderer::destroy(GpuMesh& gpu) {
    if (gpu.vao != 0) {
        glDeleteVertexArrays(1, &gpu.vao);
        glDeleteBuffers(1, &gpu.vbo);
        glDeleteBuffers(1, &gpu.ibo);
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
    double radiusSum = 0.0;
    int ropes = 0;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const SceneObject& object = scene.objects[i];
        GpuMesh& gpu = meshes_[i];
        upload(gpu, buildObjectMesh(object));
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
        glBindVertexArray(gpu.vao);
        glDrawElements(GL_TRIANGLES, gpu.indexCount, GL_UNSIGNED_INT, nullptr);
    }
    glBindVertexArray(0);
}

void SceneRenderer::render(const Camera& camera, unsigned fbo, QSize pixelSize) {
    if (!initialized_) {
        return;
    }
    if (heightMapDirty_) {
        renderHeightMap();
    }
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, pixelSize.width(), pixelSize.height());
    const QColor bg = backgroundColor();
    glClearColor(float(bg.redF()), float(bg.greenF()), float(bg.blueF()), 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDisable(GL_CULL_FACE);

    QOpenGLShaderProgram& program = *sceneProgram_;
    program.bind();
    program.setUniformValue("viewProjection", camera.viewProjection());
    program.setUniformValue("eye", camera.eyePosition());
    program.setUniformValue("heightMapMatrix", heightMapMatrix_);
    program.setUniformValue("shadowTop", shadowTop_);
    program.setUniformValue("shadowRange", shadowRange_);
    program.setUniformValue("shadowSoftness", float(1.5 * shadowSoftness_));
    program.setUniformValue("shadowFalloff", float(3.0 * shadowSoftness_));
    program.setUniformValue("hoverWidth", 5.0f);
    program.setUniformValue("heightMap", 0);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, heightTexture_);

    // The ground first, pushed back a little so that what touches it wins the depth test.
    program.setUniformValue("isGround", true);
    program.setUniformValue("hoverMode", 0);
    setColor(program, "baseColor", groundColor());
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0f, 1.0f);
    glBindVertexArray(ground_.vao);
    glDrawElements(GL_TRIANGLES, ground_.indexCount, GL_UNSIGNED_INT, nullptr);
    glDisable(GL_POLYGON_OFFSET_FILL);

    program.setUniformValue("isGround", false);
    drawMeshes(program, true);
    if (preview_.visible && preview_.indexCount > 0) {
        setColor(program, "baseColor", preview_.color);
        program.setUniformValue("hoverMode", 0);
        glBindVertexArray(preview_.vao);
        glDrawElements(GL_TRIANGLES, preview_.indexCount, GL_UNSIGNED_INT, nullptr);
        glBindVertexArray(0);
    }
    glBindTexture(GL_TEXTURE_2D, 0);
    program.release();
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
    glDeleteFramebuffers(1, &heightFbo_);
    glDeleteTextures(1, &heightTexture_);
    sceneProgram_.reset();
    depthProgram_.reset();
    initialized_ = false;
}

} // namespace ou::ui
