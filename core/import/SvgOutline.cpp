#include "import/SvgOutline.h"

#include "import/SvgUnits.h"
#include "model/Grasp.h"
#include "model/Validation.h"

#include <libxml/parser.h>
#include <libxml/tree.h>
// SVG++'s libxml2 policy needs libxml2's headers first.
#include <svgpp/policy/xml/libxml2.hpp>
#include <svgpp/svgpp.hpp>
#include <svgpp/utility/arc_endpoint_to_center.hpp>

#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <numbers>
#include <sstream>

namespace prehensile {

namespace {

namespace tag = svgpp::tag;

/// The most segments the whole drawing may hold, over all its elements (a hostile file of
/// millions of small paths is refused as it is read rather than held).
constexpr std::size_t maxDrawingSegments = 16 * GraspLimits::maxPathSegments;

/// An affine map of the plane: p -> linear p + offset.
struct Affine {
    Eigen::Matrix2d linear = Eigen::Matrix2d::Identity();
    Eigen::Vector2d offset = Eigen::Vector2d::Zero();
    Eigen::Vector2d operator()(const Eigen::Vector2d& p) const { return linear * p + offset; }
    Affine then(const Affine& inner) const { return {linear * inner.linear, linear * inner.offset + offset}; }
};

/// One path command in the element's user space, as SVG++ gives it (absolute; H, V, S, T and Q
/// already made L and C).
struct Command {
    enum Kind { Move, Line, Cubic, Arc, Close } kind = Move;
    Eigen::Vector2d c1 = Eigen::Vector2d::Zero();
    Eigen::Vector2d c2 = Eigen::Vector2d::Zero();
    Eigen::Vector2d to = Eigen::Vector2d::Zero();
    double rx = 0.0, ry = 0.0, rotation = 0.0; ///< arc: radii and x-axis rotation (deg)
    bool large = false, sweep = false;
};

/// An element being read: its geometry is resolved when it ends, once its id and transform are
/// known whatever the order of its attributes.
struct Element {
    std::string tag;
    std::string id;
    Affine toObject;
    std::vector<Command> commands;
    bool conic = false; ///< circle or ellipse: centre and radii below
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    double rx = 0.0, ry = 0.0;
};

std::string quoted(const std::string& id)
{
    return id.empty() ? std::string() : " \"" + id + "\"";
}

/// Cubic Beziers of at most an eighth of a turn along the ellipse `map(unit circle)` from angle
/// a through sweep, ending exactly on `from` and `to`. Each is the affine image of the circle's
/// Bezier with handles 4/3 tan(delta/4), whose radial error is at most 4.3e-6 of the radius at
/// delta = pi/4, so the ellipse's is at most 4.3e-6 of its larger semi-axis.
void appendEllipticalBeziers(std::vector<PathSegment>& out, const Affine& map, double a, double sweep,
                             const Eigen::Vector2d& from, const Eigen::Vector2d& to)
{
    const int n = std::max(1, static_cast<int>(std::ceil(std::abs(sweep) / (0.25 * std::numbers::pi) - 1e-12)));
    const double delta = sweep / n;
    const double k = 4.0 / 3.0 * std::tan(0.25 * delta);
    for (int i = 0; i < n; ++i) {
        const double t0 = a + i * delta;
        const double t1 = t0 + delta;
        const Eigen::Vector2d u0(std::cos(t0), std::sin(t0));
        const Eigen::Vector2d u1(std::cos(t1), std::sin(t1));
        PathSegment s;
        s.kind = PathSegmentKind::Bezier;
        s.from = i == 0 ? from : out.back().to;
        s.to = i + 1 == n ? to : map(u1);
        s.control1 = map(u0 + k * Eigen::Vector2d(-u0.y(), u0.x()));
        s.control2 = map(u1 - k * Eigen::Vector2d(-u1.y(), u1.x()));
        out.push_back(s);
    }
}

/// The SVG arc command from `p0` as segments in the object frame: a circular arc when the
/// ellipse stays a circle through `m`, else cubic Beziers; nothing when it ends where it starts
/// and a line when a radius is 0 (SVG 1.1, F.6.2).
void appendArc(std::vector<PathSegment>& out, const Affine& m, const Eigen::Vector2d& p0, const Command& c)
{
    if (p0 == c.to) {
        return;
    }
    double rx = std::abs(c.rx);
    double ry = std::abs(c.ry);
    if (rx == 0.0 || ry == 0.0) {
        out.push_back({PathSegmentKind::Line, m(p0), m(c.to)});
        return;
    }
    const double phi = c.rotation * std::numbers::pi / 180.0;
    double cx = 0.0, cy = 0.0, t1 = 0.0, t2 = 0.0;
    svgpp::arc_endpoint_to_center(p0.x(), p0.y(), c.to.x(), c.to.y(), rx, ry, phi, c.large, c.sweep, cx, cy, t1, t2);
    double sweep = t2 - t1;
    if (c.sweep && sweep < 0.0) {
        sweep += 2.0 * std::numbers::pi;
    } else if (!c.sweep && sweep > 0.0) {
        sweep -= 2.0 * std::numbers::pi;
    }
    const Eigen::Matrix2d axes = m.linear * Eigen::Rotation2D<double>(phi).toRotationMatrix() *
                                 Eigen::Vector2d(rx, ry).asDiagonal().toDenseMatrix();
    const Eigen::Matrix2d gram = axes.transpose() * axes;
    const double size = gram.trace();
    if (std::abs(gram(0, 0) - gram(1, 1)) <= 1e-12 * size && std::abs(gram(0, 1)) <= 1e-12 * size) {
        PathSegment s;
        s.kind = PathSegmentKind::Arc;
        s.from = m(p0);
        s.to = m(c.to);
        s.sweep = axes.determinant() > 0.0 ? sweep : -sweep;
        out.push_back(s);
        return;
    }
    const Affine ellipse{axes, m(Eigen::Vector2d(cx, cy))};
    appendEllipticalBeziers(out, ellipse, t1, sweep, m(p0), m(c.to));
}

/// What SVG++ reports, gathered into the closed shapes of the drawing (document_traversal's
/// context; the same object for every element, which on_enter_element/on_exit_element nest).
class Reader {
public:
    using length_factory_type = const SvgLengthFactory;

    Reader(const Affine& root, const SvgLengthFactory& lengths) : root_(root), lengths_(lengths) {}

    std::vector<FoundOutline> shapes;
    std::string openNote; ///< the first open subpath, for the message when nothing closes

    const SvgLengthFactory& length_factory() const { return lengths_; }

    void on_enter_element(tag::element::svg) { enter("svg"); }
    void on_enter_element(tag::element::g) { enter("g"); }
    void on_enter_element(tag::element::path) { enter("path"); }
    void on_enter_element(tag::element::rect) { enter("rect"); }
    void on_enter_element(tag::element::circle) { enter("circle"); }
    void on_enter_element(tag::element::ellipse) { enter("ellipse"); }
    void on_enter_element(tag::element::polygon) { enter("polygon"); }
    void on_enter_element(tag::element::polyline) { enter("polyline"); }
    void on_exit_element()
    {
        resolve(stack_.back());
        stack_.pop_back();
    }

    void set(tag::attribute::id, const boost::iterator_range<const char*>& value)
    {
        stack_.back().id.assign(value.begin(), std::min(value.end(), value.begin() + GraspLimits::maxNameBytes));
    }
    void transform_matrix(const boost::array<double, 6>& m)
    {
        for (double v : m) {
            if (!std::isfinite(v)) {
                throw SvgRefusal("transform: a number that is not finite");
            }
        }
        Affine own;
        own.linear << m[0], m[2], m[1], m[3];
        own.offset << m[4], m[5];
        if (!(std::abs(own.linear.determinant()) > 0.0)) {
            throw SvgRefusal("transform: flattens the drawing (its determinant is 0)");
        }
        const Affine composed = stack_.back().toObject.then(own);
        if (!composed.linear.allFinite() || !composed.offset.allFinite() ||
            !(std::abs(composed.linear.determinant()) > 0.0)) {
            throw SvgRefusal("transform: with the transforms around it, it leaves the range of numbers");
        }
        stack_.back().toObject = composed;
    }

    void path_move_to(double x, double y, tag::coordinate::absolute) { add({Command::Move, {}, {}, point(x, y)}); }
    void path_line_to(double x, double y, tag::coordinate::absolute) { add({Command::Line, {}, {}, point(x, y)}); }
    void path_cubic_bezier_to(double x1, double y1, double x2, double y2, double x, double y, tag::coordinate::absolute)
    {
        add({Command::Cubic, point(x1, y1), point(x2, y2), point(x, y)});
    }
    void path_elliptical_arc_to(double rx, double ry, double rotation, bool large, bool sweep, double x, double y,
                                tag::coordinate::absolute)
    {
        Command c{Command::Arc, {}, {}, point(x, y)};
        c.rx = finite(rx);
        c.ry = finite(ry);
        c.rotation = finite(rotation);
        c.large = large;
        c.sweep = sweep;
        add(c);
    }
    void path_close_subpath() { add({Command::Close}); }
    void path_exit() {}

    void set_circle(double cx, double cy, double r) { set_ellipse(cx, cy, r, r); }
    void set_ellipse(double cx, double cy, double rx, double ry)
    {
        Element& e = stack_.back();
        e.conic = true;
        e.centre = point(cx, cy);
        e.rx = finite(rx);
        e.ry = finite(ry);
    }

private:
    struct Open {
        std::vector<PathSegment> segments;
        Eigen::Vector2d start = Eigen::Vector2d::Zero(); ///< user space
        Eigen::Vector2d at = Eigen::Vector2d::Zero();    ///< user space
        int number = 0;
    };

    void enter(const char* name)
    {
        Element e;
        e.tag = name;
        e.toObject = stack_.empty() ? root_ : stack_.back().toObject;
        stack_.push_back(std::move(e));
    }
    static double finite(double v)
    {
        if (!std::isfinite(v)) {
            throw SvgRefusal("a coordinate that is not a finite number");
        }
        return v;
    }
    static Eigen::Vector2d point(double x, double y) { return {finite(x), finite(y)}; }
    void add(const Command& c)
    {
        Element& e = stack_.back();
        if (e.commands.size() >= GraspLimits::maxPathSegments || ++segments_ > maxDrawingSegments) {
            throw SvgRefusal(e.commands.size() >= GraspLimits::maxPathSegments
                                 ? "holds more than " + std::to_string(GraspLimits::maxPathSegments) +
                                       " segments, more than an outline may have"
                                 : "the drawing holds more than " + std::to_string(maxDrawingSegments) + " segments");
        }
        e.commands.push_back(c);
    }

    void resolve(const Element& e)
    {
        if (e.conic) {
            resolveConic(e);
            return;
        }
        Open sub;
        int subpaths = 0;
        std::vector<std::pair<std::vector<PathSegment>, int>> closed;
        const auto finish = [&](bool z) {
            if (sub.segments.empty()) {
                return;
            }
            const double size = std::max({1.0, sub.start.cwiseAbs().maxCoeff(), sub.at.cwiseAbs().maxCoeff()});
            if (z || (sub.at - sub.start).norm() <= 1e-9 * size) {
                sub.segments.back().to = sub.segments.front().from;
                closed.emplace_back(std::move(sub.segments), sub.number);
            } else if (openNote.empty()) {
                openNote = "<" + e.tag + quoted(e.id) + "> subpath " + std::to_string(sub.number) +
                           " is open: it ends " +
                           formatRounded((e.toObject(sub.at) - e.toObject(sub.start)).norm() * 1e3) +
                           " mm from where it starts";
            }
            sub.segments.clear();
        };
        bool inSubpath = false;
        for (const Command& c : e.commands) {
            if (c.kind == Command::Move) {
                finish(false);
                sub.start = sub.at = c.to;
                sub.number = ++subpaths;
                inSubpath = true;
                continue;
            }
            if (!inSubpath) { // a drawing command after Z without M starts where Z ended
                sub.start = sub.at;
                sub.number = ++subpaths;
                inSubpath = true;
            }
            const Eigen::Vector2d from = sub.at;
            switch (c.kind) {
            case Command::Line:
                sub.segments.push_back({PathSegmentKind::Line, e.toObject(from), e.toObject(c.to)});
                break;
            case Command::Cubic: {
                PathSegment s{PathSegmentKind::Bezier, e.toObject(from), e.toObject(c.to)};
                s.control1 = e.toObject(c.c1);
                s.control2 = e.toObject(c.c2);
                sub.segments.push_back(s);
                break;
            }
            case Command::Arc:
                appendArc(sub.segments, e.toObject, from, c);
                break;
            case Command::Close:
                if (sub.at != sub.start) {
                    sub.segments.push_back({PathSegmentKind::Line, e.toObject(sub.at), e.toObject(sub.start)});
                }
                finish(true);
                sub.at = sub.start;
                inSubpath = false;
                continue;
            case Command::Move:
                break;
            }
            sub.at = c.to;
        }
        finish(false);
        for (auto& [segments, number] : closed) {
            FoundOutline f;
            f.id = e.id;
            f.what = e.tag + quoted(e.id) + (subpaths > 1 ? ", subpath " + std::to_string(number) : std::string()) +
                     " (" + std::to_string(segments.size()) + " segments)";
            f.shape.kind = OutlineKind::Path;
            f.shape.path = std::move(segments);
            keep(std::move(f));
        }
    }

    /// A circle or ellipse through the element's map is an exact ellipse, whose semi-axes are the
    /// singular values of linear * diag(rx, ry), along the left singular vectors; a circle where
    /// they agree to 1e-12.
    void resolveConic(const Element& e)
    {
        const Eigen::Matrix2d axes = e.toObject.linear * Eigen::Vector2d(e.rx, e.ry).asDiagonal().toDenseMatrix();
        const Eigen::JacobiSVD<Eigen::Matrix2d> svd(axes, Eigen::ComputeFullU);
        const Eigen::Vector2d sigma = svd.singularValues();
        const Eigen::Vector2d centre = e.toObject(e.centre);
        FoundOutline f;
        f.id = e.id;
        f.what = e.tag + quoted(e.id);
        if (sigma(0) - sigma(1) <= 1e-12 * sigma(0)) {
            f.shape.kind = OutlineKind::Circle;
            f.shape.radius = 0.5 * (sigma(0) + sigma(1));
            f.shape.placement = {centre.x(), centre.y(), 0.0};
        } else {
            f.shape.kind = OutlineKind::Ellipse;
            f.shape.semiAxisX = sigma(0);
            f.shape.semiAxisY = sigma(1);
            double theta = std::atan2(svd.matrixU()(1, 0), svd.matrixU()(0, 0));
            if (theta > 0.5 * std::numbers::pi) {
                theta -= std::numbers::pi;
            } else if (theta <= -0.5 * std::numbers::pi) {
                theta += std::numbers::pi;
            }
            f.shape.placement = {centre.x(), centre.y(), theta};
        }
        keep(std::move(f));
    }

    void keep(FoundOutline f)
    {
        bool finite = std::isfinite(f.shape.radius) && std::isfinite(f.shape.semiAxisX) &&
                      std::isfinite(f.shape.semiAxisY) && std::isfinite(f.shape.placement.x) &&
                      std::isfinite(f.shape.placement.y) && std::isfinite(f.shape.placement.theta);
        for (const PathSegment& p : f.shape.path) {
            finite = finite && p.from.allFinite() && p.to.allFinite() && p.control1.allFinite() &&
                     p.control2.allFinite() && std::isfinite(p.sweep);
        }
        if (!finite) {
            throw SvgRefusal("its coordinates, in metres, leave the range of numbers");
        }
        if (shapes.size() >= GraspLimits::maxPathSegments) {
            throw SvgRefusal("the drawing holds more than " + std::to_string(GraspLimits::maxPathSegments) +
                             " closed shapes");
        }
        shapes.push_back(std::move(f));
    }

    Affine root_;
    const SvgLengthFactory& lengths_;
    std::vector<Element> stack_;
    std::size_t segments_ = 0;
};

/// Circles and ellipses give their attributes to set_circle/set_ellipse; rectangles, polygons
/// and polylines come as path commands.
struct ShapesPolicy {
    using convert_to_path = boost::mpl::set<tag::element::rect, tag::element::polyline, tag::element::polygon>::type;
    using collect_attributes = boost::mpl::set<tag::element::circle, tag::element::ellipse>::type;
    static const bool convert_only_rounded_rect_to_path = false;
};

/// Absolute commands only, H/V as L, S/T/Q as C (a quadratic raised to a cubic is exact); arcs
/// as they come, resolved in Reader.
struct PathPolicy {
    static const bool absolute_coordinates_only = true;
    static const bool no_ortho_line_to = true;
    static const bool no_quadratic_bezier_shorthand = true;
    static const bool no_cubic_bezier_shorthand = true;
    static const bool quadratic_bezier_as_cubic = true;
    static const bool arc_as_cubic_bezier = false;
};

/// SVG++'s errors, except that elements and attributes it does not know (an editor's own, a
/// <script> where a shape is expected) are passed over: they draw nothing this reads.
struct ErrorPolicy : svgpp::policy::error::raise_exception<Reader> {
    template <class XMLElement, class Name> static bool unknown_element(const Reader&, const XMLElement&, const Name&)
    {
        return true;
    }
    template <class XMLElement> static bool unexpected_element(const Reader&, const XMLElement&) { return true; }
    template <class XMLAttribute, class Name, class Source>
    static bool unknown_attribute(const Reader&, const XMLAttribute&, const Name&, Source)
    {
        return true;
    }
    template <class XMLAttribute, class Name>
    static bool unknown_attribute(const Reader&, const XMLAttribute&, const Name&,
                                  BOOST_SCOPED_ENUM(svgpp::detail::namespace_id), tag::source::attribute)
    {
        return true;
    }
};

using ProcessedElements =
    boost::mpl::set<tag::element::svg, tag::element::g, tag::element::path, tag::element::rect, tag::element::circle,
                    tag::element::ellipse, tag::element::polygon, tag::element::polyline>::type;

using ProcessedAttributes = boost::mpl::fold<svgpp::traits::shapes_attributes_by_element,
                                             boost::mpl::set<tag::attribute::transform, tag::attribute::id>::type,
                                             boost::mpl::insert<boost::mpl::_1, boost::mpl::_2>>::type;

using Traversal = svgpp::document_traversal<
    svgpp::processed_elements<ProcessedElements>, svgpp::processed_attributes<ProcessedAttributes>,
    svgpp::basic_shapes_policy<ShapesPolicy>, svgpp::path_policy<PathPolicy>,
    svgpp::length_policy<svgpp::policy::length::forward_to_method<Reader>>, svgpp::error_policy<ErrorPolicy>>;

/// "line 12: <path id="outer">: " for the element an error arose in.
std::string where(const boost::exception& e)
{
    const xmlNode* const* node = boost::get_error_info<boost::error_info<tag::error_info::xml_element, xmlNode*>>(e);
    if (node == nullptr || *node == nullptr) {
        return {};
    }
    std::string id;
    if (xmlChar* value = xmlGetProp(*node, reinterpret_cast<const xmlChar*>("id"))) {
        id = reinterpret_cast<const char*>(value);
        xmlFree(value);
    }
    return "line " + std::to_string(xmlGetLineNo(*node)) + ": <" + reinterpret_cast<const char*>((*node)->name) +
           (id.empty() ? std::string() : " id=\"" + id.substr(0, 64) + "\"") + ">: ";
}

/// The words for an attribute SVG++ could not read.
std::string invalidValue(const svgpp::invalid_value_error<char>& e)
{
    std::string value = e.value();
    if (value.size() > 48) {
        value = value.substr(0, 48) + "...";
    }
    return e.name() + ": cannot read \"" + value + "\"";
}

/// The first <svg> inside the root, whose own viewport this import does not read.
const xmlNode* nestedViewport(const xmlNode* node)
{
    for (const xmlNode* child = node->children; child != nullptr; child = child->next) {
        if (child->type != XML_ELEMENT_NODE) {
            continue;
        }
        if (std::string(reinterpret_cast<const char*>(child->name)) == "svg") {
            return child;
        }
        if (const xmlNode* found = nestedViewport(child)) {
            return found;
        }
    }
    return nullptr;
}

/// libxml2 reports some faults (bytes its encoding converter cannot read) through its generic
/// handler, which prints to stderr whatever the parser's options; the import's message says them.
/// Silenced while a drawing is parsed, the handler before put back after.
void silent(void*, const char*, ...) {}

class QuietLibxml {
public:
    QuietLibxml() : handler_(xmlGenericError), context_(xmlGenericErrorContext)
    {
        xmlSetGenericErrorFunc(nullptr, silent);
    }
    ~QuietLibxml() { xmlSetGenericErrorFunc(context_, handler_); }
    QuietLibxml(const QuietLibxml&) = delete;
    QuietLibxml& operator=(const QuietLibxml&) = delete;

private:
    xmlGenericErrorFunc handler_;
    void* context_;
};

struct DocumentDeleter {
    void operator()(xmlDoc* d) const { xmlFreeDoc(d); }
};
struct ParserDeleter {
    void operator()(xmlParserCtxt* c) const { xmlFreeParserCtxt(c); }
};

} // namespace

OutlineImport importSvgOutlineText(const std::string& text, const OutlineImportOptions& options)
{
    OutlineImport out;
    if (out.error = outlineScaleProblem(options.scale); !out.error.empty()) {
        return out;
    }
    if (text.size() > maxSvgBytes) {
        out.error = "the drawing is " + std::to_string(text.size() >> 20) + " MB, more than the " +
                    std::to_string(maxSvgBytes >> 20) + " MB an outline drawing may be";
        return out;
    }
    xmlInitParser();
    const QuietLibxml quiet;
    const std::unique_ptr<xmlParserCtxt, ParserDeleter> parser(xmlNewParserCtxt());
    // No network, no entity substitution (an entity bomb stays unexpanded), line numbers past
    // 65535, and libxml2's own limits of depth (256) and text (10 MB a node) kept.
    const std::unique_ptr<xmlDoc, DocumentDeleter> document(
        parser ? xmlCtxtReadMemory(parser.get(), text.data(), static_cast<int>(text.size()), nullptr, nullptr,
                                   XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING | XML_PARSE_BIG_LINES)
               : nullptr);
    if (!document) {
        const xmlError* e = parser ? xmlCtxtGetLastError(parser.get()) : nullptr;
        std::string message = e != nullptr && e->message != nullptr ? e->message : "unreadable";
        while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) {
            message.pop_back();
        }
        out.error = "line " + std::to_string(e != nullptr ? e->line : 0) + ": not well-formed XML: " + message;
        return out;
    }
    if (document->intSubset != nullptr && document->intSubset->entities != nullptr) {
        out.error = "the drawing declares entities (<!ENTITY ...>), which are not read";
        return out;
    }
    xmlNode* root = xmlDocGetRootElement(document.get());
    if (root == nullptr || std::string(reinterpret_cast<const char*>(root->name)) != "svg") {
        out.error = "not an SVG drawing: the root element is <" +
                    (root ? std::string(reinterpret_cast<const char*>(root->name)) : std::string()) + ">, not <svg>";
        return out;
    }
    if (const xmlNode* inner = nestedViewport(root)) {
        out.error = "line " + std::to_string(xmlGetLineNo(inner)) +
                    ": <svg>: a nested <svg> viewport is not read; draw the shape in the outer one";
        return out;
    }
    const SvgViewport viewport = readSvgViewport(root);
    if (!viewport.error.empty()) {
        out.error = "line " + std::to_string(xmlGetLineNo(root)) + ": <svg>: " + viewport.error;
        return out;
    }
    Affine toObject;
    toObject.linear << viewport.metresPerUnitX, 0.0, 0.0, -viewport.metresPerUnitY;
    const SvgLengthFactory lengths(1e-3 / viewport.metresPerUnitX);
    Reader reader(toObject, lengths);
    try {
        Traversal::load_document(root, reader);
    } catch (const svgpp::invalid_value_error<char>& e) {
        out.error = where(e) + invalidValue(e);
        return out;
    } catch (const svgpp::exception_base& e) {
        out.error = where(e) + e.what();
        return out;
    } catch (const std::exception& e) {
        out.error = std::string("cannot read the drawing: ") + e.what();
        return out;
    }
    std::string none = "no closed shape (a closed path, a rect, a circle, an ellipse, a polygon, or a polyline that "
                       "ends where it starts)";
    if (!reader.openNote.empty()) {
        none += "; " + reader.openNote;
    }
    return chooseOutline(reader.shapes, 1.0, options, none, "ID|INDEX");
}

OutlineImport importSvgOutline(const std::string& file, const OutlineImportOptions& options)
{
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) {
        OutlineImport out;
        out.error = "cannot open \"" + file + "\": no such file";
        return out;
    }
    if (const std::uintmax_t size = std::filesystem::file_size(file, ec); !ec && size > maxSvgBytes) {
        OutlineImport out;
        out.error = "the drawing is " + std::to_string(size >> 20) + " MB, more than the " +
                    std::to_string(maxSvgBytes >> 20) + " MB an outline drawing may be";
        return out;
    }
    std::ifstream in(file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    if (!in && !in.eof()) {
        OutlineImport out;
        out.error = "cannot read \"" + file + "\"";
        return out;
    }
    return importSvgOutlineText(text.str(), options);
}

} // namespace prehensile
