// GL test fixture: one headless EGL context (Mesa llvmpipe in CI) for all
// tests of a suite, current on the test thread.
#pragma once

#include <gtest/gtest.h>
#include <memory>
#include <thirdeye/platform/EglContext.hpp>

namespace te::test {

class GlTest : public ::testing::Test {
protected:
    static void SetUpTestSuite();
    static void TearDownTestSuite();
    void SetUp() override;

    static EglContext& context();

private:
    static std::unique_ptr<EglContext> s_context;
};

} // namespace te::test
