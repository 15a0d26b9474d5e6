// The drawing export (docs/gui.md, "Export Drawing"): the SVG parses (libxml2), and its
// coordinates are the grasp's, in mm with y down, on every shipped example.

#include "export/SvgExport.h"
#include "geometry/Kinematics.h"
#include "geometry/ObjectOutline.h"
#include "io/ProjectFile.h"
#include "mechanics/Analysis.h"
#include "model/PartPath.h"

#include <libxml/parser.h>
#include <libxml/tree.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace prehensile::test {
namespace {

struct Element {
    std::string name;
    std::map<std::string, std::string> attributes;
    std::string text;
};

/// Every element of the document by id (and the root as "svg"); fails the test when it does not parse.
std::map<std::string, Element> parse(const std::string& svg)
{
    std::map<std::string, Element> out;
    xmlDocPtr doc = xmlReadMemory(svg.data(), static_cast<int>(svg.size()), "drawing.svg", nullptr,
                                  XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING);
    EXPECT_NE(doc, nullptr) << "the SVG does not parse";
    if (doc == nullptr) {
        return out;
    }
    std::vector<xmlNodePtr> stack{xmlDocGetRootElement(doc)};
    int texts = 0;
    while (!stack.empty()) {
        xmlNodePtr n = stack.back();
        stack.pop_back();
        if (n->type != XML_ELEMENT_NODE) {
            continue;
        }
        Element e;
        e.name = reinterpret_cast<const char*>(n->name);
        for (xmlAttrPtr a = n->properties; a != nullptr; a = a->next) {
            xmlChar* v = xmlNodeListGetString(doc, a->children, 1);
            e.attributes[reinterpret_cast<const char*>(a->name)] = v != nullptr ? reinterpret_cast<const char*>(v) : "";
            xmlFree(v);
        }
        xmlChar* content = xmlNodeGetContent(n);
        e.text = content != nullptr ? reinterpret_cast<const char*>(content) : "";
        xmlFree(content);
        const std::string id = e.name == "svg"    ? "svg"
                               : e.name == "text" ? "text" + std::to_string(texts++)
                                                  : (e.attributes.count("id") ? e.attributes["id"] : "");
        if (!id.empty()) {
            out[id] = e;
        }
        for (xmlNodePtr c = n->children; c != nullptr; c = c->next) {
            stack.push_back(c);
        }
    }
    xmlFreeDoc(doc);
    return out;
}

/// The points of a path's "M x y L x y ... Z".
std::vector<Eigen::Vector2d> pathPoints(const std::string& d)
{
    std::vector<Eigen::Vector2d> out;
    std::string cleaned = d;
    std::replace_if(
        cleaned.begin(), cleaned.end(), [](char c) { return c == 'M' || c == 'L' || c == 'Z'; }, ' ');
    std::istringstream in(cleaned);
    double x = 0.0, y = 0.0;
    while (in >> x >> y) {
        out.emplace_back(x, y);
    }
    return out;
}

/// mm, y down, from base-frame m.
Eigen::Vector2d drawn(const Eigen::Vector2d& p)
{
    return {1000.0 * p.x(), -1000.0 * p.y()};
}

std::vector<std::pair<std::string, Grasp>> examples()
{
    std::vector<std::pair<std::string, Grasp>> out;
    for (const auto& entry :
         std::filesystem::directory_iterator(std::filesystem::path(PREHENSILE_SOURCE_DIR) / "projects")) {
        if (entry.path().filename().string().ends_with(".grasp.json")) {
            LoadResult r = loadProjectFile(entry.path().string());
            EXPECT_TRUE(r.ok()) << r.error.message;
            if (r.ok()) {
                out.emplace_back(entry.path().filename().string(), std::move(*r.grasp));
            }
        }
    }
    return out;
}

// The numbers are written with 4 decimals of a mm: coordinates agree to 5e-5 mm.
constexpr double writtenMm = 5.1e-5;

TEST(SvgExport, ContactsJointsAndTheOutlineAreWhereTheGraspHasThemInMm)
{
    const auto grasps = examples();
    ASSERT_GE(grasps.size(), 10u);
    for (const auto& [name, grasp] : grasps) {
        SCOPED_TRACE(name);
        const Analysis a = analyze(grasp, AnalysisOptions{.sensitivities = false});
        const std::map<std::string, Element> svg = parse(exportSvg(grasp, a));
        ASSERT_TRUE(svg.count("svg"));
        for (std::size_t i = 0; i < grasp.fingers.size(); ++i) {
            const FingerFrames frames = fingerFrames(grasp.fingers[i]);
            const int fi = static_cast<int>(i);
            for (std::size_t j = 0; j < grasp.fingers[i].joints.size(); ++j) {
                const auto joint = svg.find(jointPath(fi, static_cast<int>(j)) + ".joint");
                ASSERT_NE(joint, svg.end());
                const Eigen::Vector2d at = drawn(frames.joints[j].topRightCorner<2, 1>());
                EXPECT_NEAR(std::stod(joint->second.attributes.at("cx")), at.x(), writtenMm);
                EXPECT_NEAR(std::stod(joint->second.attributes.at("cy")), at.y(), writtenMm);
                // The link's box starts at its joint, as linkBox's first corner (0, -thickness / 2).
                const auto link = svg.find(jointPath(fi, static_cast<int>(j)));
                ASSERT_NE(link, svg.end());
                const std::vector<Eigen::Vector2d> box = pathPoints(link->second.attributes.at("d"));
                ASSERT_EQ(box.size(), 4u);
                const double t = grasp.fingers[i].joints[j].link.thickness;
                const Eigen::Vector2d corner =
                    drawn((frames.joints[j] * Eigen::Vector3d(0.0, -t / 2.0, 1.0)).head<2>());
                EXPECT_NEAR((box[0] - corner).norm(), 0.0, 2.0 * writtenMm);
                for (std::size_t k = 0; k < grasp.fingers[i].joints[j].link.contacts.size(); ++k) {
                    const std::string id = contactPath(fi, static_cast<int>(j), static_cast<int>(k));
                    const auto c = svg.find(id);
                    ASSERT_NE(c, svg.end()) << id;
                    const Eigen::Vector2d p = drawn(frames.linkContacts[j][k].topRightCorner<2, 1>());
                    EXPECT_NEAR(std::stod(c->second.attributes.at("cx")), p.x(), writtenMm);
                    EXPECT_NEAR(std::stod(c->second.attributes.at("cy")), p.y(), writtenMm);
                    // Its normal starts there and points along the link surface's outward normal.
                    const Element& n = svg.at(id + ".normal");
                    const Eigen::Vector2d from(std::stod(n.attributes.at("x1")), std::stod(n.attributes.at("y1")));
                    const Eigen::Vector2d to(std::stod(n.attributes.at("x2")), std::stod(n.attributes.at("y2")));
                    const Eigen::Vector2d normal = frames.linkContacts[j][k].topLeftCorner<2, 1>();
                    EXPECT_NEAR((from - p).norm(), 0.0, 2.0 * writtenMm);
                    EXPECT_NEAR((to - from).normalized().dot(Eigen::Vector2d(normal.x(), -normal.y())), 1.0, 1e-6);
                }
            }
        }
        const ObjectOutline outline(grasp);
        if (!outline.empty()) {
            // Every vertex of the drawn outline lies on the outline (tessellation 1e-6 m, written to 5e-5 mm).
            const std::vector<Eigen::Vector2d> points = pathPoints(svg.at("object").attributes.at("d"));
            ASSERT_GE(points.size(), 8u);
            for (const Eigen::Vector2d& p : points) {
                EXPECT_LT(std::abs(outline.signedDistance(Eigen::Vector2d(p.x() / 1000.0, -p.y() / 1000.0))), 1e-7);
            }
        }
    }
}

TEST(SvgExport, IsToScaleAndItsLegendGivesTheVerdictAndRoundedEigenvalues)
{
    LoadResult r = loadProjectFile(std::string(PREHENSILE_SOURCE_DIR) + "/projects/paper-example.grasp.json");
    ASSERT_TRUE(r.ok());
    const Analysis a = analyze(*r.grasp, AnalysisOptions{.sensitivities = false});
    const std::map<std::string, Element> svg = parse(exportSvg(*r.grasp, a));
    const Element& root = svg.at("svg");
    // width and height in mm equal the viewBox's extent, so one user unit is one mm.
    std::istringstream box(root.attributes.at("viewBox"));
    double x = 0, y = 0, w = 0, h = 0;
    box >> x >> y >> w >> h;
    EXPECT_EQ(root.attributes.at("width"), svg.at("svg").attributes.at("width"));
    EXPECT_NEAR(std::stod(root.attributes.at("width")), w, 1e-9);
    EXPECT_NEAR(std::stod(root.attributes.at("height")), h, 1e-9);
    EXPECT_TRUE(root.attributes.at("width").ends_with("mm"));
    std::string legend;
    for (int i = 0; svg.count("text" + std::to_string(i)); ++i) {
        legend += svg.at("text" + std::to_string(i)).text + "\n";
    }
    EXPECT_NE(legend.find("verdict: stable"), std::string::npos) << legend;
    EXPECT_NE(legend.find("0.006433, 620.7, 630.1"), std::string::npos) << legend;
    SvgOptions none;
    none.legend = false;
    EXPECT_EQ(parse(exportSvg(*r.grasp, a, none)).count("text0"), 0u);
}

} // namespace
} // namespace prehensile::test
