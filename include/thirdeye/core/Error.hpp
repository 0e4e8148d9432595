// Error: the one exception type for failures a user can cause (a missing
// file, a bad configuration value, no camera, a shader that does not compile).
//
// The message is complete and meant to be printed as is: it names the origin
// (file:line:column, key, device) and says what to do. The CLI prints
// `what()` and exits non-zero. Broken invariants (programmer errors) are
// assertions, not Errors.
//
//   throw te::Error("input.videofile: cannot open 'clip.mp4': No such file or directory");
#pragma once

#include <stdexcept>
#include <string>

namespace te {

class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace te
