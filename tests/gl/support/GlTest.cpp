#include "GlTest.hpp"

#include <thirdeye/core/Error.hpp>

namespace te::test {

std::unique_ptr<EglContext> GlTest::s_context;

void GlTest::SetUpTestSuite() {
    try {
        s_context = std::make_unique<EglContext>();
    } catch (const Error& e) {
        s_context.reset();
        std::cerr << "no headless GL context: " << e.what() << "\n";
    }
}

void GlTest::TearDownTestSuite() {
    s_context.reset();
}

void GlTest::SetUp() {
    if (!s_context)
        FAIL() << "no headless EGL context (see the message above)";
    s_context->makeCurrent();
}

EglContext& GlTest::context() {
    return *s_context;
}

} // namespace te::test

// LeakSanitizer (ASan builds): Mesa's llvmpipe and its LLVM JIT keep
// process-lifetime allocations that are not ours to free.
extern "C" const char* __lsan_default_suppressions() {
    return "leak:libLLVM\nleak:libgallium\nleak:swrast_dri\nleak:libEGL_mesa\nleak:libglapi\n"
           "leak:libGLX_mesa\nleak:libX11\nleak:libxcb\nleak:libglfw\nleak:libdbus\n";
}
