// The skinning kernels (AVX-512, AVX2, generic) against each other on random meshes: every
// size around the vector kernels' block edges, joint counts on both sides of the AVX-512
// kernels' 32-joint register table, the dual-quaternion shorter-arc rule and exactly sized
// buffers. Where the processor lacks AVX-512 or AVX2, Best and Avx2 fall back to slower code
// and the comparisons still hold.

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include <Eigen/Geometry>

#include "inkrig/rig/skin_mesh.h"

using namespace inkrig::rig;

Q_DECLARE_METATYPE(inkrig::rig::SkinKernel)

namespace {

constexpr double kLinearTolerance = 1e-5;          // relative to the scene size
constexpr double kDualQuaternionTolerance = 2e-5;  // likewise
constexpr double kUnitTolerance = 1e-5;            // | |n| − 1 |

const char* kernelName(SkinKernel kernel) {
    switch (kernel) {
        case SkinKernel::Best:
            return "Best";
        case SkinKernel::Avx2:
            return "Avx2";
        case SkinKernel::Generic:
            return "Generic";
    }
    return "?";
}

// `count` weights > 0, sorted by decreasing weight and summing to exactly 1 in float, the rest
// 0: SkinWeights' invariants.
std::array<float, kMaxInfluences> randomWeights(int count, std::mt19937& random) {
    std::uniform_real_distribution<float> uniform(0.02f, 1.0f);
    std::array<float, kMaxInfluences> w{};
    for (;;) {
        float total = 0.0f;
        for (int k = 0; k < count; ++k)
            total += w[k] = uniform(random);
        for (int k = 1; k < count; ++k)  // insertion sort, decreasing
            for (int i = k; i > 0 && w[i] > w[i - 1]; --i)
                std::swap(w[i], w[i - 1]);
        float rest = 0.0f;
        for (int k = 1; k < count; ++k)
            rest += w[k] /= total;
        w[0] = 1.0f - rest;
        float sum = 0.0f;  // in validate()'s order
        for (int k = 0; k < kMaxInfluences; ++k)
            sum += w[k];
        if (sum == 1.0f && (count == 1 || w[0] >= w[1]))
            return w;
    }
}

// A mesh whose arrays are exactly as long as `vertices` needs (so reading past them is a heap
// overflow): positions in [−10, 10]³, unit normals, 1 to 4 distinct joints per vertex.
SkinningMesh randomMesh(size_t vertices, int joints, std::mt19937& random) {
    SkinningMesh mesh;
    mesh.positions.resize(3 * vertices);
    mesh.normals.resize(3 * vertices);
    mesh.joints.resize(vertices);
    mesh.weights.resize(vertices);
    std::uniform_real_distribution<float> coordinate(-10.0f, 10.0f);
    std::normal_distribution<float> gaussian;
    std::vector<std::uint16_t> order(joints);
    std::iota(order.begin(), order.end(), std::uint16_t{0});
    for (size_t v = 0; v < vertices; ++v) {
        Eigen::Vector3f n;
        do
            n = Eigen::Vector3f(gaussian(random), gaussian(random), gaussian(random));
        while (n.norm() < 1e-3f);
        n.normalize();
        for (int k = 0; k < 3; ++k) {
            mesh.positions[3 * v + k] = coordinate(random);
            mesh.normals[3 * v + k] = n[k];
        }
        const int count = 1 + static_cast<int>(random() % std::min(kMaxInfluences, joints));
        for (int k = 0; k < count; ++k)
            std::swap(order[k], order[k + random() % (joints - k)]);
        mesh.weights[v] = randomWeights(count, random);
        mesh.joints[v] = {};
        for (int k = 0; k < count; ++k)
            mesh.joints[v][k] = order[k];
    }
    return mesh;
}

SkinMatrix rigid(const Eigen::Quaternionf& rotation, const Eigen::Vector3f& translation) {
    SkinMatrix m;
    m.leftCols<3>() = rotation.normalized().toRotationMatrix();
    m.col(3) = translation;
    return m;
}

// Uniformly random rotations, translations in [−5, 5]³.
std::vector<SkinMatrix> randomMatrices(int joints, std::mt19937& random) {
    std::normal_distribution<float> gaussian;
    std::uniform_real_distribution<float> offset(-5.0f, 5.0f);
    std::vector<SkinMatrix> matrices;
    for (int j = 0; j < joints; ++j) {
        Eigen::Quaternionf q;
        do
            q = Eigen::Quaternionf(gaussian(random), gaussian(random), gaussian(random),
                                   gaussian(random));
        while (q.norm() < 1e-3f);
        matrices.push_back(
            rigid(q, Eigen::Vector3f(offset(random), offset(random), offset(random))));
    }
    return matrices;
}

// Neighbours (2j, 2j + 1) a near half turn apart about a random axis, each pair with its own
// random motion: the rotations' quaternions are often on opposite sides, so a blend that does
// not flip one of them takes the long way round.
std::vector<SkinMatrix> antipodalMatrices(int joints, std::mt19937& random) {
    std::vector<SkinMatrix> matrices = randomMatrices(joints, random);
    std::normal_distribution<float> gaussian;
    std::uniform_real_distribution<float> angle(170.0f, 190.0f);
    for (int j = 1; j < joints; j += 2) {
        const Eigen::Vector3f axis =
            Eigen::Vector3f(gaussian(random), gaussian(random), gaussian(random)).normalized();
        const Eigen::Matrix3f turn =
            Eigen::AngleAxisf(angle(random) * static_cast<float>(M_PI) / 180.0f, axis)
                .toRotationMatrix();
        matrices[j].leftCols<3>() = matrices[j - 1].leftCols<3>() * turn;
    }
    return matrices;
}

// The rotation's quaternion as the skinning code makes it.
Eigen::Quaternionf quaternionOf(const SkinMatrix& m) {
    return Eigen::Quaternionf(Eigen::Matrix3f(m.leftCols<3>())).normalized();
}

struct Skinned {
    std::vector<float> positions, normals;
};

Skinned skin(bool dualQuaternion, const SkinningMesh& mesh, const std::vector<SkinMatrix>& m,
             SkinKernel kernel, bool withNormals) {
    Skinned out;
    out.positions.resize(mesh.positions.size());
    if (withNormals)
        out.normals.resize(mesh.normals.size());
    float* normals = withNormals ? out.normals.data() : nullptr;
    if (dualQuaternion)
        skinDualQuaternion(mesh, m, out.positions.data(), normals, kernel);
    else
        skinLinear(mesh, m, out.positions.data(), normals, kernel);
    return out;
}

// The largest coordinate magnitude of the rest and the skinned points: float rounding is
// relative to it.
double sceneSize(const SkinningMesh& mesh, const Skinned& skinned) {
    double size = 1.0;
    for (float c : mesh.positions)
        size = std::max(size, std::abs(static_cast<double>(c)));
    for (float c : skinned.positions)
        size = std::max(size, std::abs(static_cast<double>(c)));
    return size;
}

// Largest distance between corresponding points of a and b.
double maxDistance(const std::vector<float>& a, const std::vector<float>& b) {
    double worst = 0.0;
    for (size_t i = 0; i + 2 < a.size(); i += 3)
        worst = std::max(worst, std::sqrt(std::pow(double(a[i]) - b[i], 2) +
                                          std::pow(double(a[i + 1]) - b[i + 1], 2) +
                                          std::pow(double(a[i + 2]) - b[i + 2], 2)));
    return worst;
}

double maxUnitError(const std::vector<float>& normals) {
    double worst = 0.0;
    for (size_t i = 0; i + 2 < normals.size(); i += 3)
        worst = std::max(worst, std::abs(std::sqrt(double(normals[i]) * normals[i] +
                                                   double(normals[i + 1]) * normals[i + 1] +
                                                   double(normals[i + 2]) * normals[i + 2]) -
                                         1.0));
    return worst;
}

// Every kernel's output (with and without normals) against the generic kernel's, and vertices
// on a single joint against that joint's rigid motion, computed here in double.
void compareKernels(const SkinningMesh& mesh, const std::vector<SkinMatrix>& matrices) {
    for (bool dq : {false, true}) {
        const char* method = dq ? "DQS" : "LBS";
        const double tolerance = dq ? kDualQuaternionTolerance : kLinearTolerance;
        const Skinned reference = skin(dq, mesh, matrices, SkinKernel::Generic, true);
        const double size = sceneSize(mesh, reference);
        const double unit = maxUnitError(reference.normals);
        QVERIFY2(unit <= kUnitTolerance,
                 qPrintable(QString("%1 Generic: normal length off by %2").arg(method).arg(unit)));
        for (size_t v = 0; v < mesh.vertexCount(); ++v) {
            if (mesh.weights[v][0] != 1.0f)
                continue;
            const Eigen::Matrix<double, 3, 4> m = matrices[mesh.joints[v][0]].cast<double>();
            const Eigen::Vector3d p(mesh.positions[3 * v], mesh.positions[3 * v + 1],
                                    mesh.positions[3 * v + 2]);
            const Eigen::Vector3d expected = m.leftCols<3>() * p + m.col(3);
            const Eigen::Vector3d got(reference.positions[3 * v], reference.positions[3 * v + 1],
                                      reference.positions[3 * v + 2]);
            QVERIFY2((got - expected).norm() <= tolerance * size,
                     qPrintable(QString("%1 Generic: vertex %2 on one joint is off by %3")
                                    .arg(method)
                                    .arg(v)
                                    .arg((got - expected).norm())));
        }
        for (SkinKernel kernel : {SkinKernel::Best, SkinKernel::Avx2}) {
            for (bool withNormals : {true, false}) {
                const Skinned out = skin(dq, mesh, matrices, kernel, withNormals);
                const QString what = QString("%1 %2 %3: ")
                                         .arg(method, kernelName(kernel),
                                              withNormals ? "with normals" : "positions only");
                const double positions = maxDistance(out.positions, reference.positions) / size;
                QVERIFY2(
                    positions <= tolerance,
                    qPrintable(what +
                               QString("positions off by %1 of the scene size").arg(positions)));
                if (!withNormals)
                    continue;
                const double normals = maxDistance(out.normals, reference.normals);
                QVERIFY2(normals <= tolerance,
                         qPrintable(what + QString("normals off by %1").arg(normals)));
                const double unitError = maxUnitError(out.normals);
                QVERIFY2(unitError <= kUnitTolerance,
                         qPrintable(what + QString("normal length off by %1").arg(unitError)));
            }
        }
    }
}

}  // namespace

class TestSkinKernels : public QObject {
    Q_OBJECT

private slots:
    void randomMeshesAreValid() {
        std::mt19937 random(1);
        for (int joints : {1, 2, 5, 64}) {
            const SkinningMesh mesh = randomMesh(2000, joints, random);
            SkinWeights weights{mesh.joints, mesh.weights};
            const std::string problem = weights.validate(joints);
            QVERIFY2(problem.empty(), problem.c_str());
            QVERIFY(maxUnitError(mesh.normals) <= 1e-6);
        }
    }

    void kernelsAgree_data() {
        QTest::addColumn<int>("joints");
        QTest::addColumn<int>("vertices");
        for (int joints : {1, 2, 17, 31, 32, 33, 64})
            for (int vertices : {0, 1, 15, 16, 17, 100, 1000, 4099})
                QTest::addRow("%d joints, %d vertices", joints, vertices) << joints << vertices;
        // More than 32 joints and at least 4 vertices per joint pair: the AVX-512
        // dual-quaternion kernel with the signed pair table.
        QTest::addRow("33 joints, 4356 vertices") << 33 << 4356;
        QTest::addRow("64 joints, 16411 vertices") << 64 << 16411;
    }
    void kernelsAgree() {
        QFETCH(int, joints);
        QFETCH(int, vertices);
        std::mt19937 random(1000 * joints + vertices);
        const SkinningMesh mesh = randomMesh(vertices, joints, random);
        compareKernels(mesh, randomMatrices(joints, random));
    }

    // Joints a near half turn from their neighbours: the blend must flip the quaternions on
    // the far side of a vertex's first joint.
    void shorterArcAgrees_data() {
        QTest::addColumn<int>("joints");
        QTest::addColumn<int>("vertices");
        QTest::addRow("2 joints") << 2 << 1000;
        QTest::addRow("32 joints") << 32 << 1000;
        QTest::addRow("64 joints") << 64 << 1000;
        QTest::addRow("64 joints, pair table") << 64 << 16411;
    }
    void shorterArcAgrees() {
        QFETCH(int, joints);
        QFETCH(int, vertices);
        std::mt19937 random(7 * joints + vertices);
        const std::vector<SkinMatrix> matrices = antipodalMatrices(joints, random);
        int farSide = 0;
        for (int j = 1; j < joints; j += 2)
            farSide += quaternionOf(matrices[j]).dot(quaternionOf(matrices[j - 1])) < 0.0f;
        QVERIFY2(farSide > 0, "no neighbours on opposite sides: the test tests nothing");
        // Every vertex on a pair of neighbours, in either order.
        SkinningMesh mesh = randomMesh(vertices, joints, random);
        for (size_t v = 0; v < mesh.vertexCount(); ++v) {
            const auto pair = static_cast<std::uint16_t>(2 * (random() % (joints / 2)));
            const bool swapped = random() % 2;
            mesh.joints[v] = {static_cast<std::uint16_t>(pair + swapped),
                              static_cast<std::uint16_t>(pair + !swapped), 0, 0};
            mesh.weights[v] = randomWeights(2, random);
        }
        compareKernels(mesh, matrices);
    }

    // Half and half between a joint at rest and one turned by 190° about z, which is −170°:
    // the shorter arc's midpoint is −85° (the long way round would give +95°).
    void shorterArcIsTaken_data() {
        QTest::addColumn<SkinKernel>("kernel");
        QTest::addColumn<int>("joints");
        for (SkinKernel kernel : {SkinKernel::Best, SkinKernel::Avx2, SkinKernel::Generic})
            for (int joints : {2, 40}) {
                QTest::addRow("%s, %d joints", kernelName(kernel), joints) << kernel << joints;
            }
    }
    void shorterArcIsTaken() {
        QFETCH(SkinKernel, kernel);
        QFETCH(int, joints);
        const float degree = static_cast<float>(M_PI) / 180.0f;
        std::vector<SkinMatrix> matrices(
            joints, rigid(Eigen::Quaternionf::Identity(), Eigen::Vector3f::Zero()));
        matrices[1] =
            rigid(Eigen::Quaternionf(Eigen::AngleAxisf(190 * degree, Eigen::Vector3f::UnitZ())),
                  Eigen::Vector3f::Zero());
        QVERIFY(quaternionOf(matrices[1]).dot(quaternionOf(matrices[0])) < 0.0f);
        // Enough vertices for the pair-table kernel at 40 joints (4 · 40² = 6400).
        const size_t count = 6421;
        std::mt19937 random(3);
        SkinningMesh mesh = randomMesh(count, 2, random);
        for (size_t v = 0; v < count; ++v) {
            mesh.joints[v] = v % 2 ? std::array<std::uint16_t, 4>{1, 0, 0, 0}
                                   : std::array<std::uint16_t, 4>{0, 1, 0, 0};
            mesh.weights[v] = {0.5f, 0.5f, 0.0f, 0.0f};
        }
        const Eigen::Matrix3f expected =
            Eigen::AngleAxisf(-85 * degree, Eigen::Vector3f::UnitZ()).toRotationMatrix();
        const Skinned out = skin(true, mesh, matrices, kernel, true);
        double worst = 0.0, worstNormal = 0.0;
        for (size_t v = 0; v < count; ++v) {
            const Eigen::Map<const Eigen::Vector3f> p(mesh.positions.data() + 3 * v),
                n(mesh.normals.data() + 3 * v), gotP(out.positions.data() + 3 * v),
                gotN(out.normals.data() + 3 * v);
            worst = std::max(worst, double((gotP - expected * p).norm()));
            worstNormal = std::max(worstNormal, double((gotN - expected * n).norm()));
        }
        QVERIFY2(worst <= kDualQuaternionTolerance * sceneSize(mesh, out),
                 qPrintable(QString("positions off by %1").arg(worst)));
        QVERIFY2(worstNormal <= kDualQuaternionTolerance,
                 qPrintable(QString("normals off by %1").arg(worstNormal)));
    }

    // Outputs exactly as long as the mesh needs, inside guard floats that must stay untouched;
    // the inputs are exactly sized too, so reads past them show under AddressSanitizer.
    void exactlySizedBuffers_data() {
        QTest::addColumn<int>("joints");
        QTest::addColumn<int>("vertices");
        for (int joints : {1, 17, 32, 33, 64})
            for (int vertices : {0, 1, 2, 7, 15, 16, 17, 31, 33, 4099, 16411})
                QTest::addRow("%d joints, %d vertices", joints, vertices) << joints << vertices;
    }
    void exactlySizedBuffers() {
        QFETCH(int, joints);
        QFETCH(int, vertices);
        std::mt19937 random(31 * joints + vertices);
        const SkinningMesh mesh = randomMesh(vertices, joints, random);
        QCOMPARE(mesh.positions.capacity(), mesh.positions.size());
        QCOMPARE(mesh.weights.capacity(), mesh.weights.size());
        const std::vector<SkinMatrix> matrices = randomMatrices(joints, random);
        constexpr size_t kGuard = 64;
        constexpr float kUntouched = -12345.0f;
        const size_t length = 3 * static_cast<size_t>(vertices);
        for (SkinKernel kernel : {SkinKernel::Best, SkinKernel::Avx2, SkinKernel::Generic})
            for (bool dq : {false, true})
                for (bool withNormals : {true, false}) {
                    const QString what = QString("%1 %2 %3")
                                             .arg(dq ? "DQS" : "LBS", kernelName(kernel),
                                                  withNormals ? "with normals" : "positions only");
                    // Guarded, for writes out of bounds in any build.
                    std::vector<float> positions(length + 2 * kGuard, kUntouched),
                        normals(length + 2 * kGuard, kUntouched);
                    float* normalsOut = withNormals ? normals.data() + kGuard : nullptr;
                    if (dq)
                        skinDualQuaternion(mesh, matrices, positions.data() + kGuard, normalsOut,
                                           kernel);
                    else
                        skinLinear(mesh, matrices, positions.data() + kGuard, normalsOut, kernel);
                    for (size_t i = 0; i < kGuard; ++i) {
                        QVERIFY2(positions[i] == kUntouched &&
                                     positions[kGuard + length + i] == kUntouched,
                                 qPrintable(what + ": positions written out of bounds"));
                        QVERIFY2(
                            normals[i] == kUntouched && normals[kGuard + length + i] == kUntouched,
                            qPrintable(what + ": normals written out of bounds"));
                    }
                    for (size_t i = 0; i < length; ++i) {
                        QVERIFY2(std::isfinite(positions[kGuard + i]) &&
                                     positions[kGuard + i] != kUntouched,
                                 qPrintable(what + ": a position was not written"));
                        if (withNormals)
                            QVERIFY2(std::isfinite(normals[kGuard + i]) &&
                                         normals[kGuard + i] != kUntouched,
                                     qPrintable(what + ": a normal was not written"));
                    }
                    // Exact heap blocks, for AddressSanitizer; an empty mesh gets null outputs.
                    std::vector<float> exactPositions(length), exactNormals(length);
                    float* p = vertices ? exactPositions.data() : nullptr;
                    float* n = vertices && withNormals ? exactNormals.data() : nullptr;
                    if (dq)
                        skinDualQuaternion(mesh, matrices, p, n, kernel);
                    else
                        skinLinear(mesh, matrices, p, n, kernel);
                    QVERIFY(std::equal(exactPositions.begin(), exactPositions.end(),
                                       positions.begin() + kGuard));
                    if (withNormals)
                        QVERIFY(std::equal(exactNormals.begin(), exactNormals.end(),
                                           normals.begin() + kGuard));
                }
    }
};

QTEST_GUILESS_MAIN(TestSkinKernels)
#include "tst_skin_kernels.moc"
