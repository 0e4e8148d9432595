// Under AddressSanitizer only: keeps the GL driver libraries mapped until the
// process ends. Mesa's own exit handler unloads its DRI/gallium driver before
// LeakSanitizer runs; the driver's globals vanish with it, and the memory
// they still point to is then reported as leaked (Mesa 22.3: two 56-byte
// blocks per process that drew anything). Pinned, that memory stays
// reachable, so a leak report means a real leak. A no-op in normal builds.
#pragma once

namespace te::platform {

/// Marks every loaded GL driver library (..._dri.so, libgallium*) as
/// RTLD_NODELETE. Call once a context exists (the driver is loaded by then).
void pinGlDriversForLeakCheck();

} // namespace te::platform
