#pragma once

#include "io/JsonReader.h"
#include "model/Grasp.h"

#include <array>
#include <string_view>

namespace prehensile {

/// The words of the project file for the model's enums, shared by the reader and the writer.

inline constexpr std::string_view projectFormatName = "prehensile-grasp";

inline constexpr std::array<EnumName<Side>, 2> sideNames{{{Side::Left, "left"}, {Side::Right, "right"}}};

inline constexpr std::array<EnumName<ContactModel>, 3> contactModelNames{
    {{ContactModel::Sliding, "sliding"}, {ContactModel::Rolling, "rolling"}, {ContactModel::Sticking, "sticking"}}};

inline constexpr std::array<EnumName<ContactPlace>, 3> contactPlaceNames{
    {{ContactPlace::Pinned, "pinned"}, {ContactPlace::BoxFace, "face"}, {ContactPlace::Segment, "segment"}}};

inline constexpr std::array<EnumName<JointType>, 2> jointTypeNames{
    {{JointType::Revolute, "revolute"}, {JointType::Prismatic, "prismatic"}}};

inline constexpr std::array<EnumName<OutlineKind>, 6> outlineKindNames{
    {{OutlineKind::None, "none"},
     {OutlineKind::Circle, "circle"},
     {OutlineKind::Ellipse, "ellipse"},
     {OutlineKind::Stadium, "stadium"},
     {OutlineKind::RoundedPolygon, "rounded_polygon"},
     {OutlineKind::Path, "path"}}};

inline constexpr std::array<EnumName<PathSegmentKind>, 3> pathSegmentKindNames{
    {{PathSegmentKind::Line, "line"}, {PathSegmentKind::Arc, "arc"}, {PathSegmentKind::Bezier, "bezier"}}};

} // namespace prehensile
