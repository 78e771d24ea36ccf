#pragma once

// The view camera: a target point, a distance, yaw and pitch; orthographic or perspective.
//
// Conventions (DESIGN.md): z is up, the ground is z = 0. The default view is the top view: orthographic,
// looking straight down (-z), screen right = world +x, screen up = world +y.

#include "model/Picking.h"
#include "model/Scene.h"

#include <QMatrix4x4>
#include <QPointF>
#include <QSize>
#include <QVector3D>

namespace ou::ui {

class Camera {
public:
    enum class Projection { Orthographic, Perspective };

    /// Viewport size in logical (device-independent) pixels; mouse positions use the same units.
    void setViewportSize(QSize size) { size_ = size.isEmpty() ? QSize(1, 1) : size; }
    QSize viewportSize() const { return size_; }

    /// The top view: orthographic, straight down, framing `bounds` (or 60 units round the origin when empty).
    void setTopView(const Bounds& bounds);
    /// A perspective three-quarter view that frames `bounds`.
    void setOrbitView(const Bounds& bounds);
    /// Frame `bounds` keeping the direction of view.
    void fit(const Bounds& bounds);

    /// Rotate about the target by a mouse movement in logical pixels.
    void orbit(QPointF delta);
    /// Move the target so that the scene follows the mouse movement (logical pixels).
    void pan(QPointF delta);
    /// Zoom by a factor (> 1 zooms in) towards the screen point `at`.
    void zoom(double factor, QPointF at);

    QMatrix4x4 viewMatrix() const;
    QMatrix4x4 projectionMatrix() const;
    QMatrix4x4 viewProjection() const { return projectionMatrix() * viewMatrix(); }
    QVector3D eyePosition() const;

    /// The ray through a screen point (logical pixels, origin top left).
    Ray rayAt(QPointF screen) const;
    /// The point where the ray through `screen` meets the plane z = height, if it does.
    std::optional<Vec3> pointOnPlane(QPointF screen, double height = 0.0) const;
    /// The screen point (logical pixels) of a world point.
    QPointF project(const Vec3& world) const;

    Projection projection() const { return projection_; }
    bool isTopView() const { return projection_ == Projection::Orthographic && pitch_ >= 89.999; }
    /// World units per logical pixel at the target (the view's scale).
    double worldPerPixel() const;

private:
    QVector3D forward() const;
    QVector3D up() const;

    QSize size_{1, 1};
    Projection projection_ = Projection::Orthographic;
    QVector3D target_{0, 0, 0};
    /// Half the visible height at the target, in world units.
    double halfHeight_ = 10.0;
    /// Degrees: yaw about +z (0 = screen up is +y), pitch above the ground (90 = straight down).
    double yaw_ = 0.0;
    double pitch_ = 90.0;
    /// Vertical field of view of the perspective projection, degrees.
    double fov_ = 35.0;
};

} // namespace ou::ui
