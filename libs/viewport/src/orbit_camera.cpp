#include "inkrig/viewport/orbit_camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace inkrig::viewport {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRadiansPerPixel = 0.5 * kPi / 180.0;
constexpr double kZoomStep = 1.2;

}  // namespace

Vec3 OrbitCamera::eye() const {
    return target - distance * forward();
}

Vec3 OrbitCamera::forward() const {
    // The eye sits at yaw 0, pitch 0 on +z; positive pitch raises it, so it looks down.
    const Vec3 toEye(std::sin(yaw) * std::cos(pitch), std::sin(pitch),
                     std::cos(yaw) * std::cos(pitch));
    return -toEye;
}

Vec3 OrbitCamera::right() const {
    return Vec3(std::cos(yaw), 0.0, -std::sin(yaw));
}

Vec3 OrbitCamera::up() const {
    return right().cross(forward());
}

std::pair<double, double> OrbitCamera::clippingRange(double radius) const {
    const double r = std::max(radius, 1e-9);
    const double far = distance + 2.0 * r;
    const double near = std::max(distance - 2.0 * r, far * 1e-4);
    return {near, far};
}

Eigen::Matrix4d OrbitCamera::viewMatrix() const {
    const Vec3 f = forward(), r = right(), u = up(), e = eye();
    Eigen::Matrix4d view = Eigen::Matrix4d::Identity();
    view.block<1, 3>(0, 0) = r.transpose();
    view.block<1, 3>(1, 0) = u.transpose();
    view.block<1, 3>(2, 0) = -f.transpose();
    view(0, 3) = -r.dot(e);
    view(1, 3) = -u.dot(e);
    view(2, 3) = f.dot(e);
    return view;
}

double OrbitCamera::halfHeightAtTarget() const {
    return distance * std::tan(0.5 * fieldOfView);
}

Eigen::Matrix4d OrbitCamera::projectionMatrix(double aspect, double sceneRadius) const {
    const auto [near, far] = clippingRange(sceneRadius);
    Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
    if (orthographic) {
        const double top = halfHeightAtTarget(), rightEdge = top * aspect;
        p(0, 0) = 1.0 / rightEdge;
        p(1, 1) = 1.0 / top;
        p(2, 2) = -2.0 / (far - near);
        p(2, 3) = -(far + near) / (far - near);
        p(3, 3) = 1.0;
    } else {
        const double f = 1.0 / std::tan(0.5 * fieldOfView);
        p(0, 0) = f / aspect;
        p(1, 1) = f;
        p(2, 2) = -(far + near) / (far - near);
        p(2, 3) = -2.0 * far * near / (far - near);
        p(3, 2) = -1.0;
    }
    return p;
}

std::optional<Vec2> OrbitCamera::project(const Vec3& point, const Vec2& size) const {
    const Vec3 d = point - eye();
    const double depth = d.dot(forward());
    if (!orthographic && depth <= 1e-12)
        return std::nullopt;
    // Half the view's height at the point's depth, in model units.
    const double half = orthographic ? halfHeightAtTarget() : depth * std::tan(0.5 * fieldOfView);
    const double pixelsPerUnit = 0.5 * size.y() / half;
    return Vec2(0.5 * size.x() + d.dot(right()) * pixelsPerUnit,
                0.5 * size.y() - d.dot(up()) * pixelsPerUnit);
}

Ray OrbitCamera::ray(const Vec2& pixel, const Vec2& size) const {
    const double unitsPerPx = unitsPerPixel(size);
    const Vec3 offset = (pixel.x() - 0.5 * size.x()) * unitsPerPx * right() -
                        (pixel.y() - 0.5 * size.y()) * unitsPerPx * up();
    if (orthographic)
        return {eye() + offset, forward()};
    return {eye(), (target + offset - eye()).normalized()};
}

std::optional<Vec2> OrbitCamera::toSketchPlane(const Vec2& pixel, const Vec2& size) const {
    const Ray r = ray(pixel, size);
    if (std::abs(r.direction.z()) < 1e-9)
        return std::nullopt;
    const double t = -r.origin.z() / r.direction.z();
    if (!orthographic && t < 0.0)
        return std::nullopt;
    const Vec3 hit = r.origin + t * r.direction;
    return Vec2(hit.x(), hit.y());
}

double OrbitCamera::unitsPerPixel(const Vec2& size) const {
    return 2.0 * halfHeightAtTarget() / std::max(size.y(), 1.0);
}

void OrbitCamera::orbit(double dx, double dy) {
    yaw = std::remainder(yaw - dx * kRadiansPerPixel, 2.0 * kPi);
    pitch = std::clamp(pitch + dy * kRadiansPerPixel, -0.5 * kPi, 0.5 * kPi);
}

void OrbitCamera::pan(double dx, double dy, const Vec2& size) {
    const double unitsPerPx = unitsPerPixel(size);
    target += (-dx * right() + dy * up()) * unitsPerPx;
}

void OrbitCamera::zoom(double steps) {
    distance = std::clamp(distance * std::pow(kZoomStep, -steps), 1e-6, 1e9);
}

void OrbitCamera::frame(const Eigen::AlignedBox3d& box, const Vec2& size) {
    if (box.isEmpty())
        return;
    target = box.center();
    const double radius = std::max(0.5 * box.diagonal().norm(), 1e-6);
    const double aspect = size.y() > 0 ? size.x() / size.y() : 1.0;
    const double halfAngle = 0.5 * fieldOfView * std::min(aspect, 1.0);
    distance = 1.1 * radius / std::sin(halfAngle);
}

void OrbitCamera::setPreset(ViewPreset preset) {
    switch (preset) {
        case ViewPreset::Front:
            yaw = 0.0;
            pitch = 0.0;
            break;
        case ViewPreset::Side:
            yaw = 0.5 * kPi;
            pitch = 0.0;
            break;
        case ViewPreset::Top:
            yaw = 0.0;
            pitch = 0.5 * kPi;
            break;
    }
}

}  // namespace inkrig::viewport
