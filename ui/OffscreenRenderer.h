#pragma once

// Rendering without a window: an OpenGL 3.3 core context on a QOffscreenSurface drawing into a
// framebuffer object. For tests, benchmarks and exports; needs a display connection (Xvfb) like the app.

#include "Camera.h"
#include "SceneRenderer.h"

#include <QImage>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <memory>

class QOpenGLFramebufferObject;

namespace ou::ui {

class OffscreenRenderer {
public:
    /// `size` in pixels; `samples` > 0 renders multisampled and resolves.
    explicit OffscreenRenderer(QSize size, int samples = 0);
    ~OffscreenRenderer();
    OffscreenRenderer(const OffscreenRenderer&) = delete;
    OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

    /// Empty when the context and the renderer started, otherwise why not.
    QString error() const { return error_; }

    void setScene(const Scene& scene);
    SceneRenderer& renderer() { return renderer_; }
    /// A top view camera framing the scene, sized like the target.
    Camera& camera() { return camera_; }

    /// Draw one frame and wait for it to finish (glFinish), without reading it back.
    void renderFrame();
    /// Draw one frame and read it back.
    QImage grab();

private:
    QSize size_;
    QOffscreenSurface surface_;
    QOpenGLContext context_;
    std::unique_ptr<QOpenGLFramebufferObject> fbo_;
    std::unique_ptr<QOpenGLFramebufferObject> resolved_;
    SceneRenderer renderer_;
    Camera camera_;
    QString error_;
};

} // namespace ou::ui
