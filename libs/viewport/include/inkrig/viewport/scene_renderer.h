#pragma once

#include <memory>
#include <string>
#include <vector>

#include <QImage>
#include <QSize>

#include "inkrig/viewport/orbit_camera.h"

namespace inkrig::viewport {

/// How a joint may turn; the overlay colours joints by it.
enum class JointKind { Root, Hinge, Ball };

/// One shape's triangle mesh, model space.
struct MeshData {
    std::vector<float> positions;  ///< #V by 3 vertex positions, model space
    std::vector<float> normals;    ///< #V by 3 unit vertex normals, model space (may be empty)
    std::vector<int> triangles;    ///< #T by 3 vertex indices, counter-clockwise seen from outside
};

/// One shape's skeleton, model space.
struct SkeletonOverlay {
    std::vector<Vec3> jointPositions;
    std::vector<int> parents;              ///< one per joint, −1 for the root
    std::vector<JointKind> kinds;          ///< one per joint
    std::vector<std::vector<Vec3>> bones;  ///< curved bone polylines, each ≥ 2 points
};

/// The 3D viewport's picture: the shapes' meshes in clay, their skeletons drawn on top, seen
/// through an OrbitCamera, rendered offscreen by VTK into a QImage that a plain widget paints.
/// It needs an X display with GLX (a desktop or Xvfb); without one it renders nothing and every
/// other call still works (the studio's non-3D features must run under Qt's offscreen
/// platform). Not thread-safe: use it from one thread. It makes its own OpenGL context current
/// while rendering and releases it afterwards.
class SceneRenderer {
public:
    SceneRenderer();
    ~SceneRenderer();
    SceneRenderer(const SceneRenderer&) = delete;
    SceneRenderer& operator=(const SceneRenderer&) = delete;

    /// Whether an OpenGL context can be had: $DISPLAY names a reachable X server with GLX.
    /// Checked before any VTK render window is created (creating one without a display aborts
    /// the process).
    static bool displayAvailable();
    /// The version of the VTK library the program runs with ("9.1.0"), for About boxes.
    static std::string vtkLibraryVersion();
    /// Whether this renderer has a render window; false when there was no display at
    /// construction. Then render() returns a null image and nothing else fails.
    bool available() const;

    /// Replaces all meshes, one per shape. Meshes are expected closed and wound outwards (as
    /// geometry's Surface is): back faces are not drawn. A mesh with a bad shape (positions not
    /// a multiple of 3, normals neither empty nor as many as positions, an index out of range)
    /// is drawn empty; missing normals are computed (area-weighted).
    void setMeshes(const std::vector<MeshData>& meshes);
    /// Fast path for posing and playback: new #V by 3 positions and normals, model space, for
    /// mesh `index`, the same #V and triangles as given to setMeshes (only the arrays are
    /// copied). `normals` may be null: then they are recomputed from the positions. An index
    /// out of range, or a mesh drawn empty, is ignored.
    void updateMesh(int index, const float* positions, const float* normals);
    int meshCount() const;
    /// Colours mesh `index` by one value a vertex in [0, 1] (a joint's skin weights), as
    /// weight painting does: dark blue at 0 through cyan, green and yellow to red at 1. Empty
    /// (or not one a vertex): the clay again. Kept through updateMesh(); setMeshes() clears it.
    void setMeshWeights(int index, const std::vector<float>& weights);

    /// Replaces the skeletons, one per shape: bones as lines, joints as spheres coloured by
    /// kind (the root bigger), all drawn over the meshes, so they stay visible inside them.
    /// Cheap enough to call on every posing frame; the sphere size is kept while the joint
    /// counts stay the same. Missing kinds count as Root for a joint without parent, else Ball;
    /// a skeleton without bone curves is drawn with straight lines to the parents.
    void setSkeletons(const std::vector<SkeletonOverlay>& skeletons);
    void setSkeletonVisible(bool visible);
    bool skeletonVisible() const;
    /// Draws joint `joint` of skeleton `shape` highlighted (bigger, another colour); −1 for
    /// none. Out-of-range indices highlight nothing.
    void setHighlightedJoint(int shape, int joint);

    /// Copies the camera (eye, target, up, field of view, orthographic with parallel scale
    /// halfHeightAtTarget()) into VTK's. The clipping range comes from the scene's bounds at
    /// render time.
    void setCamera(const OrbitCamera& camera);

    /// The bounding box of all meshes, joints and bones, model space; empty when there is
    /// nothing.
    Eigen::AlignedBox3d sceneBounds() const;

    /// Renders at `size` device pixels and returns the picture, Format_RGB32, top row first,
    /// so that it matches OrbitCamera::project() for that size. A null image when the
    /// renderer is not available or the size is empty.
    QImage render(QSize size);

    /// The joint sphere radius, model units: 1.2% of the scene's bounding-box diagonal when the
    /// meshes or the joint counts last changed (the root's is 1.5 times that, a highlighted
    /// joint's 1.35 times more).
    double jointRadius() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

}  // namespace inkrig::viewport
