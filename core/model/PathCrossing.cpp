#include "model/PathCrossing.h"

#include "model/PathCurve.h"
#include "model/Polygon.h"
#include "model/Tolerances.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace prehensile {

namespace {

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
    return a.x() * b.y() - a.y() * b.x();
}

/// One chord's box (padded) and where it sits: polyline `line`, chord `index` of it.
struct ChordBox {
    double lowX = 0.0;
    double highX = 0.0;
    double lowY = 0.0;
    double highY = 0.0;
    std::uint32_t line = 0;
    std::uint32_t index = 0;
};

std::vector<ChordBox> chordBoxes(const std::vector<std::vector<Eigen::Vector2d>>& lines)
{
    // Two chords that segmentsMeet calls meeting have boxes that meet, up to the rounding of its
    // cross products (a relative 1e-16 of the coordinates): each box is padded far beyond that, so
    // the sweep tests every pair the all-pairs check would find.
    double largest = 0.0;
    std::size_t count = 0;
    for (const std::vector<Eigen::Vector2d>& line : lines) {
        for (const Eigen::Vector2d& p : line) {
            largest = std::max(largest, p.cwiseAbs().maxCoeff());
        }
        count += line.size() - 1;
    }
    const double pad = 1e-12 * largest;
    std::vector<ChordBox> boxes;
    boxes.reserve(count);
    for (std::size_t i = 0; i < lines.size(); ++i) {
        const std::vector<Eigen::Vector2d>& line = lines[i];
        for (std::size_t c = 0; c + 1 < line.size(); ++c) {
            const Eigen::Vector2d low = line[c].cwiseMin(line[c + 1]);
            const Eigen::Vector2d high = line[c].cwiseMax(line[c + 1]);
            boxes.push_back({low.x() - pad, high.x() + pad, low.y() - pad, high.y() + pad,
                             static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(c)});
        }
    }
    return boxes;
}

} // namespace

std::vector<std::vector<Eigen::Vector2d>> pathCrossingPolylines(const std::vector<PathSegment>& path)
{
    const std::size_t n = path.size();
    std::vector<std::vector<Eigen::Vector2d>> lines;
    if (n == 0) {
        return lines;
    }
    // Polylines well inside any feature the path can have; the bound is the path's extent.
    Eigen::Vector2d low = path[0].from;
    Eigen::Vector2d high = path[0].from;
    for (const PathSegment& s : path) {
        low = low.cwiseMin(s.from).cwiseMin(s.to);
        high = high.cwiseMax(s.from).cwiseMax(s.to);
        if (s.kind == PathSegmentKind::Bezier) {
            low = low.cwiseMin(s.control1).cwiseMin(s.control2);
            high = high.cwiseMax(s.control1).cwiseMax(s.control2);
        }
    }
    double tolerance = tolerances::crossingChord * std::max((high - low).norm(), pathJoinTolerance);
    for (;;) {
        long chords = 0;
        for (const PathSegment& s : path) {
            chords += segmentSteps(s, tolerance);
        }
        if (chords <= pathCrossingMostChords || !std::isfinite(tolerance)) {
            break;
        }
        tolerance *= 4.0;
    }
    lines.reserve(n);
    for (std::size_t k = 0; k < n; ++k) {
        lines.push_back(segmentPolyline(path[k], tolerance));
        lines.back().back() = path[(k + 1) % n].from; // joined exactly: the gap is within pathJoinTolerance
    }
    return lines;
}

bool consecutiveChords(std::size_t n, std::size_t i, std::size_t ci, std::size_t lastI, std::size_t j, std::size_t cj,
                       std::size_t lastJ)
{
    if (i == j) {
        return cj == ci + 1 || (n == 1 && ci == 0 && cj == lastJ);
    }
    return (j == i + 1 && ci == lastI && cj == 0) || (i == 0 && j == n - 1 && ci == 0 && cj == lastJ);
}

bool pathChordsMeet(const Eigen::Vector2d& p, const Eigen::Vector2d& q, const Eigen::Vector2d& r,
                    const Eigen::Vector2d& s, bool shared)
{
    if (!shared) {
        return segmentsMeet(p, q, r, s);
    }
    const bool atQ = q == r;
    const Eigen::Vector2d u = atQ ? Eigen::Vector2d(p - q) : Eigen::Vector2d(q - p);
    const Eigen::Vector2d v = atQ ? Eigen::Vector2d(s - r) : Eigen::Vector2d(r - s);
    return cross(u, v) == 0.0 && u.dot(v) > 0.0;
}

std::optional<std::pair<std::size_t, std::size_t>>
firstPathCrossing(const std::vector<std::vector<Eigen::Vector2d>>& lines)
{
    const std::size_t n = lines.size();
    std::vector<ChordBox> boxes = chordBoxes(lines);
    std::sort(boxes.begin(), boxes.end(), [](const ChordBox& a, const ChordBox& b) { return a.lowX < b.lowX; });
    std::optional<std::pair<std::size_t, std::size_t>> best;
    // Whether the chords of boxes a and b meet, and they are the first pair of segments so far.
    const auto test = [&](const ChordBox* a, const ChordBox* b) {
        if (b->line < a->line || (b->line == a->line && b->index < a->index)) {
            std::swap(a, b);
        }
        const std::pair<std::size_t, std::size_t> pair{a->line, b->line};
        if (best && pair >= *best) {
            return;
        }
        const std::vector<Eigen::Vector2d>& u = lines[a->line];
        const std::vector<Eigen::Vector2d>& v = lines[b->line];
        const bool shared = consecutiveChords(n, a->line, a->index, u.size() - 2, b->line, b->index, v.size() - 2);
        if (pathChordsMeet(u[a->index], u[a->index + 1], v[b->index], v[b->index + 1], shared)) {
            best = pair;
        }
    };
    std::vector<const ChordBox*> active;
    for (const ChordBox& box : boxes) {
        for (std::size_t k = 0; k < active.size();) {
            const ChordBox* other = active[k];
            if (other->highX < box.lowX) {
                active[k] = active.back(); // left behind by the sweep
                active.pop_back();
                continue;
            }
            if (other->lowY <= box.highY && box.lowY <= other->highY) {
                test(other, &box);
            }
            ++k;
        }
        if (best && best->first == 0 && best->second == 0) {
            return best; // no pair comes before the first segment crossing itself
        }
        active.push_back(&box);
    }
    return best;
}

} // namespace prehensile
