#pragma once

#include <optional>

#include <Eigen/Geometry>

namespace inkrig::viewport {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

/// The fixed views of the View menu (Blender's numpad 1, 3, 7).
enum class ViewPreset {
    Front,  ///< looking along −z at the sketch plane, y up: the drawing as drawn
    Side,   ///< from +x (the right), y up
    Top,    ///< from +y, looking down, −z up (the front of the model at the bottom)
};

/// A ray in model space.
struct Ray {
    Vec3 origin;
    Vec3 direction;  ///< unit
};

/// The viewport's camera: it orbits a target point at a distance, Blender's way (turntable:
/// yaw about the model's y axis, pitch about the view's right axis). Pure maths, no VTK: the
/// studio maps pointer positions to the sketch plane and picks joints with it, display or not,
/// and the renderer copies it into VTK's camera.
///
/// Pixels are measured from the viewport's top-left corner, y down, in device-independent
/// pixels.
class OrbitCamera {
public:
    Vec3 target = Vec3::Zero();
    double distance = 600.0;                  ///< from the target to the eye
    double yaw = 0.0;                         ///< radians about +y; 0 looks along −z
    double pitch = 0.0;                       ///< radians, in [−π/2, π/2]; positive looks down
    double fieldOfView = 0.5235987755982988;  ///< vertical, radians (30°)
    bool orthographic = false;

    Vec3 eye() const;
    Vec3 forward() const;  ///< unit, from the eye to the target
    Vec3 right() const;    ///< unit, screen right
    Vec3 up() const;       ///< unit, screen up

    /// The near and far clipping distances for a scene within `radius` of the target.
    std::pair<double, double> clippingRange(double radius) const;
    Eigen::Matrix4d viewMatrix() const;
    /// OpenGL-style projection for a viewport of this aspect (width / height).
    Eigen::Matrix4d projectionMatrix(double aspect, double sceneRadius) const;
    /// Half the height of the view at the target's depth, in model units (the parallel scale).
    double halfHeightAtTarget() const;

    /// Where a model point appears in a viewport of `size` (pixels), or nothing when it is
    /// behind the eye.
    std::optional<Vec2> project(const Vec3& point, const Vec2& size) const;
    /// The ray through pixel `pixel` of a viewport of `size`.
    Ray ray(const Vec2& pixel, const Vec2& size) const;
    /// Where that ray meets the sketch plane z = 0, or nothing when it runs along it.
    std::optional<Vec2> toSketchPlane(const Vec2& pixel, const Vec2& size) const;
    /// Model units per pixel at the target's depth.
    double unitsPerPixel(const Vec2& size) const;

    /// Middle-drag: turn by a pointer move of (dx, dy) pixels (0.5° a pixel).
    void orbit(double dx, double dy);
    /// Shift + middle-drag: move the target so that the point under the pointer follows it.
    void pan(double dx, double dy, const Vec2& size);
    /// Wheel: `steps` > 0 moves closer (each step 1/1.2 of the distance).
    void zoom(double steps);
    /// Looks at a box from the current direction so that it fills the view with a margin.
    void frame(const Eigen::AlignedBox3d& box, const Vec2& size);
    void setPreset(ViewPreset preset);
};

}  // namespace inkrig::viewport
