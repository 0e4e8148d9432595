#include "RunCommand.hpp"

#include <array>
#include <cstdio>
#include <sys/wait.h>

namespace te::test {

CommandResult runCommand(const std::string& shellCommand) {
    CommandResult r;
    std::FILE* p = ::popen(shellCommand.c_str(), "r");
    if (!p)
        return r;
    std::array<char, 4096> buf;
    std::size_t n;
    while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0)
        r.out.append(buf.data(), n);
    const int status = ::pclose(p);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

} // namespace te::test
