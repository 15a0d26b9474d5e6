#pragma once

#include "mechanics/GraspPlacement.h"
#include "mechanics/LargeMotionSolver.h"

#include <QElapsedTimer>
#include <QObject>
#include <memory>
#include <optional>

class QTimer;

namespace prehensile::widgets {

class GraspDocument;

/// Drives the eigenmode animation: the object moves along eigenvector p of H^fs,
/// eps_o = a sin(phase) v_p / |(v_x, v_y, L v_zeta)| with L the object's size (objectSize), so a
/// moves the object's edge by a whether the mode is a translation or a rotation; the fingers follow, at first order
/// (alpha_i, beta_i) = Q_i^T eps_o, eq. (30), or with largeMotion, at the true energy minimum over (alpha, beta). A
/// QTimer steps the phase at 60 frames per second on the GUI thread between edits; each frame is a few core calls, so
/// editing goes on while it plays.
class ModeAnimator : public QObject {
    Q_OBJECT
public:
    explicit ModeAnimator(GraspDocument* document, QObject* parent = nullptr);
    ~ModeAnimator() override;

    int mode() const { return mode_; } ///< index into the eigenvalues, 0 = the weakest
    void setMode(int mode);
    double amplitude() const { return amplitude_; } ///< a, m: how far the object's edge moves
    void setAmplitude(double amplitude);
    double speed() const { return speed_; } ///< cycles per second
    void setSpeed(double hz);
    bool largeMotion() const { return largeMotion_; }
    void setLargeMotion(bool on);

    bool playing() const;
    void play();
    void pause();
    /// Advances one frame (1/60 s of the cycle).
    void step();
    double phase() const { return phase_; }
    void setPhase(double phase);
    /// Whether the animation is drawn (playing, or paused away from rest after a step).
    bool active() const { return active_; }
    void stop(); ///< pauses and returns to rest; nothing drawn

    /// The object displacement of the current frame.
    Eigen::Vector3d displacement() const;
    /// The finger displacements that follow eps (first order or large motion, as set).
    std::vector<FingerDisplacement> fingerDisplacements(const Eigen::Vector3d& eps) const;
    /// The placed grasp of the current frame; empty without a valid analysis.
    const std::optional<GraspPlacement>& placement() const { return placement_; }
    /// Why the large motion failed at the last frame (it then falls back to first order).
    const QString& problem() const { return problem_; }

    static constexpr int framesPerSecond = 60;

signals:
    void frameChanged();
    void playingChanged(bool playing);

private:
    void tick();
    void rebuild();
    void updateFrame();

    GraspDocument* document_;
    std::unique_ptr<QTimer> timer_;
    QElapsedTimer clock_;
    int mode_ = 0;
    double amplitude_ = 0.003;
    double speed_ = 0.5;
    bool largeMotion_ = false;
    bool active_ = false;
    double phase_ = 0.0;
    std::unique_ptr<LargeMotionSolver> solver_;
    mutable std::vector<FingerDisplacement> warm_;
    std::optional<GraspPlacement> placement_;
    mutable QString problem_;
};

} // namespace prehensile::widgets
