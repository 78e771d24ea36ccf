#include "Camera.h"

#include <QVector4D>
#include <algorithm>
#include <cmath>
#include <numbers>

namespace ou::ui {

namespace {

constexpr double degrees = std::numbers::pi / 180.0;

QVector3D toQt(const Vec3& v) {
    return {float(v.x()), float(v.y()), float(v.z())};
}

} // namespace

QVector3D Camera::forward() const {
    const double yaw = yaw_ * degrees, pitch = pitch_ * degrees;
    const QVector3D h(float(-std::sin(yaw)), float(std::cos(yaw)), 0.0f);
    return h * float(std::cos(pitch)) + QVector3D(0, 0, -1) * float(std::sin(pitch));
}

QVector3D Camera::up() const {
    const double yaw = yaw_ * degrees, pitch = pitch_ * degrees;
    const QVector3D h(float(-std::sin(yaw)), float(std::cos(yaw)), 0.0f);
    return h * float(std::sin(pitch)) + QVector3D(0, 0, 1) * float(std::cos(pitch));
}

double Camera::worldPerPixel() const {
    return 2.0 * halfHeight_ / double(size_.height());
}

QVector3D Camera::eyePosition() const {
    const double distance = halfHeight_ / std::tan(0.5 * fov_ * degrees);
    // The orthographic eye stands farther back so that nothing in front of the target is clipped.
    const double back = projection_ == Projection::Orthographic ? 4.0 * distance : distance;
    return target_ - forward() * float(back);
}

QMatrix4x4 Camera::viewMatrix() const {
    QMatrix4x4 view;
    view.lookAt(eyePosition(), target_, up());
    return view;
}

QMatrix4x4 Camera::projectionMatrix() const {
    const double aspect = double(size_.width()) / double(size_.height());
    const double distance = halfHeight_ / std::tan(0.5 * fov_ * degrees);
    QMatrix4x4 projection;
    if (projection_ == Projection::Orthographic) {
        const float h = float(halfHeight_), w = float(halfHeight_ * aspect);
        projection.ortho(-w, w, -h, h, float(0.5 * distance), float(12.0 * distance));
    } else {
        projection.perspective(float(fov_), float(aspect), float(0.02 * distance), float(50.0 * distance));
    }
    return projection;
}

void Camera::setTopView(const Bounds& bounds) {
    projection_ = Projection::Orthographic;
    yaw_ = 0.0;
    pitch_ = 90.0;
    fit(bounds);
}

void Camera::setOrbitView(const Bounds& bounds) {
    projection_ = Projection::Perspective;
    yaw_ = 20.0;
    pitch_ = 50.0;
    fit(bounds);
}

void Camera::fit(const Bounds& bounds) {
    Bounds b = bounds;
    if (b.empty()) {
        // An empty scene: a view 60 units across, 60 diameters of a rope of the default radius (0.5), the
        // room a knot of the tying library takes, so that a first stroke across it lays a rope, not a stub.
        b.add(Vec3(-30, -30, 0));
        b.add(Vec3(30, 30, 0));
    }
    const Vec3 centre = 0.5 * (b.min + b.max);
    target_ = toQt(centre);
    const double aspect = double(size_.width()) / double(size_.height());
    const Vec3 extent = b.max - b.min;
    if (isTopView()) {
        halfHeight_ = 0.5 * std::max(extent.y(), extent.x() / aspect);
    } else {
        halfHeight_ = 0.35 * extent.norm() / std::min(1.0, aspect);
    }
    halfHeight_ = std::max(halfHeight_ * 1.08, 1e-3);
}

void Camera::orbit(QPointF delta) {
    yaw_ = std::fmod(yaw_ - 0.4 * delta.x(), 360.0);
    pitch_ = std::clamp(pitch_ + 0.4 * delta.y(), 5.0, 90.0);
}

void Camera::pan(QPointF delta) {
    const QVector3D right = QVector3D::crossProduct(forward(), up());
    const float wpp = float(worldPerPixel());
    target_ -= right * float(delta.x()) * wpp - up() * float(delta.y()) * wpp;
}

void Camera::zoom(double factor, QPointF at) {
    if (!(factor > 0.0)) {
        return;
    }
    const QVector3D right = QVector3D::crossProduct(forward(), up());
    const double wpp = worldPerPixel();
    const QPointF offset = at - QPointF(0.5 * size_.width(), 0.5 * size_.height());
    const float shift = float(wpp * (1.0 - 1.0 / factor));
    target_ += right * float(offset.x()) * shift - up() * float(offset.y()) * shift;
    halfHeight_ = std::clamp(halfHeight_ / factor, 1e-3, 1e6);
}

Ray Camera::rayAt(QPointF screen) const {
    const float x = float(2.0 * screen.x() / size_.width() - 1.0);
    const float y = float(1.0 - 2.0 * screen.y() / size_.height());
    const QMatrix4x4 inverse = viewProjection().inverted();
    const QVector4D nearPoint = inverse * QVector4D(x, y, -1.0f, 1.0f);
    const QVector4D farPoint = inverse * QVector4D(x, y, 1.0f, 1.0f);
    const Vec3 a = Vec3(nearPoint.x(), nearPoint.y(), nearPoint.z()) / nearPoint.w();
    const Vec3 b = Vec3(farPoint.x(), farPoint.y(), farPoint.z()) / farPoint.w();
    return Ray{a, (b - a).normalized()};
}

std::optional<Vec3> Camera::pointOnPlane(QPointF screen, double height) const {
    const Ray ray = rayAt(screen);
    if (std::abs(ray.direction.z()) < 1e-9) {
        return std::nullopt;
    }
    const double t = (height - ray.origin.z()) / ray.direction.z();
    if (t < 0.0) {
        return std::nullopt;
    }
    return ray.at(t);
}

QPointF Camera::project(const Vec3& world) const {
    const QVector4D clip =
        viewProjection() * QVector4D(float(world.x()), float(world.y()), float(world.z()), 1);
    const double x = clip.x() / clip.w(), y = clip.y() / clip.w();
    return {(x + 1.0) * 0.5 * size_.width(), (1.0 - y) * 0.5 * size_.height()};
}

} // namespace ou::ui
