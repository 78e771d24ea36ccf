#pragma once

// Draws a scene with OpenGL 3.3 core: ropes as shaded tubes, cloths as slabs, a ground plane with soft
// contact shadows from a top-down height map, and a hover highlight. Works with whatever context is
// current (the view's QOpenGLWidget, or an offscreen surface in tests and benchmarks).

#include "Camera.h"
#include "SceneMesh.h"
#include "model/Scene.h"

#include <QColor>
#include <QImage>
#include <QOpenGLFunctions_3_3_Core>
#include <QRectF>
#include <QSize>
#include <QString>
#include <memory>
#include <optional>
#include <vector>

class QOpenGLShaderProgram;

namespace ou::ui {

/// What the view highlights under the cursor.
struct Hover {
    int object = -1;
    /// Along a rope, in spheres (fractional); < 0 highlights the whole object.
    double param = -1.0;
};

class SceneRenderer : protected QOpenGLFunctions_3_3_Core {
public:
    SceneRenderer();
    ~SceneRenderer();
    SceneRenderer(const SceneRenderer&) = delete;
    SceneRenderer& operator=(const SceneRenderer&) = delete;

    /// Compile shaders and create buffers in the current context. Returns an empty string or the error.
    QString initialize();
    bool isInitialized() const { return initialized_; }

    /// Rebuild the meshes of the scene (call when the geometry, colours or visibility change).
    void setScene(const Scene& scene);
    /// A rope drawn on top of the scene while it is being sketched (nullopt: none).
    void setPreview(const std::optional<Rope>& rope, QColor color);
    void setHover(const Hover& hover) { hover_ = hover; }
    /// View > Show layers: a picture over the ground area, drawn over everything (empty image: none).
    void setLayerMap(const QImage& image, const QRectF& area);

    /// Draw into the framebuffer object `fbo` (0 = the default) of `pixelSize` device pixels.
    void render(const Camera& camera, unsigned fbo, QSize pixelSize);

    /// Free the GL objects; the context must be current.
    void release();

    static QColor groundColor() { return QColor(226, 222, 212); }
    static QColor pinColor() { return QColor(40, 40, 46); }
    static QColor backgroundColor() { return QColor(190, 196, 204); }

private:
    struct GpuMesh {
        unsigned vao = 0, vbo = 0, ibo = 0;
        /// One contact-shadow value per vertex (attribute 3).
        unsigned occlusionVbo = 0;
        int indexCount = 0;
        QColor color;
        bool visible = true;
        bool isRope = false;
        int period = 0;
    };
    void upload(GpuMesh& gpu, const TriangleMesh& mesh);
    void destroy(GpuMesh& gpu);
    void renderHeightMap();
    /// Read the height map back and bake the contact shadows: per vertex for objects, a texture for the
    /// ground.
    void bakeShadows();
    /// Contact shadow at a world point, 0 (nothing close above) to 1, from the read-back height map.
    float occlusionAt(const Vec3& p) const;
    float heightAbove(double u, double v) const;
    void drawMeshes(QOpenGLShaderProgram& program, bool withColor);

    bool initialized_ = false;
    std::unique_ptr<QOpenGLShaderProgram> sceneProgram_;
    std::unique_ptr<QOpenGLShaderProgram> depthProgram_;
    std::unique_ptr<QOpenGLShaderProgram> overlayProgram_;
    GpuMesh layerMapQuad_;
    unsigned layerMapTexture_ = 0;
    QRectF layerMapArea_;
    bool layerMapVisible_ = false;
    std::vector<GpuMesh> meshes_;
    std::vector<TriangleMesh> cpuMeshes_;
    GpuMesh preview_;
    /// Markers on the pinned points of visible objects.
    GpuMesh pins_;
    /// The borders and folds of each visible cloth, as lines in a colour that stands out from the cloth's.
    std::vector<GpuMesh> outlines_;
    GpuMesh ground_;
    /// The parts of the ground its shadow texture darkens (built when the shadows are baked).
    GpuMesh shadowedGround_;
    Vec3 groundCentre_ = Vec3::Zero();
    double groundHalf_ = 0.0;
    Bounds bounds_;
    double shadowSoftness_ = 0.5;
    Hover hover_;

    // The height map: a depth texture seen from straight above.
    unsigned heightFbo_ = 0, heightTexture_ = 0;
    int heightMapSize_ = 512;
    bool heightMapDirty_ = true;
    QMatrix4x4 heightMapMatrix_;
    std::vector<float> heights_;
    /// Summed-area table of the height-map texels with something above (bakeShadows).
    std::vector<int> coverage_;
    unsigned groundShadowTexture_ = 0;
    int groundShadowSize_ = 160;
    float shadowTop_ = 1.0f, shadowRange_ = 2.0f;
};

} // namespace ou::ui
