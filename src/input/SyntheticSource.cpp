#include <thirdeye/core/Error.hpp>
#include <thirdeye/input/SyntheticSource.hpp>

namespace te {

SyntheticSource::SyntheticSource(SyntheticOptions options, std::int64_t frames, bool loop)
    : m_scene(std::move(options)), m_frames(frames), m_loop(loop) {
    if (frames < 0)
        throw Error("input.synthetic.frames must be >= 0 (0 = endless), got " +
                    std::to_string(frames));
}

SourceInfo SyntheticSource::info() const {
    SourceInfo i;
    i.mode = "synthetic";
    i.name = "synthetic";
    i.size = m_scene.options().size;
    i.fps = m_scene.options().fps;
    i.frameCount = m_frames > 0 ? m_frames : -1;
    i.seekable = true;
    return i;
}

void SyntheticSource::seek(std::int64_t index) {
    if (index < 0 || (m_frames > 0 && index >= m_frames))
        throw Error("synthetic: frame " + std::to_string(index) + " is out of range 0.." +
                    (m_frames > 0 ? std::to_string(m_frames - 1) : std::string("")));
    m_position = index;
    resume();
}

bool SyntheticSource::readFrame(Frame& frame) {
    if (m_frames > 0 && m_position >= m_frames) {
        if (!m_loop) {
            end();
            return false;
        }
        m_position = 0;
    }
    m_scene.render(m_position, frame);
    ++m_position;
    return true;
}

} // namespace te
