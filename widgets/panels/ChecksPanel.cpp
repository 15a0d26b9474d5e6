#include "panels/ChecksPanel.h"

#include "presentation/AnalysisFormat.h"

#include "document/GraspDocument.h"
#include "document/LayoutChecker.h"
#include "panels/ShownRefresh.h"

#include <QApplication>
#include <QHeaderView>
#include <QLabel>
#include <QStyle>
#include <QTimer>
#include <QTreeWidget>
#include <QVBoxLayout>

namespace prehensile::widgets {

namespace {

GraspRef refOf(const LayoutPart& part)
{
    switch (part.kind) {
    case LayoutPart::Kind::Object:
        return GraspRef::object();
    case LayoutPart::Kind::Palm:
        // The grasp's palm plate (finger -1) is no part the editor selects.
        return part.finger < 0 ? GraspRef{} : GraspRef::fingerRef(part.finger);
    case LayoutPart::Kind::Link:
        return GraspRef::jointRef(part.finger, part.joint);
    case LayoutPart::Kind::Contact:
        return GraspRef::contactRef(part.finger, part.joint, part.contact);
    }
    return {};
}

QString kindTitle(FindingKind k)
{
    switch (k) {
    case FindingKind::LinkObjectPenetration:
        return QObject::tr("Link in object");
    case FindingKind::LinkLinkOverlap:
        return QObject::tr("Links overlap");
    case FindingKind::ContactGap:
        return QObject::tr("Contact gap");
    case FindingKind::NormalMismatch:
        return QObject::tr("Normal mismatch");
    case FindingKind::CurvatureSum:
        return QObject::tr("κ_o + κ_f ≤ 0");
    case FindingKind::CurvatureMismatch:
        return QObject::tr("κ_o differs from outline");
    case FindingKind::JointOutsideLimits:
        return QObject::tr("Joint past its limit");
    case FindingKind::BaseOffPalm:
        return QObject::tr("Base off palm");
    case FindingKind::ChecksSkipped:
        return QObject::tr("Checks skipped");
    case FindingKind::BeyondLinkEnds:
        return QObject::tr("Beyond the link");
    }
    return {};
}

} // namespace

ChecksPanel::ChecksPanel(GraspDocument* document, LayoutChecker* checker, QWidget* parent)
    : QWidget(parent), document_(document), checker_(checker), summary_(new QLabel(this)), list_(new QTreeWidget(this))
{
    setObjectName(QStringLiteral("checksPanel"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    summary_->setObjectName(QStringLiteral("checksSummary"));
    summary_->setWordWrap(true);
    layout->addWidget(summary_);
    list_->setObjectName(QStringLiteral("checksList"));
    list_->setColumnCount(2);
    list_->setHeaderLabels({tr("Finding"), tr("Details")});
    list_->setRootIsDecorated(false);
    list_->setAlternatingRowColors(true);
    list_->setWordWrap(true);
    list_->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    list_->header()->setStretchLastSection(true);
    layout->addWidget(list_, 1);
    layout->addStretch(0); // the summary at the top when the list is hidden
    coalesce_ = new QTimer(this);
    coalesce_->setSingleShot(true);
    coalesce_->setInterval(coalesceMs);
    connect(coalesce_, &QTimer::timeout, this, [this] {
        if (pending_) {
            rebuild();
            coalesce_->start(); // still in the burst: the next change waits its turn
        }
    });
    auto* shown = new ShownRefresh(this, [this] { requestRebuild(); });
    connect(checker_, &LayoutChecker::findingsChanged, shown, &ShownRefresh::request);
    connect(list_, &QTreeWidget::itemClicked, this,
            [this](QTreeWidgetItem* item, int) { activateFinding(list_->indexOfTopLevelItem(item)); });
    connect(list_, &QTreeWidget::itemActivated, this,
            [this](QTreeWidgetItem* item, int) { activateFinding(list_->indexOfTopLevelItem(item)); });
    rebuild();
}

int ChecksPanel::rowCount() const
{
    return list_->topLevelItemCount();
}

void ChecksPanel::requestRebuild()
{
    if (coalesce_->isActive()) {
        pending_ = true; // in a burst: rebuilt when the interval ends
        return;
    }
    rebuild();
    coalesce_->start();
}

void ChecksPanel::activateFinding(int index)
{
    // The finding the row shows (the list may be up to coalesceMs behind the checker), and the
    // same finding among the checker's for the canvas's emphasis.
    if (index < 0 || index >= static_cast<int>(shown_.size())) {
        return;
    }
    const LayoutFinding& f = shown_[static_cast<std::size_t>(index)];
    const auto& current = checker_->findings();
    int focus = -1;
    for (std::size_t i = 0; i < current.size() && focus < 0; ++i) {
        if (current[i].kind == f.kind && current[i].message == f.message) {
            focus = static_cast<int>(i);
        }
    }
    checker_->setFocusedFinding(focus);
    // Select the most specific part (a contact, then a link, then a palm, then the object), the
    // first of that kind: the one the finding's message names first.
    auto rank = [](LayoutPart::Kind k) {
        switch (k) {
        case LayoutPart::Kind::Contact:
            return 3;
        case LayoutPart::Kind::Link:
            return 2;
        case LayoutPart::Kind::Palm:
            return 1;
        case LayoutPart::Kind::Object:
            return 0;
        }
        return 0;
    };
    GraspRef best;
    int bestRank = -1;
    for (const LayoutPart& p : f.parts) {
        if (rank(p.kind) > bestRank) {
            best = refOf(p);
            bestRank = rank(p.kind);
        }
    }
    document_->setSelection(best);
    if (list_->currentItem() != list_->topLevelItem(index)) {
        list_->setCurrentItem(list_->topLevelItem(index));
    }
}

void ChecksPanel::rebuild()
{
    pending_ = false;
    shown_ = checker_->findings();
    const auto& findings = shown_;
    list_->clear();
    QStyle* s = style();
    int errors = 0;
    int warnings = 0;
    for (const LayoutFinding& f : findings) {
        auto* item = new QTreeWidgetItem(list_);
        QIcon icon;
        switch (f.severity) {
        case FindingSeverity::Error:
            icon = s->standardIcon(QStyle::SP_MessageBoxCritical);
            ++errors;
            break;
        case FindingSeverity::Warning:
            icon = s->standardIcon(QStyle::SP_MessageBoxWarning);
            ++warnings;
            break;
        case FindingSeverity::Info:
            icon = s->standardIcon(QStyle::SP_MessageBoxInformation);
            break;
        }
        item->setIcon(0, icon);
        item->setText(0, kindTitle(f.kind));
        item->setText(1, QString::fromStdString(f.message));
        item->setToolTip(1, QString::fromStdString(f.message));
        QStringList parts;
        for (const LayoutPart& p : f.parts) {
            parts << QString::fromStdString(partPath(p));
        }
        item->setToolTip(0, parts.join(QStringLiteral(", ")));
    }
    // An empty list takes no room: the dock's height goes to the views beside it.
    list_->setVisible(!findings.empty());
    if (findings.empty()) {
        summary_->setText(tr("<span style='color:%1'><b>✓ Layout clean</b></span> — no penetration, overlap, "
                             "gap or normal mismatch.")
                              .arg(AnalysisFormat::verdictColour(Verdict::Stable).name()));
    } else {
        summary_->setText(tr("<b>%1</b> error(s), <b>%2</b> warning(s), %3 note(s). Click a finding to select "
                             "its parts.")
                              .arg(errors)
                              .arg(warnings)
                              .arg(static_cast<int>(findings.size()) - errors - warnings));
    }
}

} // namespace prehensile::widgets
