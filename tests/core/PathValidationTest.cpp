#include "RandomPaths.h"
#include "TestGrasps.h"
#include "geometry/ObjectOutline.h"
#include "geometry/OutlineHandles.h"
#include "io/ProjectFile.h"
#include "model/PathCurve.h"
#include "model/Validation.h"

#include <gtest/gtest.h>
#include <numbers>
#include <random>

using namespace prehensile;
using prehensile::test::pathShape;

namespace {

PathSegment line(const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
    PathSegment s;
    s.from = a;
    s.to = b;
    return s;
}

PathSegment bezier(const Eigen::Vector2d& a, const Eigen::Vector2d& c1, const Eigen::Vector2d& c2,
                   const Eigen::Vector2d& b)
{
    PathSegment s = line(a, b);
    s.kind = PathSegmentKind::Bezier;
    s.control1 = c1;
    s.control2 = c2;
    return s;
}

std::vector<PathSegment> square()
{
    return {line({0, 0}, {0.02, 0}), line({0.02, 0}, {0.02, 0.02}), line({0.02, 0.02}, {0, 0.02}),
            line({0, 0.02}, {0, 0})};
}

/// The one problem validateObjectShape finds, as "path: message".
std::string problem(const std::vector<PathSegment>& path)
{
    const std::vector<GraspProblem> problems = validateObjectShape(pathShape(path));
    EXPECT_EQ(problems.size(), 1u);
    return problems.empty() ? "" : problems[0].message;
}

} // namespace

TEST(PathValidation, AcceptsClosedPaths)
{
    EXPECT_TRUE(validateObjectShape(pathShape(square())).empty());
    std::mt19937 rng(4);
    for (int k = 0; k < 20; ++k) {
        EXPECT_TRUE(validateObjectShape(pathShape(test::randomPath(rng, 3 + k))).empty());
    }
    // A gap within pathJoinTolerance (1e-9 m) is rounding: closed.
    std::vector<PathSegment> p = square();
    p[1].from += Eigen::Vector2d(5e-10, 0.0);
    EXPECT_TRUE(validateObjectShape(pathShape(p)).empty());
}

TEST(PathValidation, RefusesAnOpenPathNamingBothSegments)
{
    std::vector<PathSegment> p = square();
    p[2].from = {0.02, 0.021};
    EXPECT_EQ(problem(p), "object.outline.path: the path is open: segment 1 ends at (0.02, 0.02) m but segment 2 "
                          "starts at (0.02, 0.021) m; each segment must start where the one before it ends");
    p = square();
    p.pop_back();
    EXPECT_EQ(problem(p), "object.outline.path: the path is open: segment 2 ends at (0, 0.02) m but segment 0 "
                          "starts at (0, 0) m; each segment must start where the one before it ends");
}

TEST(PathValidation, RefusesSelfIntersectionNamingTheSegments)
{
    // A bow tie: segment 1 crosses segment 3.
    const std::vector<PathSegment> bowTie = {line({0, 0}, {0.02, 0}), line({0.02, 0}, {0, 0.02}),
                                             line({0, 0.02}, {0.02, 0.02}), line({0.02, 0.02}, {0, 0})};
    EXPECT_EQ(problem(bowTie), "object.outline.path: the path crosses itself: segment 1 crosses or touches segment 3; "
                               "a path must run once round the outline");
    // A Bezier that loops over itself.
    const std::vector<PathSegment> loop = {bezier({0, 0}, {0.04, 0.02}, {-0.02, 0.02}, {0.02, 0}),
                                           line({0.02, 0}, {0.02, -0.02}), line({0.02, -0.02}, {0, -0.02}),
                                           line({0, -0.02}, {0, 0})};
    EXPECT_EQ(problem(loop), "object.outline.path[0]: the path crosses itself: segment 0 crosses itself; a path "
                             "must run once round the outline");
    // A spike: segment 1 runs back along segment 0.
    const std::vector<PathSegment> spike = {line({0, 0}, {0.02, 0}), line({0.02, 0}, {0.01, 0}),
                                            line({0.01, 0}, {0.01, 0.02}), line({0.01, 0.02}, {0, 0})};
    EXPECT_NE(problem(spike).find("the path crosses itself: segment 0 crosses or touches segment 1"),
              std::string::npos);
}

TEST(PathValidation, RefusesCuspsAndSegmentsOfNoLengthNamingTheSegment)
{
    std::vector<PathSegment> p = square();
    p.insert(p.begin() + 2, line({0.02, 0.02}, {0.02, 0.02}));
    EXPECT_EQ(problem(p), "object.outline.path[2]: a line of no length, from and to are both (0.02, 0.02) m");
    p = square();
    p[1] = bezier({0.02, 0}, {0.02, 0}, {0.02, 0.02}, {0.02, 0.02});
    EXPECT_EQ(problem(p), "object.outline.path[1]: a Bezier with a cusp (its velocity vanishes, so it has no normal "
                          "or curvature there; a control point on its end point does this too)");
    // A cusp inside: the control points fold back along the chord.
    p[1] = bezier({0.02, 0}, {0.02, 0.03}, {0.02, -0.01}, {0.02, 0.02});
    EXPECT_NE(problem(p).find("object.outline.path[1]: a Bezier with a cusp"), std::string::npos);
    p[1] = bezier({0.02, 0}, {0.02, 0}, {0.02, 0}, {0.02, 0});
    EXPECT_NE(problem(p).find("object.outline.path[1]: a Bezier of no length"), std::string::npos);
    p = square();
    p[0].kind = PathSegmentKind::Arc;
    p[0].sweep = 0.0;
    EXPECT_EQ(problem(p),
              "object.outline.path[0]: an arc's sweep must be between -2 pi and 2 pi rad and not 0, got 0 rad");
    p = square();
    p[3].to.x() = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(problem(p), "object.outline.path[3]: expected finite numbers");
    EXPECT_EQ(problem({}), "object.outline.path: a path needs at least one segment, got none");
}

// The file keeps every number of a path exactly (version 8), and the reader refuses a segment's
// unknown key and a bad kind in words naming the field.
TEST(PathValidation, FileRoundTripAndRefusals)
{
    std::mt19937 rng(9);
    Grasp g = test::paperExample();
    g.objectShape = pathShape(test::randomPath(rng, 9));
    g.objectShape.placement = {0.001, -0.002, 0.25};
    const std::string text = serializeProject(g);
    EXPECT_NE(text.find("\"version\": 9"), std::string::npos);
    EXPECT_NE(text.find("\"kind\": \"path\""), std::string::npos);
    const LoadResult back = parseProject(text);
    ASSERT_TRUE(back.ok()) << back.error.message;
    EXPECT_TRUE(back.grasp->objectShape == g.objectShape);
    EXPECT_EQ(serializeProject(*back.grasp), text);

    const auto refusal = [&](const std::string& from, const std::string& to) {
        std::string bad = text;
        const std::size_t at = bad.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        bad.replace(at, from.size(), to);
        const LoadResult r = parseProject(bad);
        EXPECT_FALSE(r.ok());
        return r.error.message;
    };
    const std::string spline = refusal("\"kind\": \"line\"", "\"kind\": \"spline\"");
    EXPECT_EQ(spline.rfind("object.outline.segments[", 0), 0u) << spline;
    EXPECT_NE(spline.find(".kind: expected \"line\", \"arc\" or \"bezier\", got \"spline\""), std::string::npos)
        << spline;
    EXPECT_NE(refusal("\"kind\": \"path\"", "\"kind\": \"path\", \"vertices\": []").find("vertices"),
              std::string::npos);
    EXPECT_NE(refusal("\"segments\": [", "\"segments\": [{\"kind\": \"line\", \"from\": [0, 0]},")
                  .find("object.outline.segments[0]"),
              std::string::npos);
    // A closed path that crosses itself loads as nothing, with validateObjectShape's message.
    Grasp crossed = g;
    crossed.objectShape = pathShape({line({0, 0}, {0.02, 0}), line({0.02, 0}, {0, 0.02}), line({0, 0.02}, {0.02, 0.02}),
                                     line({0.02, 0.02}, {0, 0})});
    const LoadResult r = parseProject(serializeProject(crossed));
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error.path, "object.outline.path");
    EXPECT_NE(r.error.message.find("segment 1 crosses or touches segment 3"), std::string::npos);
}

// A version 7 file reads exactly as before: the 7 -> 8 step only stamps the version.
TEST(PathValidation, Version7ReadsAsBefore)
{
    const Grasp g = test::paperExample();
    std::string text = serializeProject(g);
    const std::size_t at = text.find("\"version\": 9");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 12, "\"version\": 7");
    const LoadResult r = parseProject(text);
    ASSERT_TRUE(r.ok()) << r.error.message;
    EXPECT_TRUE(*r.grasp == g);
}

// A path's handles are its joints (the start of each segment); dragging one moves both segments'
// ends there and a Bezier's neighbouring control point with it, and a drag that would make the
// path cross itself is refused.
TEST(PathValidation, JointHandlesMoveBothSegments)
{
    std::vector<PathSegment> p = square();
    p[1] = bezier({0.02, 0}, {0.025, 0.005}, {0.025, 0.015}, {0.02, 0.02});
    const ObjectShape shape = pathShape(p);
    const std::vector<OutlineHandle> handles = outlineHandles(shape, Pose2{});
    ASSERT_EQ(handles.size(), 4u);
    EXPECT_EQ(handles[1].point, Eigen::Vector2d(0.02, 0.0));
    const std::optional<ObjectShape> moved = moveOutlineHandle(shape, Pose2{}, 1, {0.022, -0.001});
    ASSERT_TRUE(moved.has_value());
    EXPECT_EQ(moved->path[0].to, Eigen::Vector2d(0.022, -0.001));
    EXPECT_EQ(moved->path[1].from, Eigen::Vector2d(0.022, -0.001));
    EXPECT_NEAR((moved->path[1].control1 - Eigen::Vector2d(0.027, 0.004)).norm(), 0.0, 1e-15);
    EXPECT_EQ(moved->path[1].control2, p[1].control2);
    EXPECT_FALSE(moveOutlineHandle(shape, Pose2{}, 1, {-0.01, 0.01}).has_value()); // segment 1 would cross segment 3
    // Changing a circle to a path keeps its extent: a rounded rectangle of lines and arcs.
    ObjectShape circle;
    circle.kind = OutlineKind::Circle;
    circle.radius = 0.02;
    const ObjectShape asPath = outlineOfKind(circle, OutlineKind::Path, {});
    EXPECT_TRUE(validateObjectShape(asPath).empty());
    EXPECT_EQ(asPath.path.size(), 8u);
    EXPECT_NEAR(ObjectOutline(asPath, Pose2{}).closestPoint({0.05, 0.0}).signedDistance, 0.03, 1e-15);
}
