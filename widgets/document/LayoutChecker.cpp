#include "document/LayoutChecker.h"

#include "document/GraspDocument.h"

#include <QElapsedTimer>
#include <QTimer>
#include <algorithm>

namespace prehensile::widgets {

LayoutChecker::LayoutChecker(GraspDocument* document, QObject* parent)
    : QObject(parent), document_(document), pause_(new QTimer(this))
{
    pause_->setSingleShot(true);
    pause_->setInterval(pauseMs);
    connect(pause_, &QTimer::timeout, this, &LayoutChecker::check);
    connect(document_, &GraspDocument::graspChanged, this, &LayoutChecker::markStale);
    markStale();
}

void LayoutChecker::markStale()
{
    stale_ = true;
    if (slow()) {
        pause_->start(); // restarted by every change: runs once the edits pause
        return;
    }
    if (!scheduled_) {
        scheduled_ = true;
        QTimer::singleShot(0, this, &LayoutChecker::check);
    }
}

bool LayoutChecker::slow() const
{
    return lastCheckMs_ > slowCheckMs;
}

void LayoutChecker::checkNow()
{
    if (stale_) {
        check();
    }
}

const std::vector<LayoutFinding>& LayoutChecker::findings()
{
    if (!slow()) {
        checkNow();
    }
    return findings_;
}

int LayoutChecker::errorCount()
{
    const auto& f = findings();
    return static_cast<int>(
        std::count_if(f.begin(), f.end(), [](const LayoutFinding& x) { return x.severity == FindingSeverity::Error; }));
}

int LayoutChecker::warningCount()
{
    const auto& f = findings();
    return static_cast<int>(std::count_if(
        f.begin(), f.end(), [](const LayoutFinding& x) { return x.severity == FindingSeverity::Warning; }));
}

void LayoutChecker::setFocusedFinding(int index)
{
    if (index == focused_) {
        return;
    }
    focused_ = index;
    emit focusChanged();
}

void LayoutChecker::check()
{
    scheduled_ = false;
    if (!stale_) {
        return;
    }
    stale_ = false;
    const Grasp& g = document_->grasp();
    if (hasChecked_ && g == checked_) {
        return; // e.g. a drag that came back to where it started
    }
    checked_ = g;
    hasChecked_ = true;
    QElapsedTimer clock;
    clock.start();
    findings_ = checkLayout(g);
    lastCheckMs_ = static_cast<double>(clock.nsecsElapsed()) * 1e-6;
    focused_ = -1;
    emit findingsChanged();
}

} // namespace prehensile::widgets
