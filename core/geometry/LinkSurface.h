#pragma once
// The shape of a link as the layout sees it: its box and a pad at each contact. One definition,
// used by the layout checks, by closing the hand and placing contacts, and by the canvas.

#include "geometry/ObjectOutline.h"
#include "geometry/Transform2.h"
#include "model/Contact.h"
#include "model/Joint.h"

#include <Eigen/Core>
#include <vector>

namespace prehensile {

/// The pad a contact describes, in the frame of the link (or finger base) that carries it.
///
/// Its surface is the curve through the contact point with the contact's outward normal n_f and
/// curvature kappa_f: a circular arc of radius 1/kappa_f (kappa_f > 0, centre at p - n_f /
/// kappa_f), a straight face (0) or a cup (< 0, centre on the object side). It runs an arc length
/// halfWidth to each side of the contact point: half the link's thickness, at most a quarter turn.
/// The pad's body fills the room between the surface and its root line, the line parallel to the
/// contact tangent at depth surface_offset behind the contact point (for a normal tilt of 0 the
/// link axis), so that a pad stands on its link as a boss of height surface_offset.
struct PadSurface {
    Eigen::Vector2d point = Eigen::Vector2d::Zero();   ///< the contact point
    Eigen::Vector2d normal = Eigen::Vector2d::UnitY(); ///< outward unit normal at the contact point
    double curvature = 0.0;                            ///< kappa_f, 1/m
    double halfWidth = 0.0;                            ///< arc length on each side of the contact point, m
    double depth = 0.0;                                ///< distance of the root line behind the point, m

    /// Unit tangent at the contact point: the normal turned by +pi/2.
    Eigen::Vector2d tangent() const { return {-normal.y(), normal.x()}; }
    /// The surface point at arc length s from the contact point (s > 0 along the tangent).
    Eigen::Vector2d pointAt(double s) const;
    /// The outward unit normal there.
    Eigen::Vector2d normalAt(double s) const;
    /// The pad's body as polygons (convex pieces, counter-clockwise), with at most `segments`
    /// chords along the surface; a chord strays from an arc by at most sagitta(segments).
    std::vector<std::vector<Eigen::Vector2d>> bodyPieces(int segments) const;
    /// The closed outline of the body (surface from -halfWidth to +halfWidth, then the root line).
    std::vector<Eigen::Vector2d> bodyOutline(int segments) const;
    /// Farthest a chord of `segments` chords strays from the surface, m.
    double sagitta(int segments) const;
};

/// The pad of a contact on a link of the given thickness (a base contact: thickness 0).
PadSurface padSurface(const Contact& contact, double linkThickness);

/// A contact at a profile segment's midpoint: its side, position, surface offset, normal tilt and
/// kappa_f exactly as the segment stores them, the rest Contact's defaults.
Contact segmentMidpoint(const ProfileSegment& segment);

/// The surface of a profile segment in its link's joint frame: the pad its midpoint describes,
/// running halfLength to each side.
PadSurface segmentSurface(const ProfileSegment& segment);

/// The long face of a link's box on `side` as a flat pad in the joint frame, from its midpoint
/// (length / 2, +-thickness / 2) over half the length each way.
PadSurface faceSurface(const Link& link, Side side);

/// The surface a contact of `link` lies on, in the joint frame: its profile segment, its box face
/// or, pinned (or on an element that does not exist), its own pad.
PadSurface contactSurface(const Link& link, const Contact& contact);

/// One pad of a link's layout shape: a profile segment (segment >= 0) or a pinned contact's pad
/// (contact >= 0).
struct LinkPad {
    PadSurface surface;
    int segment = -1;
    int contact = -1;
};
/// The pads of a link's layout shape besides its box: every profile segment, then the pad of every
/// pinned contact (a contact on an element adds nothing: its surface is the element's).
std::vector<LinkPad> linkPads(const Link& link);

/// The same pad in another frame (for example the base frame, via the carrier's transform).
PadSurface transformed(const PadSurface& pad, const Transform2& frame);

/// The link's box in its joint frame, counter-clockwise: [0, length] x [-thickness/2, thickness/2].
std::vector<Eigen::Vector2d> linkBox(const Link& link);

/// Where a curve comes nearest the object: the least signed distance (> 0 apart, < 0 inside), the
/// point of the curve that attains it and the outline point it is nearest.
struct SurfaceGap {
    double gap = 0.0;
    double s = 0.0; ///< curve parameter of that point (arc length for a pad, from the start for a segment)
    Eigen::Vector2d point = Eigen::Vector2d::Zero();
    OutlinePoint nearest;
};

/// Least signed distance from the outline of any point of the pad's surface (all in the outline's
/// frame, usually the base frame). Exact in double precision: for a convex pad it is the signed
/// distance of the arc's centre less the radius when the nearest direction lies on the arc;
/// otherwise the stationary point of the signed distance along the surface is found as a root of
/// n_o . t (Illinois false position), the ends compared.
SurfaceGap padGap(const PadSurface& pad, const ObjectOutline& outline);

/// Least signed distance from the outline of the segment from a to b.
SurfaceGap segmentGap(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const ObjectOutline& outline);

/// Least signed distance from the outline of a link's layout shape (box edges and every pad of
/// linkPads) in the base frame, with the link's joint frame `frame`; `which` is the index of the
/// pinned contact whose pad it is and `segment` that of the profile segment, both -1 for the box.
struct LinkGap {
    SurfaceGap gap;
    int which = -1;
    int segment = -1;
};
LinkGap linkGap(const Link& link, const Transform2& frame, const ObjectOutline& outline);

} // namespace prehensile
