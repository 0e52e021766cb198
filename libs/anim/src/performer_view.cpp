#include "inkrig/anim/performer_view.h"

#include <algorithm>

#include "retarget_plan.h"

namespace inkrig::anim {

struct PerformerView::Data {
    MotionClip original;
    detail::PreparedMotion prepared;
    detail::RetargetPlan plan;
    // Per mocap joint: its group's view (as a matrix), and the joint its limb turns about
    // (-1: the body's own view, about nothing).
    std::vector<Eigen::Matrix3d> toView;
    std::vector<int> pivot;
    const MotionClip& clip() const { return prepared.standing ? *prepared.standing : original; }
};

PerformerView::PerformerView(std::unique_ptr<Data> data) : m_data(std::move(data)) {}
PerformerView::PerformerView(PerformerView&&) noexcept = default;
PerformerView& PerformerView::operator=(PerformerView&&) noexcept = default;
PerformerView::~PerformerView() = default;

Result<PerformerView> PerformerView::of(const MotionClip& clip, const rig::Skeleton& skeleton,
                                        const MotionMapping& mapping,
                                        const RetargetParams& params) {
    auto data = std::make_unique<Data>();
    data->original = clip;
    data->prepared = detail::prepareMotion(data->original, params, mapping.views);
    auto planned = detail::planPreparedRetarget(data->original, data->prepared, skeleton,
                                                mapping, params);
    if (!planned)
        return std::unexpected(planned.error());
    data->plan = std::move(*planned);
    data->plan.root = data->prepared.root.rotations.empty() ? nullptr : &data->prepared.root;
    const MotionClip& used = data->clip();
    const size_t n = used.joints.size();
    data->toView.assign(n, data->plan.toView[size_t(LimbGroup::Body)]);
    data->pivot.assign(n, -1);
    for (const MotionChain& chain : data->plan.chains.chains) {
        const LimbGroup group = detail::limbGroupOf(data->plan.chains, data->plan.motionParents,
                                                    chain.joints.front());
        if (group == LimbGroup::Body)
            continue;
        const int pivot = used.joints[size_t(chain.joints.front())].parent;
        for (int j : chain.joints) {
            data->toView[size_t(j)] = data->plan.toView[size_t(group)];
            // A finger turns with its arm, about the arm's pivot.
            data->pivot[size_t(j)] =
                chain.kind == ChainKind::Finger ? data->pivot[size_t(pivot)] : pivot;
        }
    }
    return PerformerView(std::move(data));
}

size_t PerformerView::frameCount() const { return m_data->clip().frameCount(); }
double PerformerView::framesPerSecond() const { return m_data->clip().framesPerSecond; }
const std::vector<MotionJoint>& PerformerView::joints() const { return m_data->clip().joints; }
const MotionChains& PerformerView::chains() const { return m_data->plan.chains; }
const GroupViews& PerformerView::views() const { return m_data->prepared.views; }
const SketchViewChoice& PerformerView::choice() const { return m_data->prepared.choice; }
int PerformerView::hips() const { return m_data->plan.hipsJoint; }
double PerformerView::height() const { return m_data->plan.chains.height; }
double PerformerView::rootScale() const { return m_data->plan.rootScale; }

std::vector<Eigen::Vector3d> PerformerView::positions(size_t frame) const {
    const Data& d = *m_data;
    const MotionClip& clip = d.clip();
    std::vector<Eigen::Quaterniond> rotations;
    std::vector<Eigen::Vector3d> world;
    detail::motionPositions(d.plan, clip, std::min(frame, clip.frameCount() - 1), rotations, world);
    const Eigen::Matrix3d& body = d.plan.toView[size_t(LimbGroup::Body)];
    std::vector<Eigen::Vector3d> seen(world.size());
    for (size_t j = 0; j < world.size(); ++j) {
        const int pivot = d.pivot[j];
        seen[j] = pivot < 0 ? Eigen::Vector3d(body * world[j])
                            : Eigen::Vector3d(body * world[size_t(pivot)] +
                                              d.toView[j] * (world[j] - world[size_t(pivot)]));
    }
    return seen;
}

}  // namespace inkrig::anim
