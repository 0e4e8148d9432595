#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thirdeye/core/AtomicFile.hpp>
#include <thirdeye/core/Error.hpp>
#include <unistd.h>
#include <vector>

namespace fs = std::filesystem;
using ::testing::HasSubstr;

namespace {

struct Dir {
    fs::path path = fs::temp_directory_path() / ("te-atomic-" + std::to_string(::getpid()));
    Dir() {
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~Dir() { fs::remove_all(path); }
    std::vector<std::string> names() const {
        std::vector<std::string> out;
        for (const auto& e : fs::directory_iterator(path))
            out.push_back(e.path().filename().string());
        std::sort(out.begin(), out.end());
        return out;
    }
};

std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

} // namespace

TEST(AtomicFile, PartialPathKeepsTheExtension) {
    EXPECT_EQ(te::partialPath("out/demo.mp4"), fs::path("out/demo.partial.mp4"));
    EXPECT_EQ(te::partialPath("x"), fs::path("x.partial"));
}

TEST(AtomicFile, WritesTheBytesAndLeavesNoTemporary) {
    Dir d;
    te::writeFileAtomically(d.path / "a.txt", "hello", "test");
    EXPECT_EQ(read(d.path / "a.txt"), "hello");
    EXPECT_EQ(d.names(), std::vector<std::string>{"a.txt"});
}

TEST(AtomicFile, AnUnwritablePlaceNamesContextFileAndReason) {
    try {
        te::writeFileAtomically("/nonexistent-te-dir/a.txt", "x", "ui.savefile");
        FAIL() << "no error";
    } catch (const te::Error& e) {
        EXPECT_EQ(std::string(e.what()), std::string("ui.savefile: cannot write "
                                                     "'/nonexistent-te-dir/a.txt': ") +
                                             std::strerror(ENOENT) +
                                             "; check that the folder exists and is writable");
    }
}

TEST(AtomicFile, AFailedSetKeepsTheOldFilesAndLeavesNoTemporaries) {
    Dir d;
    te::writeFileAtomically(d.path / "a.txt", "old");
    fs::create_directories(d.path / "sub");
    te::AtomicFiles set;
    set.add(d.path / "a.txt", "new");
    set.add(d.path / "missing" / "b.txt", "b"); // its folder does not exist
    EXPECT_THROW(set.commit("--output"), te::Error);
    EXPECT_EQ(read(d.path / "a.txt"), "old"); // nothing renamed: the set is all or none
    EXPECT_EQ(d.names(), (std::vector<std::string>{"a.txt", "sub"}));
}

TEST(AtomicFile, APendingFileUnwoundByAnExceptionIsRemoved) {
    Dir d;
    try {
        te::PendingFile f(d.path / "v.mp4", "output.video");
        std::ofstream(f.temp()) << "half";
        throw std::runtime_error("the run failed");
    } catch (const std::runtime_error&) {
    }
    EXPECT_TRUE(d.names().empty());
    te::PendingFile g(d.path / "v.mp4", "output.video");
    std::ofstream(g.temp()) << "whole";
    g.commit();
    EXPECT_EQ(read(d.path / "v.mp4"), "whole");
    EXPECT_EQ(d.names(), std::vector<std::string>{"v.mp4"});
}
