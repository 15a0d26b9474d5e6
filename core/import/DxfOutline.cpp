#include "import/DxfOutline.h"

#include "import/DxfGroupCheck.h"
#include "import/SplineBeziers.h"
#include "model/PathCurve.h"
#include "model/Tolerances.h"
#include "model/Validation.h"

#include <dxflib/dl_creationadapter.h>
#include <dxflib/dl_dxf.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <numbers>
#include <sstream>
#include <unordered_map>

namespace prehensile {

namespace {

constexpr double degree = std::numbers::pi / 180.0;

double metresPerUnit(int code);

/// How far a SPLINE's Beziers may stray from it where they are not exact (rational, or of degree
/// above 3): 1 um, far below any feature of a grasped object.
constexpr double splineTolerance = 1e-6;

/// Lines and arcs waiting to be joined end to end.
struct Loose {
    PathSegment segment;
    bool used = false;
};

/// The pieces' ends in a grid of cells twice the joining tolerance: the pieces with an end within
/// the tolerance of a point are among those of its cell and the eight around it. A chain then
/// grows in time proportional to its length, not to the drawing's pieces (thousands of open
/// pieces took minutes).
class EndIndex {
public:
    explicit EndIndex(double cell) : cell_(cell) {}
    void add(const Eigen::Vector2d& p, std::size_t k) { cells_[key(p)].push_back(k); }
    std::vector<std::size_t> near(const Eigen::Vector2d& p) const
    {
        std::vector<std::size_t> out;
        const auto [x, y] = key(p);
        for (double dx : {-1.0, 0.0, 1.0}) {
            for (double dy : {-1.0, 0.0, 1.0}) {
                if (const auto it = cells_.find({x + dx, y + dy}); it != cells_.end()) {
                    out.insert(out.end(), it->second.begin(), it->second.end());
                }
            }
        }
        return out;
    }

private:
    std::pair<double, double> key(const Eigen::Vector2d& p) const
    {
        return {std::floor(p.x() / cell_), std::floor(p.y() / cell_)};
    }
    struct Hash {
        std::size_t operator()(const std::pair<double, double>& k) const
        {
            return std::hash<double>{}(k.first) * 1000003u ^ std::hash<double>{}(k.second);
        }
    };
    double cell_;
    std::unordered_map<std::pair<double, double>, std::vector<std::size_t>, Hash> cells_;
};

class Collector : public DL_CreationAdapter {
public:
    std::vector<FoundOutline> shapes;
    std::vector<Loose> loose;
    int units = 0;
    double scale = 1.0;
    std::string error;

    void setVariableInt(const std::string& key, int value, int) override
    {
        if (key == "$INSUNITS") {
            units = value;
        }
    }
    void addLine(const DL_LineData& d) override
    {
        finishPending();
        PathSegment s;
        s.from = {d.x1, d.y1};
        s.to = {d.x2, d.y2};
        addLoose(s);
    }
    void addArc(const DL_ArcData& d) override
    {
        finishPending();
        // DXF arcs run counter-clockwise from angle1 to angle2 (degrees).
        double sweep = std::fmod(d.angle2 - d.angle1, 360.0);
        if (sweep <= 0.0) {
            sweep += 360.0;
        }
        const Eigen::Vector2d c(d.cx, d.cy);
        PathSegment s;
        s.kind = PathSegmentKind::Arc;
        s.from = c + d.radius * Eigen::Vector2d(std::cos(d.angle1 * degree), std::sin(d.angle1 * degree));
        s.to = c + d.radius * Eigen::Vector2d(std::cos(d.angle2 * degree), std::sin(d.angle2 * degree));
        s.sweep = sweep * degree;
        addLoose(s);
    }
    void addCircle(const DL_CircleData& d) override
    {
        finishPending();
        FoundOutline f;
        f.shape.kind = OutlineKind::Circle;
        f.shape.radius = d.radius;
        f.shape.placement = {d.cx, d.cy, 0.0};
        f.what = "CIRCLE";
        shapes.push_back(f);
    }
    /// A whole ELLIPSE (its parameters run a full turn) is the exact ellipse, placed at its
    /// centre and turned along its major axis; a part of one is no closed shape.
    void addEllipse(const DL_EllipseData& d) override
    {
        finishPending();
        const double major = std::hypot(d.mx, d.my);
        if (std::abs(std::abs(d.angle2 - d.angle1) - 2.0 * std::numbers::pi) > tolerances::sameAngle ||
            !(major > 0.0)) {
            return;
        }
        FoundOutline f;
        f.shape.kind = OutlineKind::Ellipse;
        f.shape.semiAxisX = major;
        f.shape.semiAxisY = d.ratio * major;
        f.shape.placement = {d.cx, d.cy, std::atan2(d.my, d.mx)};
        f.what = "ELLIPSE";
        shapes.push_back(f);
    }
    void addPolyline(const DL_PolylineData& d) override
    {
        finishPending();
        inPolyline_ = true;
        closed_ = (d.flags & 1) != 0;
        vertices_.clear();
    }
    void addVertex(const DL_VertexData& d) override
    {
        if (inPolyline_ && vertices_.size() >= GraspLimits::maxPathSegments) {
            tooMany("a polyline");
            return;
        }
        if (inPolyline_) {
            vertices_.push_back({Eigen::Vector2d(d.x, d.y), d.bulge});
        }
    }
    void endSequence() override { finishPending(); }
    void addSpline(const DL_SplineData& d) override
    {
        finishPending();
        inSpline_ = true;
        ++splines_;
        spline_ = SplineCurve{};
        spline_.degree = static_cast<int>(d.degree);
        splineClosed_ = (d.flags & 3) != 0;
        fitPoints_ = 0;
    }
    void addControlPoint(const DL_ControlPointData& d) override
    {
        if (inSpline_) {
            spline_.points.emplace_back(d.x, d.y);
            spline_.weights.push_back(d.w);
        }
    }
    void addKnot(const DL_KnotData& d) override
    {
        if (inSpline_) {
            spline_.knots.push_back(d.k);
        }
    }
    void addFitPoint(const DL_FitPointData&) override { ++fitPoints_; }
    void endEntity() override { finishSpline(); }

    void finish()
    {
        finishPending();
        joinLoose();
    }

private:
    /// Past the most segments a path may have the drawing is refused as it is read (a hostile
    /// file of millions of entities would otherwise be held whole).
    void tooMany(const char* what)
    {
        if (error.empty()) {
            error = std::string("has ") + what + " of more than " + std::to_string(GraspLimits::maxPathSegments) +
                    " segments, more than an outline may have";
        }
    }
    void addLoose(const PathSegment& s)
    {
        if (loose.size() >= GraspLimits::maxPathSegments) {
            tooMany("lines and arcs");
            return;
        }
        loose.push_back({s});
    }
    struct Vertex {
        Eigen::Vector2d point;
        double bulge = 0.0;
    };
    bool inPolyline_ = false;
    bool closed_ = false;
    std::vector<Vertex> vertices_;

    void finishPending()
    {
        finishPolyline();
        finishSpline();
    }

    bool inSpline_ = false;
    int splines_ = 0;
    SplineCurve spline_;
    bool splineClosed_ = false;
    int fitPoints_ = 0;

    /// A SPLINE as Beziers (splineSegments): closed, a shape; open, pieces of a LINE and ARC loop.
    void finishSpline()
    {
        if (!inSpline_) {
            return;
        }
        inSpline_ = false;
        const std::string name = "SPLINE " + std::to_string(splines_) + " (counting from 1)";
        if (spline_.points.empty()) {
            if (error.empty()) {
                error = name + ": " +
                        (fitPoints_ > 0 ? "has fit points only, which are not read; save it with its control points"
                                        : "has no control points");
            }
            return;
        }
        // A periodic spline may come without its wrapped points: the first `degree` again.
        const std::size_t p = spline_.degree > 0 ? static_cast<std::size_t>(spline_.degree) : 0;
        if (splineClosed_ && p < spline_.points.size() && spline_.knots.size() == spline_.points.size() + 2 * p + 1) {
            for (std::size_t k = 0; k < p; ++k) {
                spline_.points.push_back(spline_.points[k]);
                spline_.weights.push_back(spline_.weights[k]);
            }
        }
        const double perUnit = metresPerUnit(units) > 0.0 ? metresPerUnit(units) : 1e-3;
        const SplineSegments r = splineSegments(spline_, splineTolerance / (perUnit * scale));
        if (!r.error.empty()) {
            if (error.empty()) {
                error = name + ": " + r.error;
            }
            return;
        }
        double size = 1.0;
        for (const Eigen::Vector2d& q : spline_.points) {
            size = std::max(size, q.cwiseAbs().maxCoeff());
        }
        if ((r.segments.back().to - r.segments.front().from).norm() <= 1e-9 * size) {
            FoundOutline f;
            f.shape.kind = OutlineKind::Path;
            f.shape.path = r.segments;
            f.shape.path.back().to = f.shape.path.front().from;
            f.what = "SPLINE (" + std::to_string(r.segments.size()) + " segments" + (r.exact ? ")" : ", within 1 um)");
            shapes.push_back(f);
            return;
        }
        for (const PathSegment& s : r.segments) {
            addLoose(s);
        }
    }

    void finishPolyline()
    {
        if (!inPolyline_) {
            return;
        }
        inPolyline_ = false;
        const std::size_t n = vertices_.size();
        if (!closed_ || n < 2) {
            return; // an open polyline is no outline
        }
        FoundOutline f;
        f.shape.kind = OutlineKind::Path;
        for (std::size_t k = 0; k < n; ++k) {
            PathSegment s;
            s.from = vertices_[k].point;
            s.to = vertices_[(k + 1) % n].point;
            // A bulge below 1e-9 bows the edge by less than 1e-9 of its length (an arc of a radius
            // beyond 1e8 of it, whose centre rounding cannot place): a line.
            if (std::abs(vertices_[k].bulge) > 1e-9) {
                s.kind = PathSegmentKind::Arc;
                s.sweep = 4.0 * std::atan(vertices_[k].bulge);
            }
            f.shape.path.push_back(s);
        }
        f.what = "POLYLINE (" + std::to_string(n) + " segments)";
        shapes.push_back(f);
    }

    /// Chains of LINEs and ARCs that close: each link found by its end (either way round).
    void joinLoose()
    {
        double size = 0.0;
        for (const Loose& l : loose) {
            size = std::max({size, l.segment.from.cwiseAbs().maxCoeff(), l.segment.to.cwiseAbs().maxCoeff()});
        }
        const double tolerance = tolerances::relativeZero * std::max(size, 1.0);
        EndIndex index(2.0 * tolerance);
        // Many pieces ending at one point make each step look at all of them, and an open chain
        // is tried again from each of its pieces: the work is bounded (a drawing's outline takes
        // a few times its pieces).
        constexpr std::size_t mostExamined = 1'000'000;
        std::size_t examined = 0;
        for (std::size_t k = 0; k < loose.size(); ++k) {
            index.add(loose[k].segment.from, k);
            index.add(loose[k].segment.to, k);
        }
        for (std::size_t start = 0; start < loose.size(); ++start) {
            if (loose[start].used) {
                continue;
            }
            std::vector<PathSegment> chain{loose[start].segment};
            loose[start].used = true;
            std::vector<std::size_t> taken{start};
            bool grew = true;
            while (grew && (chain.back().to - chain.front().from).norm() > tolerance) {
                // The first unused piece (in the drawing's order) with an end at the chain's end.
                const Eigen::Vector2d end = chain.back().to;
                std::size_t next = loose.size();
                const std::vector<std::size_t> candidates = index.near(end);
                examined += candidates.size();
                if (examined > mostExamined) {
                    error =
                        "lines, arcs and open splines: too many ends meet at the same points to join them into loops "
                        "(more than " +
                        std::to_string(mostExamined) + " ends examined)";
                    return;
                }
                for (const std::size_t k : candidates) {
                    const PathSegment& c = loose[k].segment;
                    if (!loose[k].used && k < next &&
                        ((c.to - end).norm() <= tolerance || (c.from - end).norm() <= tolerance)) {
                        next = k;
                    }
                }
                grew = next < loose.size();
                if (grew) {
                    PathSegment s = loose[next].segment;
                    if ((s.to - end).norm() <= tolerance) {
                        s = reversedPath({s}).front();
                    }
                    s.from = end;
                    chain.push_back(s);
                    loose[next].used = true;
                    taken.push_back(next);
                }
            }
            if ((chain.back().to - chain.front().from).norm() <= tolerance) {
                chain.back().to = chain.front().from;
                FoundOutline f;
                f.shape.kind = OutlineKind::Path;
                f.shape.path = chain;
                f.what = "LINE and ARC loop (" + std::to_string(chain.size()) + " segments)";
                shapes.push_back(f);
            } else {
                for (std::size_t k : taken) {
                    loose[k].used = false; // an open chain: its pieces may close with others
                }
                loose[start].used = true;
            }
        }
    }
};

/// Metres per drawing unit for $INSUNITS, or 0 when the code is not a length this reads.
double metresPerUnit(int code)
{
    switch (code) {
    case 0: // unitless: millimetres, as a drawing of a part is
    case 4:
        return 1e-3;
    case 1:
        return 0.0254;
    case 2:
        return 0.3048;
    case 5:
        return 1e-2;
    case 6:
        return 1.0;
    default:
        return 0.0;
    }
}

} // namespace

namespace {

/// The import once dxflib's reader is chosen: `read(dxf, collector)` parses the drawing.
template <typename Read> OutlineImport importWith(const Read& read, const OutlineImportOptions& options)
{
    OutlineImport out;
    if (out.error = outlineScaleProblem(options.scale); !out.error.empty()) {
        return out;
    }
    Collector collector;
    collector.scale = options.scale;
    DL_Dxf dxf;
    if (!read(dxf, collector)) {
        out.error = "not a DXF drawing dxflib can read";
        return out;
    }
    if (!collector.error.empty()) {
        out.error = collector.error;
        return out;
    }
    collector.finish();
    if (!collector.error.empty()) {
        out.error = collector.error;
        return out;
    }
    const double perUnit = metresPerUnit(collector.units);
    if (perUnit == 0.0) {
        out.error = "$INSUNITS: the drawing's units (code " + std::to_string(collector.units) +
                    ") are not inches, feet, mm, cm or m";
        return out;
    }
    return chooseOutline(collector.shapes, perUnit, options,
                         "no closed shape (a closed polyline, a circle, a whole ellipse, or lines and arcs that join "
                         "into a loop)",
                         "INDEX");
}

} // namespace

OutlineImport importDxfOutline(std::istream& drawing, const OutlineImportOptions& options)
{
    // Checked as text first (DxfGroupCheck.h); dxflib then reads the same text.
    const std::string text{std::istreambuf_iterator<char>(drawing), std::istreambuf_iterator<char>()};
    std::istringstream lines(text);
    if (std::string fault = dxfGroupFault(lines); !fault.empty()) {
        OutlineImport out;
        out.error = std::move(fault);
        return out;
    }
    std::istringstream stream(text);
    return importWith([&stream](DL_Dxf& dxf, Collector& c) { return dxf.in(stream, &c); }, options);
}

OutlineImport importDxfOutline(const std::string& file, const OutlineImportOptions& options)
{
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) {
        OutlineImport out;
        out.error = "cannot open \"" + file + "\": no such file";
        return out;
    }
    OutlineImport out;
    std::ifstream lines(file, std::ios::binary);
    out.error = dxfGroupFault(lines);
    if (out.error.empty()) {
        out = importWith([&file](DL_Dxf& dxf, Collector& c) { return dxf.in(file, &c); }, options);
    }
    if (!out.shape && out.error.rfind("line ", 0) == 0) {
        out.error = "\"" + file + "\" " + out.error;
    }
    return out;
}

} // namespace prehensile
