#include "panels/MarginSummary.h"

#include "model/PartPath.h"
#include "panels/plots/FullMarginRunner.h"
#include "presentation/AnalysisFormat.h"

#include <QCoreApplication>
#include <cmath>
#include <numbers>

namespace prehensile::widgets {

namespace {

QString tr(const char* text)
{
    return QCoreApplication::translate("MarginSummary", text);
}

/// Three significant digits, in `unit` (value in SI times scale).
QString amount(double value, double scale, const QString& unit)
{
    return std::isfinite(value) ? QString::number(value * scale, 'g', 3) + QStringLiteral(" ") + unit : tr("unbounded");
}

QString contactName(const LoadMargin& m, int c)
{
    if (c < 0 || static_cast<std::size_t>(c) >= m.contacts.size()) {
        return {};
    }
    const ContactRef& r = m.contacts[static_cast<std::size_t>(c)];
    return QString::fromStdString(contactPath(r.finger, r.joint, r.contact));
}

/// "0.61 N (full model: loses stable equilibrium)" or "over 9.48 N (full model: none up to the limit)".
QString fullAmount(const FullMarginDirection& d, double scale, const QString& unit)
{
    if (d.end == FullMarginEnd::NotReached) {
        return tr("over %1").arg(amount(d.margin, scale, unit));
    }
    return amount(d.margin, scale, unit);
}

} // namespace

MarginSummary MarginSummary::of(const Analysis& a, const FullMarginRunner& runner)
{
    MarginSummary s;
    const LoadMargin& m = runner.linear();
    const QString help =
        tr("Load margin: the largest extra force on the object, in each direction, for which the full energy "
           "still has a stable equilibrium with every contact pressing (found by following the equilibrium as "
           "the load grows, to 0.1 %). The linear stiffness model's figure, where the first contact's normal "
           "force reaches zero, is beside it: where the object turns far it overstates the margin. The polar "
           "curves are the Plots dock's Load margin tab. docs/analysis.md, Load margin.");
    if (runner.state() == FullMarginRunner::State::None) {
        if (a.verdict == Verdict::Stable) { // stable, yet no margin: the core says why in the tooltip
            s.text =
                a.immobilised > 0 ? tr("Load margin: none (forces statically indeterminate)") : tr("Load margin: none");
            s.toolTip = AnalysisFormat::roundNumbers(QString::fromStdString(m.error)) + QStringLiteral(" ");
        } else {
            s.text = tr("Load margin: none (the grasp is %1)").arg(QString::fromUtf8(verdictName(a.verdict)));
        }
        s.toolTip += help;
        return s;
    }
    const QString linear = amount(m.weakest.margin, 1.0, QStringLiteral("N"));
    if (runner.state() == FullMarginRunner::State::Computing) {
        s.text = tr("Load margin: computing the full model… · linear %1").arg(linear);
        s.toolTip = help;
        return s;
    }
    const FullLoadMargin& full = runner.result();
    if (!full.ok) {
        s.text = tr("Load margin: full model not available · linear %1").arg(linear);
        s.toolTip = AnalysisFormat::roundNumbers(QString::fromStdString(full.error)) + QStringLiteral(" ") + help;
        return s;
    }
    const FullMarginDirection& w = full.weakest;
    s.text = tr("Load margin %1 towards %2° (full model: %3) · linear %4")
                 .arg(fullAmount(w, 1.0, QStringLiteral("N")))
                 .arg(w.angle * 180.0 / std::numbers::pi, 0, 'f', 0)
                 .arg(QString::fromUtf8(fullMarginEndName(w.end)))
                 .arg(linear);
    QString tip;
    if (w.contact >= 0) {
        tip += tr("Under the weakest force %1 %2. ")
                   .arg(contactName(m, w.contact))
                   .arg(w.end == FullMarginEnd::ContactSlips ? tr("slips first") : tr("lets go first"));
    }
    tip += tr("Moments (full model): %1 counter-clockwise, %2 clockwise; linear model %3 and %4. ")
               .arg(fullAmount(full.counterClockwise, 1e3, QStringLiteral("N·mm")))
               .arg(fullAmount(full.clockwise, 1e3, QStringLiteral("N·mm")))
               .arg(amount(m.counterClockwise.margin, 1e3, QStringLiteral("N·mm")))
               .arg(amount(m.clockwise.margin, 1e3, QStringLiteral("N·mm")));
    s.toolTip = tip + help;
    return s;
}

} // namespace prehensile::widgets
