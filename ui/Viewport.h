#pragma once

// The 3D view: a QOpenGLWidget (OpenGL 3.3 core) that draws the document's scene and hands left-button
// input to the current tool. Right drag orbits, middle drag pans, the wheel zooms.

#include "Camera.h"
#include "Document.h"
#include "LayerMap.h"
#include "SceneRenderer.h"
#include "Tools.h"

#include <QOpenGLWidget>

namespace ou::ui {

class Viewport : public QOpenGLWidget {
    Q_OBJECT
public:
    explicit Viewport(Document* document, QWidget* parent = nullptr);
    ~Viewport() override;

    /// The surface format the view asks for: OpenGL 3.3 core, depth, 4× multisampling.
    static QSurfaceFormat requestedFormat();
    /// The default surface format for the application (QSurfaceFormat::setDefaultFormat, before the
    /// QApplication): the view's, without multisampling. The window that holds the view is composed with it
    /// (its widgets and the view's picture, blitted), which needs no samples; with the view's 4× on llvmpipe
    /// every frame of a 1400×900 window cost 72–92 ms instead of 48 (BM_AppFrame, issue 32). The view asks
    /// for its own samples.
    static QSurfaceFormat windowFormat();
    /// The multisampling the view uses: 4, but none on a software renderer (llvmpipe and the like fill
    /// every sample: frames two to five times slower). OVERUNDER_SAMPLES=N overrides. Needs a
    /// QGuiApplication; probed once.
    static int viewSamples();
    /// Whether an OpenGL renderer name (GL_RENDERER) is a software rasterizer.
    static bool isSoftwareRenderer(const QString& name);

    void setTool(Tool* tool);
    Tool* tool() const { return tool_; }

    Camera& camera() { return camera_; }
    /// View > Show layers: draw this picture over the ground area (a null image hides it).
    void setLayerMap(const QImage& image, const QRectF& area);
    /// Where the hover's layer count comes from (not owned); none: 0.
    void setLayerIndex(LayerIndex* index);
    void viewTop();
    void viewOrbit();
    void viewFit();

    /// Show these objects instead of the scene's (a tying step, or a frame of its replay); nullopt shows the
    /// scene again. Picking and tools still work on the scene.
    void setStepPreview(const std::optional<std::vector<SceneObject>>& objects);
    bool isPreviewingStep() const { return stepPreview_.has_value(); }
    /// An operation's result shown before it is done (a swap's layers at their new depths while the settle
    /// runs): drawn in place of the scene's objects until the scene changes; nullopt shows the scene again.
    void setInterim(const std::optional<std::vector<SceneObject>>& objects);
    /// What the view shows: the step previewed, or the scene. View ▸ Top, Orbit and Fit frame it.
    const Scene& shownScene() const;

    /// The objects the last frame drew (the step previewed, what stands in for the scene, or the scene);
    /// read it as the frame is swapped (QOpenGLWidget::frameSwapped). Once what it drew is gone, the scene's
    /// (which the next frame draws).
    const std::vector<SceneObject>& drawnObjects() const { return *drawn_; }

    /// Empty when OpenGL started, otherwise why it did not.
    QString glError() const { return glError_; }

Q_SIGNALS:
    /// The cursor moved over the view: how many layers lie under it, and what object is there (-1: none).
    void hoverChanged(int layers, int object);
    /// Shift went down or up (the drag mode follows it).
    void underChanged(bool under);
    /// A frame showing the interim objects (setInterim) is on the screen.
    void interimDrawn();

protected:
    void initializeGL() override;
    void paintGL() override;
    void resizeGL(int w, int h) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;
    void leaveEvent(QEvent* event) override;

public:
    /// The input at the last place the mouse was over the view (for keyboard commands about what it points
    /// at).
    ViewInput inputAtCursor() const { return inputAt(lastPosition_, Qt::NoModifier); }

private:
    /// Put `objects` in `overlay` (the step preview or the interim) as a scene of their own, or clear it;
    /// false when there was nothing to clear.
    bool replaceOverlay(std::optional<Scene>& overlay,
                        const std::optional<std::vector<SceneObject>>& objects);
    ViewInput inputAt(QPointF position, Qt::KeyboardModifiers modifiers) const;
    void updateHover(QPointF position);
    void sceneChanged();
    void cleanup();

    Document* document_;
    Tool* tool_ = nullptr;
    Camera camera_;
    SceneRenderer renderer_;
    std::optional<Scene> stepPreview_;
    /// What the view draws in place of the scene between an operation's click and its result (setInterim).
    std::optional<Scene> transient_;
    bool interimPainted_ = false; ///< the last frame drew the interim objects
    bool sceneDirty_ = true;
    bool previewDirty_ = true;
    bool fitPending_ = true;
    QString glError_;
    Qt::MouseButton navigating_ = Qt::NoButton;
    QPointF lastPosition_;
    Hover hover_;
    QImage layerMap_;
    QRectF layerMapArea_;
    LayerIndex* layerIndex_ = nullptr;
    bool layerMapDirty_ = false;
    const std::vector<SceneObject>* drawn_ = nullptr;
};

} // namespace ou::ui
