#include "presentation/AnalysisFormat.h"

#include "mechanics/FirstOrderMotion.h"
#include "model/Grasp.h"
#include "quality/GraspHints.h"

#include <QObject>
#include <QRegularExpression>
#include <QStringList>
#include <algorithm>
#include <cmath>

namespace prehensile::widgets {

QString AnalysisFormat::number(double value, double scale)
{
    if (std::isinf(value)) { // an eigenvalue of a direction rigid surfaces immobilise at first order
        return value > 0.0 ? QStringLiteral("∞") : QStringLiteral("−∞");
    }
    if (value == 0.0 || std::abs(value) <= 1e-12 * std::abs(scale)) {
        return QStringLiteral("0");
    }
    return QString::number(value, 'g', 6);
}

QString AnalysisFormat::unitComponent(double value)
{
    const QString shown = QString::number(value, 'f', 4);
    return shown == QStringLiteral("-0.0000") ? QStringLiteral("0.0000") : shown;
}

QString AnalysisFormat::stiffnessUnit(int row, int column)
{
    const int rotations = (row == 2 ? 1 : 0) + (column == 2 ? 1 : 0);
    return rotations == 0 ? QStringLiteral("N/m") : rotations == 1 ? QStringLiteral("N/rad") : QStringLiteral("Nm/rad");
}

QString AnalysisFormat::eigenvalueUnit(const Eigen::Vector3d& v)
{
    return std::abs(v.z()) > std::hypot(v.x(), v.y()) ? QStringLiteral("Nm/rad") : QStringLiteral("N/m");
}

QString AnalysisFormat::verdictTitle(Verdict verdict)
{
    switch (verdict) {
    case Verdict::Stable:
        return QObject::tr("Stable");
    case Verdict::Marginal:
        return QObject::tr("Marginal");
    case Verdict::Unstable:
        return QObject::tr("Unstable");
    case Verdict::NotInEquilibrium:
        return QObject::tr("Not in equilibrium");
    case Verdict::Unresolved:
        return QObject::tr("Unresolved: too few digits");
    case Verdict::Degenerate:
        return QObject::tr("No analysis");
    }
    return {};
}

QColor AnalysisFormat::verdictColour(Verdict verdict)
{
    switch (verdict) {
    case Verdict::Stable:
        return {0x2e, 0x9e, 0x5b};
    case Verdict::Marginal:
        return {0xc8, 0x8a, 0x04};
    case Verdict::Unstable:
        return {0xd6, 0x3a, 0x3a};
    case Verdict::NotInEquilibrium:
    case Verdict::Unresolved:
        return {0xc9, 0x6a, 0x12};
    case Verdict::Degenerate:
        return {0x6b, 0x72, 0x80};
    }
    return {};
}

AnalysisFormat::ShownVerdict AnalysisFormat::shownVerdict(Verdict verdict, const LayoutSummary& layout)
{
    ShownVerdict shown;
    if (layout.errors > 0) {
        shown.layoutInvalid = true;
        shown.title = layout.errors == 1 ? QObject::tr("Layout invalid: 1 error")
                                         : QObject::tr("Layout invalid: %1 errors").arg(layout.errors);
        shown.detail =
            QObject::tr("mechanically %1, for a grasp that cannot exist as drawn").arg(verdictTitle(verdict).toLower());
        shown.colour = layoutInvalidColour();
        return shown;
    }
    shown.title = verdictTitle(verdict);
    shown.colour = verdictColour(verdict);
    return shown;
}

namespace {

/// QString::number's 'g' without its exponent padding: "1e9", "2.5e-5" (not "1e+09", "2.5e-05").
QString compact(double value, int digits)
{
    QString s = QString::number(value, 'g', digits);
    const qsizetype e = s.indexOf(QLatin1Char('e'));
    if (e < 0) {
        return s;
    }
    QString exponent = s.mid(e + 1);
    const bool negative = exponent.startsWith(QLatin1Char('-'));
    exponent.remove(QLatin1Char('+')).remove(QLatin1Char('-'));
    while (exponent.size() > 1 && exponent.startsWith(QLatin1Char('0'))) {
        exponent.remove(0, 1);
    }
    return s.left(e + 1) + (negative ? QStringLiteral("-") : QString()) + exponent;
}

/// Significant digits written in a decimal number ("1.2066299999999996": 17, "0.005": 1).
int writtenDigits(const QString& number)
{
    QString mantissa = number.section(QLatin1Char('e'), 0, 0, QString::SectionCaseInsensitiveSeps);
    mantissa.remove(QLatin1Char('-')).remove(QLatin1Char('.'));
    while (mantissa.startsWith(QLatin1Char('0'))) {
        mantissa.remove(0, 1);
    }
    return static_cast<int>(mantissa.size());
}

/// A number in a sentence (not part of a name such as "kappa_o2" or an index "[0]").
const QString numberPattern = QStringLiteral(R"((?<![\w.\[])(-?\d+(?:\.\d+)?(?:[eE][+-]?\d+)?)(?![\w\]]|\.\d))");

QString siUnitOf(const QString& displayUnit)
{
    if (displayUnit == QStringLiteral("mm")) {
        return QStringLiteral("m");
    }
    if (displayUnit == QStringLiteral("g")) {
        return QStringLiteral("kg");
    }
    if (displayUnit == QStringLiteral("°")) {
        return QStringLiteral("rad");
    }
    if (displayUnit == QStringLiteral("N·mm")) {
        return QStringLiteral("Nm");
    }
    return {};
}

} // namespace

QString AnalysisFormat::measured(double value, double resolution)
{
    if (std::isnan(value)) {
        return QStringLiteral("NaN");
    }
    if (std::isinf(value)) {
        return value > 0.0 ? QStringLiteral("∞") : QStringLiteral("−∞");
    }
    const double r = std::abs(resolution);
    if (value == 0.0 || std::abs(value) <= r) {
        return QStringLiteral("0");
    }
    const int digits = r > 0.0 ? std::clamp(static_cast<int>(std::floor(std::log10(std::abs(value) / r))), 1, 6) : 6;
    return compact(value, digits);
}

double AnalysisFormat::forceResolution(const Analysis& a, const Grasp& g)
{
    double forces = std::max(std::abs(a.loadWrench.x()), std::abs(a.loadWrench.y()));
    for (const Finger& f : g.fingers) {
        for (const Contact& c : f.baseContacts) {
            forces += std::abs(c.normalForce) + std::abs(c.tangentialForce);
        }
        for (const Joint& j : f.joints) {
            for (const Contact& c : j.link.contacts) {
                forces += std::abs(c.normalForce) + std::abs(c.tangentialForce);
            }
        }
    }
    const double relative = std::max(std::pow(10.0, -std::clamp(a.accuracy.digits, 0.0, 16.0)), 1e-14);
    return std::isfinite(forces) ? forces * relative : 0.0;
}

QString AnalysisFormat::wrench(const Analysis& a, const Grasp& g)
{
    const double force = forceResolution(a, g);
    const double moment = force * std::max(objectSize(g), 1e-6) * 1e3; // N·mm
    return QStringLiteral("(%1 N, %2 N, %3 N·mm)")
        .arg(measured(a.wrench.x(), force), measured(a.wrench.y(), force), measured(a.wrench.z() * 1e3, moment));
}

QString AnalysisFormat::reason(const Analysis& a, const Grasp& g)
{
    const QString core = QString::fromStdString(a.reason);
    // The core's G^fs sentence, with the wrench as the editor writes it.
    static const QString wrenchStart = QStringLiteral("G^fs = (");
    const qsizetype end = core.indexOf(QStringLiteral(") is not zero"));
    if (a.verdict == Verdict::NotInEquilibrium && !a.inEquilibrium && core.startsWith(wrenchStart) && end > 0) {
        return QStringLiteral("G^fs = ") + wrench(a, g) + roundNumbers(core.mid(end + 1));
    }
    return roundNumbers(core);
}

QString AnalysisFormat::hints(const Analysis& a, const Grasp& g)
{
    QStringList lines;
    for (const GraspHint& h : graspHints(g, a, HintReader::Editor)) {
        lines.push_back(roundNumbers(QString::fromStdString(h.text)));
    }
    return lines.join(QLatin1Char('\n'));
}

QString AnalysisFormat::hintLine(const Analysis& a, const Grasp& g)
{
    QStringList full;
    QStringList briefs;
    for (const GraspHint& h : graspHints(g, a, HintReader::Editor)) {
        (h.kind == HintKind::Balance ? full : briefs)
            .push_back(roundNumbers(QString::fromStdString(h.kind == HintKind::Balance ? h.text : h.brief)));
    }
    if (!briefs.isEmpty()) {
        full.push_back(QObject::tr("Hint: %1 (the tooltip says why).").arg(briefs.join(QStringLiteral("; "))));
    }
    return full.join(QLatin1Char('\n'));
}

QString AnalysisFormat::hintBrief(const Analysis& a, const Grasp& g)
{
    const std::vector<GraspHint> all = graspHints(g, a, HintReader::Editor);
    return all.empty() ? QString() : roundNumbers(QString::fromStdString(all.front().brief));
}

QString AnalysisFormat::roundNumbers(const QString& text)
{
    static const QRegularExpression number(numberPattern);
    QString out;
    qsizetype at = 0;
    for (auto it = number.globalMatch(text); it.hasNext();) {
        const QRegularExpressionMatch m = it.next();
        out += text.mid(at, m.capturedStart(1) - at);
        const QString written = m.captured(1);
        bool ok = false;
        const double v = written.toDouble(&ok);
        out += ok && writtenDigits(written) > 6 ? compact(v, 6) : written;
        at = m.capturedEnd(1);
    }
    return out + text.mid(at);
}

QString AnalysisFormat::inDisplayUnits(const QString& message, const QString& displayUnit, double displayPerSi)
{
    const QString si = siUnitOf(displayUnit);
    if (si.isEmpty() || displayPerSi == 1.0) {
        return message;
    }
    // "0 m" -> "0 mm": a number followed by the SI unit (not "m/s^2", "Nm/rad" or "mm").
    const QRegularExpression withUnit(numberPattern + QStringLiteral(" ") + QRegularExpression::escape(si) +
                                      QStringLiteral(R"((?![\w/^²·]))"));
    QString out;
    qsizetype at = 0;
    bool any = false;
    for (auto it = withUnit.globalMatch(message); it.hasNext();) {
        const QRegularExpressionMatch m = it.next();
        out += message.mid(at, m.capturedStart(0) - at);
        out += compact(m.captured(1).toDouble() * displayPerSi, 6) + QStringLiteral(" ") + displayUnit;
        at = m.capturedEnd(0);
        any = true;
    }
    out += message.mid(at);
    if (!any) {
        return message; // about another quantity: its units are its own
    }
    // "got -0.005" (the value as typed, without a unit) -> "got -5 mm".
    static const QRegularExpression got(QStringLiteral("got ") + numberPattern + QStringLiteral(R"((?!\s*[^\s,;.)]))"));
    QString result;
    at = 0;
    for (auto it = got.globalMatch(out); it.hasNext();) {
        const QRegularExpressionMatch m = it.next();
        result += out.mid(at, m.capturedStart(1) - at);
        result += compact(m.captured(1).toDouble() * displayPerSi, 6) + QStringLiteral(" ") + displayUnit;
        at = m.capturedEnd(1);
    }
    return result + out.mid(at);
}

} // namespace prehensile::widgets
