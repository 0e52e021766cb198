#pragma once

#include <QByteArray>
#include <QCryptographicHash>

#include "inkrig/document/document_state.h"
#include "inkrig/document/project_file.h"

// Bit-exact digests of document states, for the document tests: two states with the same
// fingerprint hold the same strokes, parameters, edits, poses and animation, and the same
// meshes, skeletons and weights down to the last bit.
namespace inkrig::test {

namespace detail {

template <class T>
void addBytes(QCryptographicHash& hash, const std::vector<T>& values) {
    hash.addData(QByteArrayView(reinterpret_cast<const char*>(values.data()),
                                static_cast<qsizetype>(values.size() * sizeof(T))));
}

template <class T>
void addValue(QCryptographicHash& hash, const T& value) {
    hash.addData(QByteArrayView(reinterpret_cast<const char*>(&value), sizeof(T)));
}

}  // namespace detail

/// The user's part of a state, as its project file.
inline QByteArray userData(const document::DocumentState& state) {
    return document::writeProject(document::projectOf(state));
}

/// A digest of everything in a state: user data and every derived stage.
inline QByteArray fingerprint(const document::DocumentState& state) {
    QCryptographicHash hash(QCryptographicHash::Sha256);
    hash.addData(userData(state));
    detail::addValue(hash, state.stale);
    for (const auto& shape : state.model->shapes) {
        detail::addBytes(hash, shape.surface.positions);
        detail::addBytes(hash, shape.surface.triangles);
        detail::addBytes(hash, shape.surface.normals);
        for (const auto& node : shape.prunedAxis.nodes)  // (the struct has padding)
            detail::addValue(hash, node.position);
    }
    for (const auto& rig : *state.rigs) {
        for (const auto& joint : rig.skeleton.joints) {
            hash.addData(
                QByteArrayView(joint.name.data(), static_cast<qsizetype>(joint.name.size())));
            detail::addValue(hash, joint.parent);
            detail::addValue(hash, joint.node);
            detail::addValue(hash, joint.origin);
            detail::addValue(hash, joint.type);
            detail::addValue(hash, joint.limits);
            detail::addValue(hash, joint.position);
            detail::addValue(hash, joint.orientation.coeffs());
        }
        detail::addValue(hash, rig.skeleton.bones.size());
        for (const auto& bone : rig.skeleton.bones)
            detail::addBytes(hash, bone.nodes);
        detail::addBytes(hash, rig.weights.joints);
        detail::addBytes(hash, rig.weights.weights);
    }
    return hash.result().toHex();
}

}  // namespace inkrig::test
