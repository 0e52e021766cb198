#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace inkrig::anim {

/// Sketch plane: which view of the performer the drawing shows.
enum class SketchView : std::uint8_t {
    Auto,   ///< chosen from how the limbs move (chooseSketchViews())
    Front,  ///< the performer faces the viewer: side-to-side motion shows (jumping jacks)
    Side,   ///< the performer faces the viewer's right: forward motion shows across the
            ///< drawing (a walk cycle as in 2D animation) and the root travels to the right
};

/// "auto", "front", "side".
std::string_view sketchViewName(SketchView view);
std::optional<SketchView> sketchViewFromName(std::string_view name);

/// The groups of a character's joints that each get a view of their own: a flat drawing cannot
/// show a walk from one view (the legs swing forward and back, the arms hang beside the body).
/// A joint is in the group of the performer's chain it follows.
enum class LimbGroup : std::uint8_t {
    Body,  ///< the root, the spine, the head, tails and anything else
    Arms,  ///< arms and their fingers
    Legs,  ///< legs and their toes
};
inline constexpr std::array<LimbGroup, 3> kLimbGroups = {LimbGroup::Body, LimbGroup::Arms,
                                                         LimbGroup::Legs};

/// "body", "arms", "legs".
std::string_view limbGroupName(LimbGroup group);
std::optional<LimbGroup> limbGroupFromName(std::string_view name);

/// A view per limb group. In a mapping, Auto leaves the group to RetargetParams::view and then
/// to the automatic choice; in a retargeting's tally every group's view is resolved.
struct GroupViews {
    std::array<SketchView, 3> views = {SketchView::Auto, SketchView::Auto, SketchView::Auto};

    SketchView& operator[](LimbGroup group) { return views[size_t(group)]; }
    SketchView operator[](LimbGroup group) const { return views[size_t(group)]; }
    bool operator==(const GroupViews&) const = default;
};

}  // namespace inkrig::anim
