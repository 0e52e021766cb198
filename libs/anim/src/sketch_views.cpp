#include "inkrig/anim/sketch_views.h"

namespace inkrig::anim {

std::string_view sketchViewName(SketchView view) {
    switch (view) {
        case SketchView::Auto:
            return "auto";
        case SketchView::Front:
            return "front";
        case SketchView::Side:
            return "side";
    }
    return "auto";
}

std::optional<SketchView> sketchViewFromName(std::string_view name) {
    for (SketchView view : {SketchView::Auto, SketchView::Front, SketchView::Side})
        if (sketchViewName(view) == name)
            return view;
    return std::nullopt;
}

std::string_view limbGroupName(LimbGroup group) {
    switch (group) {
        case LimbGroup::Body:
            return "body";
        case LimbGroup::Arms:
            return "arms";
        case LimbGroup::Legs:
            return "legs";
    }
    return "body";
}

std::optional<LimbGroup> limbGroupFromName(std::string_view name) {
    for (LimbGroup group : kLimbGroups)
        if (limbGroupName(group) == name)
            return group;
    return std::nullopt;
}

}  // namespace inkrig::anim
