#include "presentation/ModeAnimator.h"

#include "document/GraspDocument.h"
#include "mechanics/FirstOrderMotion.h"

#include <QTimer>
#include <cmath>
#include <numbers>

namespace prehensile::widgets {

ModeAnimator::ModeAnimator(GraspDocument* document, QObject* parent)
    : QObject(parent), document_(document), timer_(std::make_unique<QTimer>())
{
    timer_->setTimerType(Qt::PreciseTimer);
    timer_->setInterval(1000 / framesPerSecond);
    connect(timer_.get(), &QTimer::timeout, this, &ModeAnimator::tick);
    connect(document_, &GraspDocument::analysisChanged, this, [this] {
        rebuild();
        updateFrame();
    });
}

ModeAnimator::~ModeAnimator() = default;

void ModeAnimator::setMode(int mode)
{
    mode_ = std::clamp(mode, 0, 2);
    warm_.clear();
    updateFrame();
}

void ModeAnimator::setAmplitude(double amplitude)
{
    amplitude_ = amplitude;
    updateFrame();
}

void ModeAnimator::setSpeed(double hz)
{
    speed_ = std::max(0.01, hz);
}

void ModeAnimator::setLargeMotion(bool on)
{
    largeMotion_ = on;
    rebuild();
    updateFrame();
}

bool ModeAnimator::playing() const
{
    return timer_->isActive();
}

void ModeAnimator::play()
{
    if (playing()) {
        return;
    }
    active_ = true;
    clock_.start();
    timer_->start();
    emit playingChanged(true);
    updateFrame();
}

void ModeAnimator::pause()
{
    if (!playing()) {
        return;
    }
    timer_->stop();
    emit playingChanged(false);
}

void ModeAnimator::stop()
{
    pause();
    active_ = false;
    phase_ = 0.0;
    updateFrame();
}

void ModeAnimator::step()
{
    pause();
    active_ = true;
    setPhase(phase_ + 2.0 * std::numbers::pi * speed_ / framesPerSecond);
}

void ModeAnimator::setPhase(double phase)
{
    phase_ = std::fmod(phase, 2.0 * std::numbers::pi);
    updateFrame();
}

void ModeAnimator::tick()
{
    // Advance by the real time elapsed, so a slow frame does not slow the motion down.
    const double dt = std::min(clock_.restart() / 1000.0, 0.1);
    setPhase(phase_ + 2.0 * std::numbers::pi * speed_ * dt);
}

void ModeAnimator::rebuild()
{
    solver_.reset();
    warm_.clear();
    if (!largeMotion_) {
        return;
    }
    const Analysis& a = document_->analysis();
    if (!a.valid()) {
        return;
    }
    try {
        solver_ = std::make_unique<LargeMotionSolver>(document_->grasp());
        if (!solver_->problem().empty()) {
            problem_ = QString::fromStdString(solver_->problem());
            solver_.reset();
        }
    } catch (const std::exception& e) {
        problem_ = QString::fromUtf8(e.what());
        solver_.reset();
    }
}

Eigen::Vector3d ModeAnimator::displacement() const
{
    const Analysis& a = document_->analysis();
    if (!a.valid() || mode_ >= 3 - a.immobilised) {
        return Eigen::Vector3d::Zero(); // a mode rigid surfaces immobilise at first order does not move
    }
    return modeDisplacementAtSize(a, mode_, amplitude_ * std::sin(phase_), objectSize(document_->grasp()));
}

std::vector<FingerDisplacement> ModeAnimator::fingerDisplacements(const Eigen::Vector3d& eps) const
{
    const Analysis& a = document_->analysis();
    if (largeMotion_ && solver_) {
        const LargeMotionResult r = solver_->solve(eps, warm_.empty() ? nullptr : &warm_);
        if (r.ok) {
            problem_.clear();
            warm_ = r.displacement;
            return r.displacement;
        }
        problem_ = QString::fromStdString(r.message);
        warm_.clear();
    }
    return firstOrderDisplacement(a, eps);
}

void ModeAnimator::updateFrame()
{
    const Analysis& a = document_->analysis();
    if (!active_ || !a.valid()) {
        placement_.reset();
        emit frameChanged();
        return;
    }
    const Eigen::Vector3d eps = displacement();
    placement_ = placeGrasp(document_->grasp(), eps, fingerDisplacements(eps));
    emit frameChanged();
}

} // namespace prehensile::widgets
