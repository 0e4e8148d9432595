#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>
#include <thirdeye/input/FrameMailbox.hpp>
#include <thirdeye/input/FrameSource.hpp>
#include <thirdeye/input/PixelConversion.hpp>
#include <utility>

namespace te {

FrameSource::~FrameSource() = default;

void FrameSource::seek(std::int64_t) {
    throw Error(info().name + ": this " + info().mode + " source cannot seek");
}

void FrameSource::fail(std::string why) {
    m_state = SourceState::Failed;
    m_error = std::move(why);
}

void FrameSource::badInput(const std::string& message) const {
    if (m_onError == OnError::Error)
        throw Error(message);
    logWarning(message + "; skipping it (input.onerror = skip)");
}

bool FrameSource::read(Frame& frame) {
    if (m_state != SourceState::Running)
        return false;
    // A source that keeps delivering empty frames under OnError::Skip must
    // not spin for ever: give up after this many in a row.
    constexpr int kMaxEmpty = 100;
    Frame& target = m_outputFormat ? m_decoded : frame;
    // Never write into pixels someone still references (a Frame copy the
    // caller kept): read into a fresh buffer instead.
    if (!ownsPixelsExclusively(frame))
        frame.pixels.release();
    for (int empty = 0;; ++empty) {
        if (!readFrame(target))
            return false;
        if (!target.pixels.empty() && target.size.width > 0 && target.size.height > 0)
            break;
        const std::string what = "'" + target.origin + "': frame " + std::to_string(target.index) +
                                 " is empty (" + std::to_string(target.size.width) + "x" +
                                 std::to_string(target.size.height) + " pixels)";
        badInput(what);
        if (empty + 1 >= kMaxEmpty) {
            fail(what + ", " + std::to_string(kMaxEmpty) + " times in a row; giving up");
            return false;
        }
    }
    if (m_outputFormat) {
        if (m_decoded.format == *m_outputFormat) {
            std::swap(frame, m_decoded);
        } else {
            convertFrame(m_decoded, *m_outputFormat, frame);
        }
    }
    ++m_delivered;
    m_lastIndex = frame.index;
    return true;
}

void FrameSource::step(int delta) {
    const SourceInfo i = info();
    if (!i.seekable)
        throw Error(i.name + ": this " + i.mode + " source cannot switch frames");
    std::int64_t target = (m_lastIndex < 0 ? position() : m_lastIndex) + delta;
    if (i.frameCount > 0)
        target = ((target % i.frameCount) + i.frameCount) % i.frameCount;
    else if (target < 0)
        target = 0;
    seek(target);
    m_lastIndex = target; // repeated next()/previous() calls add up
}

} // namespace te
