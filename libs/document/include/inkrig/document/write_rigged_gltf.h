#pragma once

#include <span>
#include <string>

#include <QString>

#include "inkrig/base/error.h"
#include "inkrig/geometry/build_model.h"
#include "inkrig/rig/build_rig.h"
#include "inkrig/rig/sampled_clip.h"

namespace inkrig::document {

/// The glTF node name of joint `joint` of shape `shape` (0-based): the skeleton's own name
/// ("root", "limb_2_joint_1") for the first shape, "shape_<shape + 1>/<name>" for the others,
/// so names stay unique in a file with several shapes.
std::string riggedJointNodeName(int shape, const std::string& joint);

/// Writes the model's shapes with their rigs as binary glTF 2.0 (.glb), in sketch units, y up,
/// +z towards the viewer (glTF's own axes), unscaled.
///
/// The file holds, under one root node "inkrig_model":
/// - per shape a node "shape_<k>" with its mesh (positions, normals) and the joint tree of its
///   skeleton, each joint a node named by riggedJointNodeName() whose local transform is the
///   rest pose relative to its parent joint (parent⁻¹ · child of rig::restTransforms());
/// - JOINTS_0/WEIGHTS_0 from the rig's weights (≤ 4 influences, summing to 1), and per shape a
///   skin "shape_<k>" of its own joints with the inverse bind matrix restTransforms()[j]⁻¹ of
///   each;
/// - when `clip` is not null, one animation "inkrig_motion" that keys translation, rotation and
///   scale of every joint of the first shape at every frame (time k / framesPerSecond): the
///   local transform restLocal · rotation, plus the pose's root translation on the root, so
///   that the joints' world transforms at frame k are rig::posedTransforms() of frame k (zero
///   or non-finite rotations count as the identity, as there). Other shapes stay at rest.
///
/// The file is assembled in memory in time linear in its size and appears complete or not at
/// all (written to a temporary file that replaces `path`). Reports "writing" progress per shape.
/// Fails with EmptyInput (no shape), InvalidParameter (the rig count differs from the shape
/// count, a rig does not fit its shape's surface or has no joints, or the clip has no frames,
/// a frame rate ≤ 0, or a frame whose rotation count differs from the first shape's joint
/// count), TooLarge (past the 4 GiB a .glb holds), or WriteFailed (the file system failed).
Result<void> writeRiggedGltf(const geometry::Model& model, std::span<const rig::ShapeRig> rigs,
                             const rig::SampledClip* clip, const QString& path);

}  // namespace inkrig::document
