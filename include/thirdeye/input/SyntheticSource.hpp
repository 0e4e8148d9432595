// SyntheticSource: the synthetic scene (SyntheticScene.hpp) as a frame
// source — frame i of the trajectory on the i-th read, `frames` of them (0:
// endless), looping or ending. Every frame carries its GroundTruth.
// Deterministic: the same options give the same bytes on every run, and
// seek() makes any frame the next one.
//
//   te::SyntheticSource source(te::SyntheticOptions{}, 100);
#pragma once

#include <thirdeye/input/FrameSource.hpp>
#include <thirdeye/input/SyntheticScene.hpp>

namespace te {

/// The synthetic scene as a frame source (input.mode = synthetic).
class SyntheticSource : public FrameSource {
public:
    /// `frames`: length of the stream (0 = endless); `loop`: start again after it.
    explicit SyntheticSource(SyntheticOptions options, std::int64_t frames = 0, bool loop = false);

    SourceInfo info() const override;
    std::int64_t position() const override { return m_position; }
    void seek(std::int64_t index) override;
    SyntheticScene& scene() { return m_scene; } ///< the scene it renders

protected:
    bool readFrame(Frame& frame) override;

private:
    SyntheticScene m_scene;
    std::int64_t m_frames;
    bool m_loop;
    std::int64_t m_position = 0;
};

} // namespace te
