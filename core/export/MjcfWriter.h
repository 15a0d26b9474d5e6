#pragma once
// The text of an MJCF file, built element by element for exportMjcf (MjcfExport.h). MJCF is a
// small, flat XML vocabulary: writing it directly keeps the core free of an XML library and of
// MuJoCo, and every number is written with 17 significant digits, so that it reads back exactly.

#include "geometry/ConvexDecomposition.h"
#include "geometry/Transform2.h"
#include "model/Pose2.h"

#include <Eigen/Core>
#include <initializer_list>
#include <string>
#include <utility>

namespace prehensile {

class MjcfWriter {
public:
    using Attributes = std::initializer_list<std::pair<const char*, std::string>>;

    MjcfWriter(const std::string& modelName, double timestep);

    /// Numbers as attribute text: "a b c" with 17 significant digits.
    static std::string list(std::initializer_list<double> values);
    static std::string point(const Eigen::Vector2d& p) { return list({p.x(), p.y(), 0.0}); }
    /// The quaternion of a turn about z.
    static std::string zTurn(double angle);

    /// A body in the current one (or the world), placed by a planar transform; closeBody ends it.
    void openBody(const std::string& name, const Transform2& placement);
    void closeBody();

    struct JointSpec {
        std::string name;
        bool slide = false;
        Eigen::Vector2d axis = Eigen::Vector2d::UnitX(); ///< of a slide, in the body frame
        double reference = 0.0;                          ///< qpos at the drawn pose
        double stiffness = 0.0;
        double springReference = 0.0;
        double damping = 0.0;
        double armature = 0.0;
    };
    void joint(const JointSpec& spec);
    /// The body's mass at `centre` (body frame), with moment of inertia izz about z.
    void inertial(const Eigen::Vector2d& centre, double mass, double izz, double halfDepth);
    /// The link's box from the joint along x, drawn only (it touches nothing).
    void linkBox(const std::string& name, double length, double thickness, double halfDepth);
    /// A geom: in the current body, or (target "object") in the object body written by object().
    /// role "object", "pad" or "" picks its colour.
    void geom(Attributes attributes, const std::string& target, const std::string& role = "");
    /// A mesh asset: the convex polygon extruded from -halfDepth to +halfDepth.
    void prismMesh(const std::string& name, const Polygon2& polygon, double halfDepth);
    /// The object's body at its pose on slide x, slide y and hinge z joints measured from the base
    /// frame, holding the geoms given with target "object"; centre (body frame) carries the mass.
    void object(const Pose2& pose, const Eigen::Vector2d& centre, double mass, double izz, double halfDepth,
                double translationDamping, double rotationDamping);

    struct PairSpec {
        std::string name, geom1, geom2;
        int condim = 1;
        double friction = 0.0;
        double stiffness = 0.0; ///< solref's direct stiffness (written negated)
        double damping = 0.0;   ///< solref's direct damping (written negated)
        double impedance = 0.9; ///< solimp's dmin = dmax
        double margin = 0.0;
    };
    void pair(const PairSpec& spec);
    /// An actuator that applies bias0 + bias1 * q to the joint whatever its control: a dead load.
    void constantForce(const std::string& name, const std::string& joint, double bias0, double bias1);

    std::string finish() const;

private:
    static std::string escaped(const std::string& text);
    void element(std::string& out, int depth, const char* tag, Attributes attributes, bool close = true);

    std::string name_;
    double timestep_;
    std::string assets_, world_, objectGeoms_, contacts_, actuators_;
    int depth_ = 2;
};

} // namespace prehensile
