// PoseFilter: temporal smoothing of one marker's (or board's) pose across
// video frames, and OneEuroPoseFilter, the One-Euro filter (Casiez, Roussel,
// Vogel, CHI 2012) applied to the translation (per axis, speed = |velocity|)
// and to the rotation (as a unit quaternion, slerped towards each new
// sample, speed = angular velocity).
//
// The One-Euro filter is a low-pass filter whose cut-off frequency rises with
// the speed of the signal: at rest it removes jitter (cut-off `minCutoff`),
// when the marker moves the cut-off grows by `beta` per unit of speed, so
// the lag stays small. The tracker keeps one filter per marker id and one for
// the board; it is off by default (still images need no smoothing).
//
//   te::OneEuroPoseFilter f(options);            // options.enabled is not consulted
//   f.apply(frame.timestamp, rvec, tvec);         // rvec/tvec filtered in place
#pragma once

#include <memory>
#include <opencv2/core.hpp>

namespace te {

/// Settings of the One-Euro pose filter (tracker.filter.*).
struct PoseFilterOptions {
    bool enabled = false;              ///< the tracker filters poses only when set
    double translationMinCutoff = 1.0; ///< Hz: cut-off at rest (lower = smoother, more lag)
    double translationBeta = 20.0;  ///< Hz per (pattern-width unit / s): how fast the cut-off rises
    double rotationMinCutoff = 1.0; ///< Hz
    double rotationBeta = 2.0;      ///< Hz per (rad / s)
    double derivativeCutoff = 1.0;  ///< Hz: smoothing of the speed estimate
    double rate = 30.0;             ///< Hz: assumed frame rate when timestamps do not advance
    int resetAfter = 5;             ///< frames: a marker unseen for longer starts a fresh filter
};

/// Smooths one marker's (or the board's) pose over time.
class PoseFilter {
public:
    virtual ~PoseFilter() = default;
    /// Filters the pose sampled at `timestamp` (seconds) in place.
    virtual void apply(double timestamp, cv::Vec3d& rvec, cv::Vec3d& tvec) = 0;
    /// Forgets the history; the next sample passes through unchanged.
    virtual void reset() = 0;
};

/// The One-Euro filter (Casiez et al. 2012) on translation and rotation:
/// little lag when moving fast, little jitter at rest.
class OneEuroPoseFilter final : public PoseFilter {
public:
    /// A filter with no history yet.
    explicit OneEuroPoseFilter(const PoseFilterOptions& options = {});
    void apply(double timestamp, cv::Vec3d& rvec, cv::Vec3d& tvec) override;
    void reset() override { m_initialized = false; }

private:
    PoseFilterOptions m_options;
    bool m_initialized = false;
    double m_lastTime = 0;
    cv::Vec3d m_t;             ///< filtered translation
    cv::Vec3d m_dt;            ///< filtered translational velocity
    cv::Vec4d m_q;             ///< filtered rotation, quaternion (w, x, y, z)
    double m_angularSpeed = 0; ///< filtered, rad/s
};

} // namespace te
