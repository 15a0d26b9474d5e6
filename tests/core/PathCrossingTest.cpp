// The sweep-line crossing check of a path (model/PathCrossing.h) against the all-pairs check it
// replaced, on the same polylines: random paths that cross, touch and fold back, exactly the same
// first pair of segments (and so the same message).
#include "model/PathCrossing.h"
#include "RandomPaths.h"
#include "model/PathCurve.h"

#include <gtest/gtest.h>
#include <numbers>
#include <random>

using namespace prehensile;

namespace {

using Lines = std::vector<std::vector<Eigen::Vector2d>>;

/// The all-pairs check: every chord of segment i against every chord of segment j >= i where
/// the segments' boxes meet, in order, the first pair found.
std::optional<std::pair<std::size_t, std::size_t>> bruteForceCrossing(const Lines& lines)
{
    const std::size_t n = lines.size();
    const auto box = [](const std::vector<Eigen::Vector2d>& l) {
        Eigen::Vector2d low = l[0];
        Eigen::Vector2d high = l[0];
        for (const Eigen::Vector2d& p : l) {
            low = low.cwiseMin(p);
            high = high.cwiseMax(p);
        }
        return std::make_pair(low, high);
    };
    std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> boxes;
    for (const std::vector<Eigen::Vector2d>& l : lines) {
        boxes.push_back(box(l));
    }
    for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i; j < n; ++j) {
            const auto& [lowA, highA] = boxes[i];
            const auto& [lowB, highB] = boxes[j];
            if (!((lowA.array() <= highB.array()).all() && (lowB.array() <= highA.array()).all())) {
                continue;
            }
            const std::vector<Eigen::Vector2d>& a = lines[i];
            const std::vector<Eigen::Vector2d>& b = lines[j];
            const std::size_t lastA = a.size() - 2;
            const std::size_t lastB = b.size() - 2;
            for (std::size_t ci = 0; ci <= lastA; ++ci) {
                for (std::size_t cj = i == j ? ci + 1 : 0; cj <= lastB; ++cj) {
                    const bool shared = consecutiveChords(n, i, ci, lastA, j, cj, lastB);
                    if (pathChordsMeet(a[ci], a[ci + 1], b[cj], b[cj + 1], shared)) {
                        return std::make_pair(i, j);
                    }
                }
            }
        }
    }
    return std::nullopt;
}

/// A closed path through n points drawn anywhere in a 40 mm square (so it often crosses), each
/// edge a line, an arc or a Bezier with controls anywhere near its chord.
std::vector<PathSegment> wildPath(std::mt19937& rng, int n)
{
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<Eigen::Vector2d> points;
    for (int k = 0; k < n; ++k) {
        points.emplace_back(0.04 * unit(rng), 0.04 * unit(rng));
    }
    std::vector<PathSegment> path;
    for (int k = 0; k < n; ++k) {
        PathSegment s;
        s.from = points[static_cast<std::size_t>(k)];
        s.to = points[static_cast<std::size_t>((k + 1) % n)];
        const Eigen::Vector2d chord = s.to - s.from;
        const Eigen::Vector2d left(-chord.y(), chord.x());
        const double pick = unit(rng);
        if (pick < 0.3) {
            s.kind = PathSegmentKind::Arc;
            s.sweep = (unit(rng) < 0.5 ? -1.0 : 1.0) * (0.05 + 3.0 * unit(rng));
        } else if (pick < 0.7) {
            s.kind = PathSegmentKind::Bezier;
            s.control1 = s.from + chord * (2.0 * unit(rng) - 0.5) + left * (2.0 * unit(rng) - 1.0);
            s.control2 = s.from + chord * (2.0 * unit(rng) - 0.5) + left * (2.0 * unit(rng) - 1.0);
        }
        path.push_back(s);
    }
    return path;
}

/// A closed polygon path through n points of a 6 x 6 grid of 1 mm (many collinear overlaps,
/// touches at vertices and folds back onto the edge before).
std::vector<PathSegment> gridPath(std::mt19937& rng, int n)
{
    std::uniform_int_distribution<int> cell(0, 5);
    std::vector<Eigen::Vector2d> points;
    while (static_cast<int>(points.size()) < n) {
        const Eigen::Vector2d p(1e-3 * cell(rng), 1e-3 * cell(rng));
        if (points.empty() || p != points.back()) {
            points.push_back(p);
        }
    }
    if (points.front() == points.back()) {
        points.back() += Eigen::Vector2d(0.5e-3, 0.0);
    }
    std::vector<PathSegment> path;
    for (int k = 0; k < n; ++k) {
        PathSegment s;
        s.from = points[static_cast<std::size_t>(k)];
        s.to = points[static_cast<std::size_t>((k + 1) % n)];
        path.push_back(s);
    }
    return path;
}

} // namespace

TEST(PathCrossing, SweepFindsTheSamePairAsAllPairsOnRandomPaths)
{
    std::mt19937 rng(35);
    int crossing = 0;
    int clean = 0;
    for (int trial = 0; trial < 600; ++trial) {
        const int n = 1 + trial % 24;
        const std::vector<PathSegment> path = trial % 3 == 0   ? gridPath(rng, n + 2)
                                              : trial % 3 == 1 ? wildPath(rng, n)
                                                               : test::randomPath(rng, n + 2);
        const Lines lines = pathCrossingPolylines(path);
        const auto expected = bruteForceCrossing(lines);
        const auto found = firstPathCrossing(lines);
        ASSERT_EQ(found.has_value(), expected.has_value()) << "trial " << trial;
        if (expected) {
            EXPECT_EQ(*found, *expected) << "trial " << trial;
            ++crossing;
        } else {
            ++clean;
        }
    }
    // Both verdicts are exercised many times (random paths of each kind).
    EXPECT_GT(crossing, 250);
    EXPECT_GT(clean, 150);
}

TEST(PathCrossing, NamesTheFirstPairInTheMessage)
{
    // Two bow ties side by side: segments 1 and 3 cross, and so do 5 and 7; the first is named.
    const std::vector<Eigen::Vector2d> p{{0, 0}, {0.01, 0.01}, {0.01, 0}, {0, 0.01}};
    std::vector<PathSegment> path;
    for (std::size_t k = 0; k < 4; ++k) {
        PathSegment s;
        s.from = p[k];
        s.to = p[(k + 1) % 4];
        path.push_back(s);
    }
    const std::optional<PathFault> fault = pathFault(path);
    ASSERT_TRUE(fault);
    EXPECT_EQ(fault->first, 0);
    EXPECT_EQ(fault->second, 2);
    EXPECT_EQ(
        fault->message,
        "the path crosses itself: segment 0 crosses or touches segment 2; a path must run once round the outline");
}

TEST(PathCrossing, LongSmoothPathsAreCheckedAtTheStatedTolerance)
{
    // 4,000 Beziers round a wavy disc: over 4,096 chords, which the all-pairs check had to coarsen;
    // the sweep keeps the tolerance of 1e-5 of the extent, and finds no crossing.
    std::mt19937 rng(3);
    const std::vector<PathSegment> path = test::smoothRandomPath(rng, 4000);
    const Lines lines = pathCrossingPolylines(path);
    std::size_t chords = 0;
    for (const auto& l : lines) {
        chords += l.size() - 1;
    }
    EXPECT_GT(chords, 4096u);
    EXPECT_LE(chords, static_cast<std::size_t>(pathCrossingMostChords));
    EXPECT_FALSE(firstPathCrossing(lines));
    // Pulling one Bezier out across the far side makes it cross, named as the all-pairs check
    // names it.
    std::vector<PathSegment> bent = path;
    bent[1000].control1 = bent[1000].from + 3.0 * (bent[3000].from - bent[1000].from);
    bent[1000].control2 = bent[1000].control1;
    const Lines bentLines = pathCrossingPolylines(bent);
    const auto found = firstPathCrossing(bentLines);
    ASSERT_TRUE(found);
    EXPECT_EQ(*found, *bruteForceCrossing(bentLines));
}
