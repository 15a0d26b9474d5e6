#include "collision/LayoutFindingFormat.h"

#include "model/EnumNames.h"

#include <nlohmann/json.hpp>

namespace prehensile {

namespace {

int countOf(const std::vector<LayoutFinding>& findings, FindingSeverity s)
{
    int n = 0;
    for (const LayoutFinding& f : findings) {
        n += f.severity == s ? 1 : 0;
    }
    return n;
}

std::string plural(int n, const char* one, const char* many)
{
    return std::to_string(n) + " " + (n == 1 ? one : many);
}

} // namespace

const char* findingValueUnit(FindingKind kind)
{
    static constexpr EnumName<FindingKind> names[] = {{FindingKind::LinkObjectPenetration, "m"},
                                                      {FindingKind::LinkLinkOverlap, "m"},
                                                      {FindingKind::ContactGap, "m"},
                                                      {FindingKind::BeyondLinkEnds, "m"},
                                                      {FindingKind::BaseOffPalm, "m"},
                                                      {FindingKind::NormalMismatch, "rad"},
                                                      {FindingKind::CurvatureSum, "1/m"},
                                                      {FindingKind::CurvatureMismatch, "1/m"},
                                                      {FindingKind::JointOutsideLimits, "rad"},
                                                      {FindingKind::ChecksSkipped, ""}};
    return nameOf(names, kind, "");
}

std::string layoutFindingsToText(const std::vector<LayoutFinding>& findings)
{
    std::string out;
    for (const LayoutFinding& f : findings) {
        out += std::string(severityName(f.severity)) + ": " + f.message + "\n";
    }
    out += plural(countOf(findings, FindingSeverity::Error), "error", "errors") + ", " +
           plural(countOf(findings, FindingSeverity::Warning), "warning", "warnings") + ", " +
           std::to_string(countOf(findings, FindingSeverity::Info)) + " info\n";
    return out;
}

std::string layoutFindingsToJson(const std::vector<LayoutFinding>& findings)
{
    nlohmann::ordered_json list = nlohmann::ordered_json::array();
    for (const LayoutFinding& f : findings) {
        nlohmann::ordered_json parts = nlohmann::ordered_json::array();
        for (const LayoutPart& p : f.parts) {
            nlohmann::ordered_json part;
            part["kind"] = partKindName(p.kind);
            part["path"] = partPath(p);
            if (p.kind != LayoutPart::Kind::Object) {
                part["finger"] = p.finger;
            }
            if (p.kind == LayoutPart::Kind::Link || p.kind == LayoutPart::Kind::Contact) {
                part["joint"] = p.joint;
            }
            if (p.kind == LayoutPart::Kind::Contact) {
                part["contact"] = p.contact;
            }
            parts.push_back(part);
        }
        nlohmann::ordered_json j;
        j["severity"] = severityName(f.severity);
        j["kind"] = findingKindName(f.kind);
        j["parts"] = parts;
        j["place"] = {f.place.x(), f.place.y()};
        j["value"] = f.value;
        j["unit"] = f.unit != nullptr ? f.unit : findingValueUnit(f.kind);
        j["message"] = f.message;
        list.push_back(j);
    }
    nlohmann::ordered_json root;
    root["errors"] = countOf(findings, FindingSeverity::Error);
    root["warnings"] = countOf(findings, FindingSeverity::Warning);
    root["infos"] = countOf(findings, FindingSeverity::Info);
    root["findings"] = list;
    return root.dump(2) + "\n";
}

} // namespace prehensile
