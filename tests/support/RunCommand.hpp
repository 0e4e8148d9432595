// Runs a shell command for the tests of the command-line programs and
// returns its exit status and its output (stdout and stderr together).
//
//   const te::test::CommandResult r = te::test::runCommand("'" + cli + "' info 2>&1");
//   EXPECT_EQ(r.code, 0) << r.out;
#pragma once

#include <string>

namespace te::test {

struct CommandResult {
    int code = -1;   // the exit status; -1 when it did not exit normally or could not start
    std::string out; // what the command wrote to stdout (redirect 2>&1 for both)
};

CommandResult runCommand(const std::string& shellCommand);

} // namespace te::test
