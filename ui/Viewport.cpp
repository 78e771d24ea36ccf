#include "Viewport.h"

#include "physics/Tighten.h"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

namespace ou::ui {

Viewport::Viewport(Document* document, QWidget* parent)
    : QOpenGLWidget(parent), document_(document), drawn_(&document->scene().objects) {
    QSurfaceFormat format = requestedFormat();
    format.setSamples(viewSamples());
    setFormat(format);
    setMouseTracking(true);
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(320, 240);
    connect(document_, &Document::structureChanged, this, &Viewport::sceneChanged);
    connect(document_, &Document::objectChanged, this, &Viewport::sceneChanged);
    connect(this, &QOpenGLWidget::frameSwapped, this, [this] {
        if (interimPainted_) {
            interimPainted_ = false;
            Q_EMIT interimDrawn();
        }
    });
}

Viewport::~Viewport() {
    cleanup();
}

QSurfaceFormat Viewport::requestedFormat() {
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setSamples(4);
    return format;
}

QSurfaceFormat Viewport::windowFormat() {
    QSurfaceFormat format = requestedFormat();
    format.setSamples(0);
    return format;
}

int Viewport::viewSamples() {
    static const int samples = [] {
        bool set = false;
        const int forced = qEnvironmentVariableIntValue("OVERUNDER_SAMPLES", &set);
        if (set) {
            return std::clamp(forced, 0, 16);
        }
        // Ask the renderer's name from a throwaway context.
        QOffscreenSurface surface;
        surface.setFormat(requestedFormat());
        surface.create();
        QOpenGLContext context;
        context.setFormat(requestedFormat());
        if (!context.create() || !context.makeCurrent(&surface)) {
            return 4;
        }
        const auto* name = reinterpret_cast<const char*>(context.functions()->glGetString(GL_RENDERER));
        const QString renderer = QString::fromLatin1(name != nullptr ? name : "");
        context.doneCurrent();
        return isSoftwareRenderer(renderer) ? 0 : 4;
    }();
    return samples;
}

bool Viewport::isSoftwareRenderer(const QString& name) {
    const QString n = name.toLower();
    return n.contains("llvmpipe") || n.contains("softpipe") || n.contains("swiftshader") ||
           n.contains("software");
}

void Viewport::cleanup() {
    if (context() == nullptr) {
        return;
    }
    makeCurrent();
    renderer_.release();
    doneCurrent();
}

void Viewport::setTool(Tool* tool) {
    if (tool_ == tool) {
        return;
    }
    if (tool_ != nullptr) {
        tool_->cancel();
        disconnect(tool_, nullptr, this, nullptr);
    }
    tool_ = tool;
    if (tool_ != nullptr) {
        connect(tool_, &Tool::previewChanged, this, [this] {
            previewDirty_ = true;
            update();
        });
    }
    previewDirty_ = true;
    update();
}

bool Viewport::replaceOverlay(std::optional<Scene>& overlay,
                              const std::optional<std::vector<SceneObject>>& objects) {
    if (objects) {
        Scene shown;
        shown.objects = *objects;
        overlay = std::move(shown);
        return true;
    }
    if (!overlay) {
        return false;
    }
    overlay.reset();
    drawn_ = &document_->scene().objects; // what was drawn is gone; the next frame draws the scene
    return true;
}

void Viewport::setStepPreview(const std::optional<std::vector<SceneObject>>& objects) {
    if (!replaceOverlay(stepPreview_, objects)) {
        return;
    }
    sceneDirty_ = true;
    update();
}

const Scene& Viewport::shownScene() const {
    return stepPreview_ ? *stepPreview_ : transient_ ? *transient_ : document_->scene();
}

void Viewport::setInterim(const std::optional<std::vector<SceneObject>>& objects) {
    if (!replaceOverlay(transient_, objects)) {
        return;
    }
    sceneDirty_ = true;
    update();
}

void Viewport::viewTop() {
    camera_.setTopView(physics::viewBounds(shownScene()));
    fitPending_ = document_->scene().objects.empty();
    update();
}

void Viewport::viewOrbit() {
    camera_.setOrbitView(physics::viewBounds(shownScene()));
    update();
}

void Viewport::viewFit() {
    camera_.fit(physics::viewBounds(shownScene()));
    update();
}

void Viewport::setLayerMap(const QImage& image, const QRectF& area) {
    layerMap_ = image;
    layerMapArea_ = area;
    layerMapDirty_ = true;
    update();
}

void Viewport::sceneChanged() {
    // The scene itself from now on: what was shown in its place belonged to the scene before.
    transient_.reset();
    if (!stepPreview_) {
        drawn_ = &document_->scene().objects;
    }
    sceneDirty_ = true;
    if (hover_.object >= int(document_->scene().objects.size())) {
        hover_ = Hover{};
    }
    update();
}

void Viewport::initializeGL() {
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &Viewport::cleanup, Qt::UniqueConnection);
    glError_ = renderer_.initialize();
    if (!glError_.isEmpty()) {
        qWarning("Overunder view: %s", qPrintable(glError_));
    }
    sceneDirty_ = true;
    previewDirty_ = true;
    layerMapDirty_ = true;
}

void Viewport::resizeGL(int w, int h) {
    // Qt reports the logical size here; the framebuffer has devicePixelRatio times as many pixels.
    camera_.setViewportSize(QSize(w, h));
    if (fitPending_) {
        camera_.setTopView(physics::viewBounds(document_->scene()));
    }
}

void Viewport::paintGL() {
    if (fitPending_ && !document_->scene().objects.empty()) {
        camera_.setTopView(physics::viewBounds(document_->scene()));
        fitPending_ = false;
    }
    if (sceneDirty_) {
        renderer_.setScene(shownScene());
        drawn_ = &shownScene().objects;
        sceneDirty_ = false;
        interimPainted_ = transient_ && !stepPreview_;
    }
    if (previewDirty_) {
        const std::optional<Rope> preview = tool_ != nullptr ? tool_->preview() : std::nullopt;
        renderer_.setPreview(
            preview, QColor(QString::fromStdString(Scene::paletteColor(document_->scene().objects.size())))
                         .lighter(125));
        previewDirty_ = false;
    }
    if (layerMapDirty_) {
        renderer_.setLayerMap(layerMap_, layerMapArea_);
        layerMapDirty_ = false;
    }
    renderer_.setHover(hover_);
    const qreal dpr = devicePixelRatioF();
    renderer_.render(camera_, defaultFramebufferObject(),
                     QSize(int(std::lround(width() * dpr)), int(std::lround(height() * dpr))));
}

ViewInput Viewport::inputAt(QPointF position, Qt::KeyboardModifiers modifiers) const {
    return ViewInput{position, camera_.rayAt(position), camera_.pointOnPlane(position, 0.0), modifiers};
}

void Viewport::updateHover(QPointF position) {
    const Ray ray = camera_.rayAt(position);
    const std::optional<PickHit> hit = pick(document_->scene(), ray);
    Hover hover;
    if (hit) {
        hover.object = hit->object;
        hover.param = hit->param;
    }
    if (hover.object != hover_.object || std::abs(hover.param - hover_.param) > 1e-3) {
        hover_ = hover;
        update();
    }
    // The layers of the planar map's region where the ray meets the ground, as `overunder-cli layers`
    // counts them.
    int layers = 0;
    if (layerIndex_ != nullptr && ray.direction.z() < 0) {
        const Vec3 ground = ray.at(-ray.origin.z() / ray.direction.z());
        layers = layerIndex_->layersAt(ground.x(), ground.y());
    }
    Q_EMIT hoverChanged(layers, hover.object);
}

void Viewport::setLayerIndex(LayerIndex* index) {
    layerIndex_ = index;
    if (index != nullptr) {
        connect(index, &LayerIndex::ready, this, [this] {
            if (underMouse()) {
                updateHover(lastPosition_);
            }
        });
    }
}

void Viewport::mousePressEvent(QMouseEvent* event) {
    lastPosition_ = event->position();
    if (event->button() == Qt::RightButton || event->button() == Qt::MiddleButton) {
        navigating_ = event->button();
        return;
    }
    if (event->button() == Qt::LeftButton && tool_ != nullptr) {
        // No frame of its own: what the tool changes (the scene, its preview) asks for one.
        tool_->press(inputAt(event->position(), event->modifiers()));
    }
}

void Viewport::mouseMoveEvent(QMouseEvent* event) {
    const QPointF delta = event->position() - lastPosition_;
    lastPosition_ = event->position();
    if (navigating_ == Qt::RightButton) {
        camera_.orbit(delta);
        update();
        return;
    }
    if (navigating_ == Qt::MiddleButton) {
        camera_.pan(delta);
        update();
        return;
    }
    if ((event->buttons() & Qt::LeftButton) && tool_ != nullptr) {
        tool_->move(inputAt(event->position(), event->modifiers()));
    }
    updateHover(event->position());
}

void Viewport::mouseReleaseEvent(QMouseEvent* event) {
    if (event->button() == navigating_) {
        navigating_ = Qt::NoButton;
        return;
    }
    if (event->button() == Qt::LeftButton && tool_ != nullptr) {
        tool_->release(inputAt(event->position(), event->modifiers()));
    }
}

void Viewport::wheelEvent(QWheelEvent* event) {
    const double steps = event->angleDelta().y() / 120.0;
    camera_.zoom(std::pow(1.15, steps), event->position());
    update();
}

void Viewport::keyPressEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_Escape && tool_ != nullptr && tool_->cancel()) {
        update();
        return;
    }
    if (event->key() == Qt::Key_Shift) {
        Q_EMIT underChanged(true);
    }
    QOpenGLWidget::keyPressEvent(event);
}

void Viewport::keyReleaseEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_Shift) {
        Q_EMIT underChanged(false);
    }
    QOpenGLWidget::keyReleaseEvent(event);
}

void Viewport::leaveEvent(QEvent* event) {
    if (hover_.object >= 0) {
        hover_ = Hover{};
        update();
    }
    Q_EMIT hoverChanged(0, -1);
    QOpenGLWidget::leaveEvent(event);
}

} // namespace ou::ui
