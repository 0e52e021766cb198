#include "inkrig/viewport/scene_renderer.h"

#include "mesh_arrays.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <numbers>
#include <thread>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3DMapper.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkShaderProperty.h>
#include <vtkSmartPointer.h>
#include <vtkSphereSource.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVersion.h>

// Last: Xlib defines macros (None, Status, Success, …) that other headers use as names.
#include <X11/Xlib.h>

namespace inkrig::viewport {
namespace {

using detail::computeNormals;
using detail::meshIsValid;

using Rgb = std::array<double, 3>;

// The background, a vertical gradient, composited in render() (see there).
constexpr Rgb kBackgroundTop{0.64, 0.68, 0.75};
constexpr Rgb kBackgroundBottom{0.33, 0.36, 0.41};
constexpr Rgb kClay{0.86, 0.78, 0.69};
constexpr Rgb kBone{0.16, 0.22, 0.34};
constexpr std::array<std::uint8_t, 3> kRootColour{255, 150, 40};
constexpr std::array<std::uint8_t, 3> kHingeColour{60, 170, 255};
constexpr std::array<std::uint8_t, 3> kBallColour{235, 80, 160};
constexpr std::array<std::uint8_t, 3> kHighlightColour{255, 245, 90};

// The meshes' studio lighting, replacing VTK 9.1's light code in the polydata fragment shader
// template (the names are that template's; it writes gl_FragData[0], which VTK turns into its
// output variable only when the final source still mentions it). VTK's light kit loops over
// five lights per fragment, which llvmpipe pays for at every pixel; this is a key light from
// the upper left, a cool fill from the right, a sky/ground ambient and a faint rim, all fixed
// to the view like Blender's studio lights, at the cost of one headlight. lightColor0 is the
// renderer's headlight (kept so that its uniform stays in use).
constexpr const char* kStudioLight = R"(
  vec3 N = normalVCVSOutput;
  vec3 V = cameraParallel == 1 ? vec3(0.0, 0.0, 1.0) : normalize(-vertexVC.xyz);
  const vec3 keyL = normalize(vec3(-0.45, 0.6, 0.65));
  const vec3 fillL = normalize(vec3(0.6, -0.15, 0.8));
  float keyDiffuse = max(dot(N, keyL), 0.0);
  float fillDiffuse = max(dot(N, fillL), 0.0);
  float sky = 0.5 + 0.5 * N.y;
  float spec = keyDiffuse > 0.0 ? pow(max(dot(N, normalize(keyL + V)), 0.0), specularPower) : 0.0;
  float rim = pow(1.0 - max(dot(N, V), 0.0), 3.0);
  vec3 lit = ambientColor
      + diffuseColor * (0.16 + 0.16 * sky + 0.62 * keyDiffuse * lightColor0
                        + 0.22 * fillDiffuse * vec3(0.92, 0.96, 1.05))
      + 0.12 * rim * vec3(0.85, 0.9, 1.0) + specularColor * spec * lightColor0;
  gl_FragData[0] = vec4(lit, opacity);
)";
// VTK 9.1's polydata fragment shader template discards fragments of zero opacity. A shader
// that may discard loses llvmpipe's early depth test, so every hidden fragment would be shaded
// too; the meshes are opaque. Both replacements apply to the template (replaceFirst), before
// VTK fills in its tags; if a future VTK words these differently they simply do not apply.
constexpr const char* kOpacityDiscard =
    "  if (gl_FragData[0].a <= 0.0)\n    {\n    discard;\n    }";

constexpr double kJointRadiusOfDiagonal = 0.012;
constexpr double kRootScale = 1.5;
constexpr double kHighlightScale = 1.35;
constexpr double kBoneLineWidth = 3.0;

// A connection to $DISPLAY when that X server has GLX, or null. An X server resets when its
// last client leaves (Xvfb does unless -noreset) and refuses connections for a moment while
// it does, so a connection that fails is tried again briefly before the display counts as
// missing.
Display* openDisplay() {
    const char* name = std::getenv("DISPLAY");
    if (!name || !*name)
        return nullptr;
    Display* display = nullptr;
    for (int attempt = 0; attempt < 10 && !display; ++attempt) {
        if (attempt > 0)
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        display = XOpenDisplay(name);
    }
    if (!display)
        return nullptr;
    int opcode = 0, event = 0, error = 0;
    if (!XQueryExtension(display, "GLX", &opcode, &event, &error)) {
        XCloseDisplay(display);
        return nullptr;
    }
    return display;
}

struct MeshSlot {
    vtkSmartPointer<vtkPolyData> polyData;
    vtkSmartPointer<vtkFloatArray> positions;  // the vtkPoints' own storage, #V by 3
    vtkSmartPointer<vtkFloatArray> normals;
    vtkSmartPointer<vtkActor> actor;
    std::vector<int> triangles;  // kept to recompute normals when an update brings none
};

}  // namespace

struct SceneRenderer::Impl {
    bool available = false;
    Display* display = nullptr;  // ours; the window uses it and is gone before it is closed
    vtkSmartPointer<vtkOpenGLRenderWindow> window;
    vtkNew<vtkRenderer> scene;    // layer 0: background and meshes
    vtkNew<vtkRenderer> overlay;  // layer 1: the skeleton, over the meshes' depth
    vtkNew<vtkCamera> vtkCam;
    OrbitCamera camera;

    std::vector<MeshSlot> meshes;

    std::vector<SkeletonOverlay> skeletons;
    bool skeletonVisible = true;
    int highlightShape = -1, highlightJoint = -1;
    double jointRadius = 1.0;

    vtkNew<vtkPolyData> bones;
    vtkNew<vtkActor> boneActor;
    vtkNew<vtkPolyData> joints;
    vtkNew<vtkUnsignedCharArray> jointColours;
    vtkNew<vtkFloatArray> jointScales;
    vtkNew<vtkActor> jointActor;

    vtkNew<vtkUnsignedCharArray> pixels;  // reused RGBA read-back buffer, bottom row first
    std::vector<QRgb> backgroundRows;     // the gradient, one colour per image row, top first
    std::array<QImage, 2> frames;         // reused when the caller has let go of them

    Impl();
    ~Impl();
    void createWindow();
    void rebuildOverlay();
    void updateJointRadius();
    Eigen::AlignedBox3d bounds() const;
    void updateClippingRange();
};

SceneRenderer::Impl::Impl() {
    // Cleared to transparent black: render() puts the gradient under it. VTK's own gradient is
    // a full-window quad that costs llvmpipe 1.5 ms of shading a frame.
    scene->SetBackground(0.0, 0.0, 0.0);
    scene->SetBackgroundAlpha(0.0);
    scene->SetActiveCamera(vtkCam);

    overlay->SetLayer(1);
    overlay->SetActiveCamera(vtkCam);
    overlay->InteractiveOff();

    vtkNew<vtkPolyDataMapper> boneMapper;
    boneMapper->SetInputData(bones);
    boneMapper->ScalarVisibilityOff();
    boneActor->SetMapper(boneMapper);
    vtkProperty* boneLook = boneActor->GetProperty();
    boneLook->SetColor(kBone[0], kBone[1], kBone[2]);
    boneLook->SetLineWidth(kBoneLineWidth);
    boneLook->LightingOff();
    overlay->AddActor(boneActor);

    jointColours->SetName("colours");
    jointColours->SetNumberOfComponents(3);
    jointScales->SetName("scales");
    joints->GetPointData()->SetScalars(jointColours);
    joints->GetPointData()->AddArray(jointScales);
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(1.0);
    sphere->SetThetaResolution(20);
    sphere->SetPhiResolution(14);
    vtkNew<vtkGlyph3DMapper> jointMapper;
    jointMapper->SetInputData(joints);
    jointMapper->SetSourceConnection(sphere->GetOutputPort());
    jointMapper->OrientOff();
    jointMapper->ScalingOn();
    jointMapper->SetScaleArray("scales");
    jointMapper->SetScaleModeToScaleByMagnitude();
    jointMapper->SetScaleFactor(1.0);
    jointMapper->SetColorModeToDirectScalars();
    jointMapper->ScalarVisibilityOn();
    jointActor->SetMapper(jointMapper);
    jointActor->GetProperty()->SetSpecular(0.15);
    jointActor->GetProperty()->SetSpecularPower(30.0);
    overlay->AddActor(jointActor);
    rebuildOverlay();

    // VTK's X window gets the connection that was checked: opening its own could fail (and
    // VTK then aborts the process) if the server went away or was resetting in between.
    display = openDisplay();
    if (display)
        createWindow();
    available = window != nullptr;
}

SceneRenderer::Impl::~Impl() {
    if (window) {
        window->Finalize();
        window = nullptr;
    }
    if (display)
        XCloseDisplay(display);
}

void SceneRenderer::Impl::createWindow() {
    window = vtkOpenGLRenderWindow::SafeDownCast(vtkSmartPointer<vtkRenderWindow>::New());
    if (!window)
        return;
    window->SetDisplayId(display);
    window->SetOffScreenRendering(true);
    // llvmpipe pays for every sample; the picture is read back once a frame.
    window->SetMultiSamples(0);
    window->SetAlphaBitPlanes(1);
    window->SetNumberOfLayers(2);
    window->AddRenderer(scene);
    window->AddRenderer(overlay);
    window->SetSize(16, 16);
}

Eigen::AlignedBox3d SceneRenderer::Impl::bounds() const {
    Eigen::AlignedBox3d box;
    for (const MeshSlot& mesh : meshes) {
        if (mesh.polyData->GetNumberOfPoints() == 0)
            continue;
        double b[6];
        mesh.polyData->GetBounds(b);
        box.extend(Vec3(b[0], b[2], b[4]));
        box.extend(Vec3(b[1], b[3], b[5]));
    }
    for (const SkeletonOverlay& skeleton : skeletons) {
        for (const Vec3& p : skeleton.jointPositions)
            box.extend(p);
        for (const auto& bone : skeleton.bones)
            for (const Vec3& p : bone)
                box.extend(p);
    }
    return box;
}

void SceneRenderer::Impl::updateJointRadius() {
    const Eigen::AlignedBox3d box = bounds();
    const double diagonal = box.isEmpty() ? 0.0 : box.diagonal().norm();
    jointRadius = diagonal > 0.0 ? kJointRadiusOfDiagonal * diagonal : 1.0;
}

void SceneRenderer::Impl::rebuildOverlay() {
    vtkNew<vtkPoints> bonePoints;
    vtkNew<vtkCellArray> boneLines;
    vtkNew<vtkPoints> jointPoints;
    jointColours->SetNumberOfTuples(0);
    jointScales->SetNumberOfTuples(0);
    for (std::size_t s = 0; s < skeletons.size(); ++s) {
        const SkeletonOverlay& skeleton = skeletons[s];
        const auto& jp = skeleton.jointPositions;
        for (const auto& bone : skeleton.bones) {
            if (bone.size() < 2)
                continue;
            boneLines->InsertNextCell(static_cast<vtkIdType>(bone.size()));
            for (const Vec3& p : bone)
                boneLines->InsertCellPoint(bonePoints->InsertNextPoint(p.data()));
        }
        // A skeleton without bone curves still shows its hierarchy.
        if (skeleton.bones.empty()) {
            for (std::size_t j = 0; j < jp.size() && j < skeleton.parents.size(); ++j) {
                const int parent = skeleton.parents[j];
                if (parent < 0 || parent >= static_cast<int>(jp.size()))
                    continue;
                boneLines->InsertNextCell(2);
                boneLines->InsertCellPoint(bonePoints->InsertNextPoint(jp[parent].data()));
                boneLines->InsertCellPoint(bonePoints->InsertNextPoint(jp[j].data()));
            }
        }
        for (std::size_t j = 0; j < jp.size(); ++j) {
            const JointKind kind = j < skeleton.kinds.size() ? skeleton.kinds[j]
                                   : j < skeleton.parents.size() && skeleton.parents[j] < 0
                                       ? JointKind::Root
                                       : JointKind::Ball;
            const bool highlighted =
                static_cast<int>(s) == highlightShape && static_cast<int>(j) == highlightJoint;
            auto colour = kind == JointKind::Root    ? kRootColour
                          : kind == JointKind::Hinge ? kHingeColour
                                                     : kBallColour;
            double scale = kind == JointKind::Root ? kRootScale : 1.0;
            if (highlighted) {
                colour = kHighlightColour;
                scale *= kHighlightScale;
            }
            jointPoints->InsertNextPoint(jp[j].data());
            jointColours->InsertNextTypedTuple(colour.data());
            jointScales->InsertNextValue(static_cast<float>(scale * jointRadius));
        }
    }
    bones->SetPoints(bonePoints);
    bones->SetLines(boneLines);
    joints->SetPoints(jointPoints);
    jointColours->Modified();
    jointScales->Modified();
    joints->Modified();
}

void SceneRenderer::Impl::updateClippingRange() {
    const Eigen::AlignedBox3d box = bounds();
    double radius = 0.0;
    if (!box.isEmpty()) {
        // Joint spheres reach past the joint centres; the highlighted root is the largest.
        const double margin = kRootScale * kHighlightScale * jointRadius;
        for (int corner = 0; corner < 8; ++corner) {
            const auto c = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner));
            radius = std::max(radius, (c - camera.target).norm() + margin);
        }
    } else {
        radius = 0.5 * camera.distance;
    }
    const auto [nearDistance, farDistance] = camera.clippingRange(radius);
    vtkCam->SetClippingRange(nearDistance, farDistance);
}

SceneRenderer::SceneRenderer() : m_impl(std::make_unique<Impl>()) {
    setCamera(OrbitCamera());
}

SceneRenderer::~SceneRenderer() = default;

std::string SceneRenderer::vtkLibraryVersion() {
    return ::vtkVersion::GetVTKVersion();
}

bool SceneRenderer::displayAvailable() {
    Display* display = openDisplay();
    if (display)
        XCloseDisplay(display);
    return display != nullptr;
}

bool SceneRenderer::available() const {
    return m_impl->available;
}

void SceneRenderer::setMeshes(const std::vector<MeshData>& meshes) {
    Impl& d = *m_impl;
    for (MeshSlot& slot : d.meshes)
        d.scene->RemoveActor(slot.actor);
    d.meshes.clear();
    d.meshes.reserve(meshes.size());
    for (const MeshData& mesh : meshes) {
        MeshSlot slot;
        slot.polyData = vtkSmartPointer<vtkPolyData>::New();
        slot.positions = vtkSmartPointer<vtkFloatArray>::New();
        slot.positions->SetNumberOfComponents(3);
        slot.normals = vtkSmartPointer<vtkFloatArray>::New();
        slot.normals->SetNumberOfComponents(3);
        slot.normals->SetName("Normals");
        vtkNew<vtkCellArray> cells;
        if (meshIsValid(mesh)) {
            const auto vertexCount = static_cast<vtkIdType>(mesh.positions.size() / 3);
            slot.positions->SetNumberOfTuples(vertexCount);
            std::copy(mesh.positions.begin(), mesh.positions.end(), slot.positions->GetPointer(0));
            slot.normals->SetNumberOfTuples(vertexCount);
            if (mesh.normals.empty())
                computeNormals(mesh.positions.data(), vertexCount, mesh.triangles,
                               slot.normals->GetPointer(0));
            else
                std::copy(mesh.normals.begin(), mesh.normals.end(), slot.normals->GetPointer(0));
            // Fill the connectivity in one go: offsets 0, 3, 6, … and the indices as given.
            const auto triangleCount = static_cast<vtkIdType>(mesh.triangles.size() / 3);
            vtkNew<vtkIdTypeArray> offsets, connectivity;
            offsets->SetNumberOfValues(triangleCount + 1);
            for (vtkIdType t = 0; t <= triangleCount; ++t)
                offsets->SetValue(t, 3 * t);
            connectivity->SetNumberOfValues(3 * triangleCount);
            std::copy(mesh.triangles.begin(), mesh.triangles.end(), connectivity->GetPointer(0));
            cells->SetData(offsets, connectivity);
            slot.triangles = mesh.triangles;
        }
        vtkNew<vtkPoints> points;
        points->SetData(slot.positions);
        slot.polyData->SetPoints(points);
        slot.polyData->SetPolys(cells);
        slot.polyData->GetPointData()->SetNormals(slot.normals);

        vtkNew<vtkPolyDataMapper> mapper;
        mapper->SetInputData(slot.polyData);
        mapper->ScalarVisibilityOff();
        slot.actor = vtkSmartPointer<vtkActor>::New();
        slot.actor->SetMapper(mapper);
        vtkProperty* look = slot.actor->GetProperty();
        look->SetColor(kClay[0], kClay[1], kClay[2]);
        look->SetAmbient(0.12);
        look->SetDiffuse(0.85);
        look->SetSpecular(0.22);
        look->SetSpecularPower(24.0);
        look->SetSpecularColor(1.0, 0.97, 0.92);
        look->SetInterpolationToPhong();
        // Surfaces are closed and wound outwards (geometry's Surface invariants): the back
        // faces are hidden, and culling them halves llvmpipe's triangle setup and shading.
        look->BackfaceCullingOn();
        vtkShaderProperty* shading = slot.actor->GetShaderProperty();
        shading->AddFragmentShaderReplacement("//VTK::Light::Impl", true, kStudioLight, false);
        shading->AddFragmentShaderReplacement(kOpacityDiscard, true, "", false);
        d.scene->AddActor(slot.actor);
        d.meshes.push_back(std::move(slot));
    }
    d.updateJointRadius();
    d.rebuildOverlay();
}

void SceneRenderer::setMeshWeights(int index, const std::vector<float>& weights) {
    Impl& d = *m_impl;
    if (index < 0 || index >= static_cast<int>(d.meshes.size()))
        return;
    MeshSlot& slot = d.meshes[index];
    vtkMapper* mapper = slot.actor->GetMapper();
    const vtkIdType vertexCount = slot.positions->GetNumberOfTuples();
    if (weights.empty() || static_cast<vtkIdType>(weights.size()) != vertexCount) {
        if (!slot.polyData->GetPointData()->GetScalars())
            return;  // clay already: nothing to rebuild
        slot.polyData->GetPointData()->SetScalars(nullptr);
        mapper->ScalarVisibilityOff();
        return;
    }
    vtkNew<vtkUnsignedCharArray> colours;
    colours->SetNumberOfComponents(3);
    colours->SetNumberOfTuples(vertexCount);
    for (vtkIdType v = 0; v < vertexCount; ++v) {
        const auto rgb = detail::weightColour(weights[size_t(v)]);
        colours->SetTypedTuple(v, rgb.data());
    }
    slot.polyData->GetPointData()->SetScalars(colours);
    mapper->SetColorModeToDirectScalars();
    mapper->SetScalarModeToUsePointData();
    mapper->ScalarVisibilityOn();
}

void SceneRenderer::updateMesh(int index, const float* positions, const float* normals) {
    Impl& d = *m_impl;
    if (index < 0 || index >= static_cast<int>(d.meshes.size()) || !positions)
        return;
    MeshSlot& slot = d.meshes[index];
    const vtkIdType vertexCount = slot.positions->GetNumberOfTuples();
    if (vertexCount == 0)
        return;
    std::memcpy(slot.positions->GetPointer(0), positions, sizeof(float) * 3 * vertexCount);
    if (normals)
        std::memcpy(slot.normals->GetPointer(0), normals, sizeof(float) * 3 * vertexCount);
    else
        computeNormals(positions, vertexCount, slot.triangles, slot.normals->GetPointer(0));
    // The cells stay; VTK 9.1's mapper still rebuilds its index buffer along with the vertex
    // buffers when the points change (about 0.3 ms for 20 000 triangles).
    slot.positions->Modified();
    slot.normals->Modified();
    slot.polyData->GetPoints()->Modified();
}

int SceneRenderer::meshCount() const {
    return static_cast<int>(m_impl->meshes.size());
}

void SceneRenderer::setSkeletons(const std::vector<SkeletonOverlay>& skeletons) {
    Impl& d = *m_impl;
    // Posing keeps the joint counts: then the spheres keep their size while the model moves.
    bool sameShape = skeletons.size() == d.skeletons.size();
    for (std::size_t s = 0; sameShape && s < skeletons.size(); ++s)
        sameShape = skeletons[s].jointPositions.size() == d.skeletons[s].jointPositions.size();
    d.skeletons = skeletons;
    if (!sameShape)
        d.updateJointRadius();
    d.rebuildOverlay();
}

void SceneRenderer::setSkeletonVisible(bool visible) {
    Impl& d = *m_impl;
    d.skeletonVisible = visible;
    d.boneActor->SetVisibility(visible);
    d.jointActor->SetVisibility(visible);
}

bool SceneRenderer::skeletonVisible() const {
    return m_impl->skeletonVisible;
}

void SceneRenderer::setHighlightedJoint(int shape, int joint) {
    Impl& d = *m_impl;
    if (d.highlightShape == shape && d.highlightJoint == joint)
        return;
    d.highlightShape = shape;
    d.highlightJoint = joint;
    d.rebuildOverlay();
}

void SceneRenderer::setCamera(const OrbitCamera& camera) {
    Impl& d = *m_impl;
    d.camera = camera;
    const Vec3 eye = camera.eye(), up = camera.up();
    d.vtkCam->SetFocalPoint(camera.target.data());
    d.vtkCam->SetPosition(eye.data());
    d.vtkCam->SetViewUp(up.data());
    d.vtkCam->SetViewAngle(camera.fieldOfView * 180.0 / std::numbers::pi);
    d.vtkCam->SetParallelProjection(camera.orthographic);
    d.vtkCam->SetParallelScale(camera.halfHeightAtTarget());
}

Eigen::AlignedBox3d SceneRenderer::sceneBounds() const {
    return m_impl->bounds();
}

double SceneRenderer::jointRadius() const {
    return m_impl->jointRadius;
}

QImage SceneRenderer::render(QSize size) {
    Impl& d = *m_impl;
    if (!d.available || size.isEmpty())
        return {};
    const int width = size.width(), height = size.height();
    const int* current = d.window->GetSize();
    if (current[0] != width || current[1] != height)
        d.window->SetSize(width, height);
    d.updateClippingRange();
    d.window->Render();
    // The display buffer VTK resolved the frame into (front = 1): RGBA, bottom row first.
    const bool read = d.window->GetRGBACharPixelData(0, 0, width - 1, height - 1, 1, d.pixels, 0) &&
                      d.pixels->GetNumberOfValues() >= vtkIdType(4) * width * height;
    // Leave no context of ours current: the studio's Qt may use OpenGL on this thread too.
    d.window->ReleaseCurrent();
    if (!read)
        return {};

    if (static_cast<int>(d.backgroundRows.size()) != height) {
        d.backgroundRows.resize(height);
        for (int y = 0; y < height; ++y) {
            const double t = height > 1 ? double(y) / (height - 1) : 0.0;
            std::array<int, 3> c{};
            for (int k = 0; k < 3; ++k)
                c[k] = int(
                    std::lround(255.0 * ((1 - t) * kBackgroundTop[k] + t * kBackgroundBottom[k])));
            d.backgroundRows[y] = qRgb(c[0], c[1], c[2]);
        }
    }
    // A frame the caller has let go of is written again instead of allocating 2 MB a frame.
    QImage* frame = nullptr;
    for (QImage& candidate : d.frames)
        if (!frame && candidate.size() == size && candidate.isDetached())
            frame = &candidate;
    if (!frame) {
        std::swap(d.frames[0], d.frames[1]);
        d.frames[0] = QImage(size, QImage::Format_RGB32);
        frame = &d.frames[0];
    }

    // The scene was drawn over transparent black, so its colours are premultiplied by their
    // coverage: the background goes under with what is left (in practice 0 or 255).
    const unsigned char* source = d.pixels->GetPointer(0);
    for (int y = 0; y < height; ++y) {
        const unsigned char* pixel = source + std::size_t(4) * width * (height - 1 - y);
        const QRgb background = d.backgroundRows[y];
        auto* target = reinterpret_cast<QRgb*>(frame->scanLine(y));
        for (int x = 0; x < width; ++x, pixel += 4) {
            const int alpha = pixel[3];
            if (alpha == 255) {
                target[x] = qRgb(pixel[0], pixel[1], pixel[2]);
            } else if (alpha == 0) {
                target[x] = background;
            } else {
                const int rest = 255 - alpha;
                target[x] = qRgb(std::min(255, pixel[0] + (qRed(background) * rest + 127) / 255),
                                 std::min(255, pixel[1] + (qGreen(background) * rest + 127) / 255),
                                 std::min(255, pixel[2] + (qBlue(background) * rest + 127) / 255));
            }
        }
    }
    return *frame;
}

}  // namespace inkrig::viewport
