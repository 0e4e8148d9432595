// BenchApp: the app `thirdeye bench` measures — N lit cubes on a grid over
// the first marker found (a fixed place in front of the camera until one
// is), with a shadow depth pass (te::ShadowMap) and a lit main pass that
// samples it (te::LitPass), all instanced. The three cases of thesis §6.3:
//
//  - Still: the first frame is tracked and uploaded once; afterwards only
//    the background draw and the two passes are repeated.
//  - Tracking: the same frame is tracked again and uploaded every frame
//    (tracking and upload cost, no decoding).
//  - Streaming: every frame is a new input frame — read (decoded or
//    synthesised), converted, uploaded, tracked, rendered.
//
// The driver (BenchRunner) pauses the app after the first frame for Still
// and Tracking, so App reads no new frames. Stages it adds to stats():
// "background", "shadow pass", "main pass" (each closed by gl::finish, so
// GPU work lands in its own stage), and "tracking" in the Tracking case.
#pragma once

#include <glm/mat4x4.hpp>
#include <string>
#include <thirdeye/app/App.hpp>
#include <thirdeye/core/EnumNames.hpp>
#include <thirdeye/effects/gl/LitPass.hpp>
#include <thirdeye/effects/gl/ShadowMap.hpp>
#include <thirdeye/render/Model.hpp>
#include <vector>

namespace te {

enum class BenchCase { Still, Tracking, Streaming };
template <>
struct EnumNames<BenchCase> {
    static constexpr const char* kind = "case";
    static constexpr EnumName<BenchCase> table[] = {{BenchCase::Still, "still"},
                                                    {BenchCase::Tracking, "tracking"},
                                                    {BenchCase::Streaming, "streaming"}};
};
/// "still", "tracking", "streaming"; throws te::Error listing them.
inline BenchCase benchCaseFromString(const std::string& name) {
    return fromString<BenchCase>(name);
}

class BenchApp : public App {
public:
    BenchApp(BenchCase benchCase, int objects);
    ~BenchApp() override;
    using App::context;
    using App::frame;
    using App::input;
    using App::markers;
    /// Markers found in the last rendered frame (for the report).
    std::size_t markersFound() const { return markers().size(); }

protected:
    void initialize() override;
    void render(double elapsed) override;
    void shutdown() override;

private:
    BenchCase m_case;
    int m_objects;
    std::vector<glm::mat4> m_instances; // the grid, in marker coordinates
    glm::mat4 m_anchor{1.0f};           // marker -> OpenGL camera (last marker seen)
    std::unique_ptr<Model> m_cube;
    std::unique_ptr<ShadowMap> m_shadows;
    std::unique_ptr<LitPass> m_lit;
    Stats::StageId m_background{}, m_shadowPass{}, m_mainPass{}, m_tracking{};
    bool m_uploaded = false;
};

} // namespace te
