#pragma once

namespace prehensile::widgets {

/// What a selection, a hover or a command points at in the grasp. joint == -1 means the finger
/// base (the palm) for contacts; contact == -1 means the joint or finger itself. An outline
/// handle is the index `handle` into outlineHandles() of the object's outline; the centre of mass
/// is the object's (Grasp::load).
enum class RefKind { None, Object, Finger, Joint, LinkEnd, Contact, OutlineHandle, CentreOfMass };

struct GraspRef {
    RefKind kind = RefKind::None;
    int finger = -1;
    int joint = -1;
    int contact = -1;
    int handle = -1;

    static GraspRef object() { return {RefKind::Object, -1, -1, -1}; }
    static GraspRef fingerRef(int f) { return {RefKind::Finger, f, -1, -1}; }
    static GraspRef jointRef(int f, int j) { return {RefKind::Joint, f, j, -1}; }
    static GraspRef linkEnd(int f, int j) { return {RefKind::LinkEnd, f, j, -1}; }
    static GraspRef contactRef(int f, int j, int c) { return {RefKind::Contact, f, j, c}; }
    static GraspRef outlineHandle(int k) { return {RefKind::OutlineHandle, -1, -1, -1, k}; }
    static GraspRef centreOfMass() { return {RefKind::CentreOfMass, -1, -1, -1}; }

    bool isNone() const { return kind == RefKind::None; }
    friend bool operator==(const GraspRef&, const GraspRef&) = default;
};

} // namespace prehensile::widgets
