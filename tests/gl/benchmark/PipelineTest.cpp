// app.pipeline: the worker reads and tracks ahead, but the frames shown and
// the poses are exactly those of the sequential loop.
#include <gtest/gtest.h>
#include <thirdeye/app/App.hpp>
#include <vector>

using namespace te;

namespace {

struct Seen {
    std::int64_t index = 0;
    std::vector<int> ids;
    std::vector<glm::mat4> poses;
    glm::mat4 projection{1.0f};
};

class RecordingApp : public App {
public:
    std::vector<Seen> seen;

protected:
    void render(double) override {
        Seen s;
        s.index = frame().index;
        for (const auto& m : markers()) {
            s.ids.push_back(m.id);
            s.poses.push_back(m.modelMatrix);
        }
        s.projection = projection();
        seen.push_back(std::move(s));
        drawBackground();
    }
};

std::vector<Seen> record(bool pipeline, int frames) {
    RecordingApp app;
    // A moving camera with the video fast path and the pose filter on: the
    // tracker's temporal state matters, so a reordered or re-tracked frame
    // would change the poses.
    for (const std::string o :
         {"screen.mode=headless", "app.printstats=false", "input.mode=synthetic",
          "input.size.width=640", "input.size.height=480", "input.synthetic.ids=0,1,2,3",
          "tracker.video.enabled=true", "tracker.filter.enabled=true"})
        app.addOverride(o);
    app.addOverride(std::string("app.pipeline=") + (pipeline ? "true" : "false"));
    app.addOverride("app.frames=" + std::to_string(frames));
    app.run();
    return app.seen;
}

} // namespace

TEST(Pipeline, SamePosesAsSequential) {
    const int n = 40;
    const auto sequential = record(false, n);
    const auto pipelined = record(true, n);
    ASSERT_EQ(sequential.size(), static_cast<std::size_t>(n));
    ASSERT_EQ(pipelined.size(), sequential.size());
    std::size_t found = 0;
    for (std::size_t i = 0; i < sequential.size(); ++i) {
        SCOPED_TRACE("frame " + std::to_string(i));
        EXPECT_EQ(pipelined[i].index, sequential[i].index);
        EXPECT_EQ(pipelined[i].index, static_cast<std::int64_t>(i)); // in order, none dropped
        EXPECT_EQ(pipelined[i].ids, sequential[i].ids);
        ASSERT_EQ(pipelined[i].poses.size(), sequential[i].poses.size());
        for (std::size_t k = 0; k < sequential[i].poses.size(); ++k)
            EXPECT_TRUE(pipelined[i].poses[k] == sequential[i].poses[k]) << "marker " << k;
        EXPECT_TRUE(pipelined[i].projection == sequential[i].projection);
        found += sequential[i].ids.size();
    }
    EXPECT_GT(found, sequential.size()); // the comparison is about real poses
}

TEST(Pipeline, EndsWithTheInput) {
    RecordingApp app;
    for (const char* o : {"screen.mode=headless", "app.printstats=false", "input.mode=synthetic",
                          "input.size.width=320", "input.size.height=240",
                          "input.synthetic.frames=7", "app.pipeline=true"})
        app.addOverride(o);
    app.run();
    ASSERT_EQ(app.seen.size(), 7u);
    for (std::size_t i = 0; i < app.seen.size(); ++i)
        EXPECT_EQ(app.seen[i].index, static_cast<std::int64_t>(i));
}

TEST(Pipeline, StopsEarlyWithoutHanging) {
    // The worker is ahead (blocked on a full queue) when the run ends.
    RecordingApp app;
    for (const char* o :
         {"screen.mode=headless", "app.printstats=false", "input.mode=synthetic",
          "input.size.width=320", "input.size.height=240", "app.frames=3", "app.pipeline=true"})
        app.addOverride(o);
    app.run();
    EXPECT_EQ(app.seen.size(), 3u);
}
