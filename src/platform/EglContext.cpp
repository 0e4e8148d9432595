#include "LeakCheck.hpp"

#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <map>
#include <mutex>
#include <sstream>
#include <string_view>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/Log.hpp>
#include <thirdeye/platform/EglContext.hpp>

namespace te {

namespace {

const char* eglErrorName(EGLint e) {
    switch (e) {
    case EGL_SUCCESS:
        return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
        return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
        return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
        return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
        return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
        return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
        return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE:
        return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY:
        return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
        return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP:
        return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW:
        return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER:
        return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE:
        return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST:
        return "EGL_CONTEXT_LOST";
    default:
        return "unknown EGL error";
    }
}

std::string lastEglError() {
    const EGLint e = eglGetError();
    std::ostringstream os;
    os << eglErrorName(e) << " (0x" << std::hex << e << ")";
    return os.str();
}

bool hasExtension(const char* list, std::string_view name) {
    if (!list)
        return false;
    std::string_view all(list);
    std::size_t pos = 0;
    while ((pos = all.find(name, pos)) != std::string_view::npos) {
        const bool startOk = pos == 0 || all[pos - 1] == ' ';
        const std::size_t end = pos + name.size();
        if (startOk && (end == all.size() || all[end] == ' '))
            return true;
        pos = end;
    }
    return false;
}

const char* clientExtensions() {
    // Querying EGL_NO_DISPLAY fails (returns null) without EGL_EXT_client_extensions.
    const char* s = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!s)
        eglGetError(); // clear the error
    return s;
}

// EGL displays are process-wide: eglGetPlatformDisplay returns the same
// handle for the same platform, and eglTerminate ends it for every context
// on it. The count lets several contexts (tests, tools) share one display and
// terminates it when the last one goes.
std::mutex g_displayMutex;
std::map<EGLDisplay, int> g_displayUsers;

std::vector<EGLDeviceEXT> queryDevices() {
    std::vector<EGLDeviceEXT> devices;
    if (!hasExtension(clientExtensions(), "EGL_EXT_device_enumeration"))
        return devices;
    EGLint n = 0;
    if (!eglQueryDevicesEXT(0, nullptr, &n) || n <= 0)
        return devices;
    devices.resize(static_cast<std::size_t>(n));
    eglQueryDevicesEXT(n, devices.data(), &n);
    devices.resize(static_cast<std::size_t>(n));
    return devices;
}

std::string describeDevice(EGLDeviceEXT device) {
    const char* ext = eglQueryDeviceStringEXT(device, EGL_EXTENSIONS);
    std::string s = ext ? ext : "";
    if (hasExtension(ext, "EGL_EXT_device_drm")) {
        if (const char* file = eglQueryDeviceStringEXT(device, EGL_DRM_DEVICE_FILE_EXT))
            s = std::string(file) + " " + s;
    }
    return s;
}

} // namespace

struct EglContext::Impl {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    EGLSurface surface = EGL_NO_SURFACE;
    std::string platformName;

    ~Impl() {
        if (display == EGL_NO_DISPLAY)
            return;
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (surface != EGL_NO_SURFACE)
            eglDestroySurface(display, surface);
        if (context != EGL_NO_CONTEXT)
            eglDestroyContext(display, context);
        std::lock_guard lock(g_displayMutex);
        if (--g_displayUsers[display] == 0) {
            g_displayUsers.erase(display);
            eglTerminate(display);
            eglReleaseThread();
        }
    }

    // Returns a display for `platform` or EGL_NO_DISPLAY with `why` filled.
    EGLDisplay open(EglPlatform platform, int deviceIndex, std::string& why) {
        const char* client = clientExtensions();
        switch (platform) {
        case EglPlatform::Surfaceless: {
            if (!hasExtension(client, "EGL_MESA_platform_surfaceless")) {
                why = "surfaceless: EGL_MESA_platform_surfaceless not supported by this EGL";
                return EGL_NO_DISPLAY;
            }
            EGLDisplay d = eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA,
                                                    EGL_DEFAULT_DISPLAY, nullptr);
            if (d == EGL_NO_DISPLAY)
                why = "surfaceless: eglGetPlatformDisplay failed: " + lastEglError();
            platformName = "surfaceless";
            return d;
        }
        case EglPlatform::Device: {
            if (!hasExtension(client, "EGL_EXT_platform_device")) {
                why = "device: EGL_EXT_platform_device not supported by this EGL";
                return EGL_NO_DISPLAY;
            }
            const auto devices = queryDevices();
            if (deviceIndex < 0 || deviceIndex >= static_cast<int>(devices.size())) {
                why = "device: no EGL device " + std::to_string(deviceIndex) + " (found " +
                      std::to_string(devices.size()) + "; screen.egl.device counts from 0)";
                return EGL_NO_DISPLAY;
            }
            EGLDisplay d = eglGetPlatformDisplayEXT(
                EGL_PLATFORM_DEVICE_EXT, devices[static_cast<std::size_t>(deviceIndex)], nullptr);
            if (d == EGL_NO_DISPLAY)
                why = "device: eglGetPlatformDisplay failed: " + lastEglError();
            platformName = "device " + std::to_string(deviceIndex);
            return d;
        }
        case EglPlatform::Default: {
            EGLDisplay d = eglGetDisplay(EGL_DEFAULT_DISPLAY);
            if (d == EGL_NO_DISPLAY)
                why = "default: eglGetDisplay failed: " + lastEglError();
            platformName = "default display";
            return d;
        }
        case EglPlatform::Auto:
            break;
        }
        return EGL_NO_DISPLAY;
    }

    // eglInitialize + context creation on `d`; false with `why` on failure.
    bool initialize(EGLDisplay d, bool debug, std::string& why) {
        EGLint major = 0, minor = 0;
        if (!eglInitialize(d, &major, &minor)) {
            why = platformName + ": eglInitialize failed: " + lastEglError();
            return false;
        }
        {
            std::lock_guard lock(g_displayMutex);
            ++g_displayUsers[d];
        }
        display = d;
        if (!eglBindAPI(EGL_OPENGL_API)) {
            why = platformName + ": desktop OpenGL not offered (eglBindAPI): " + lastEglError();
            return false;
        }
        const char* ext = eglQueryString(d, EGL_EXTENSIONS);
        const bool noConfig = hasExtension(ext, "EGL_KHR_no_config_context");
        const bool surfaceless = hasExtension(ext, "EGL_KHR_surfaceless_context");
        EGLConfig config = EGL_NO_CONFIG_KHR;
        if (!noConfig || !surfaceless) {
            const EGLint attribs[] = {EGL_SURFACE_TYPE,
                                      EGL_PBUFFER_BIT,
                                      EGL_RENDERABLE_TYPE,
                                      EGL_OPENGL_BIT,
                                      EGL_RED_SIZE,
                                      8,
                                      EGL_GREEN_SIZE,
                                      8,
                                      EGL_BLUE_SIZE,
                                      8,
                                      EGL_NONE};
            EGLint count = 0;
            if (!eglChooseConfig(d, attribs, &config, 1, &count) || count == 0) {
                why = platformName + ": no EGL config with OpenGL and pbuffer support";
                return false;
            }
        }
        const EGLint ctxAttribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                     3,
                                     EGL_CONTEXT_MINOR_VERSION,
                                     3,
                                     EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                     EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                     EGL_CONTEXT_OPENGL_DEBUG,
                                     debug ? EGL_TRUE : EGL_FALSE,
                                     EGL_NONE};
        context = eglCreateContext(d, config, EGL_NO_CONTEXT, ctxAttribs);
        if (context == EGL_NO_CONTEXT) {
            why = platformName + ": cannot create an OpenGL 3.3 core context: " + lastEglError();
            return false;
        }
        if (!surfaceless) {
            const EGLint pb[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
            surface = eglCreatePbufferSurface(d, config, pb);
            if (surface == EGL_NO_SURFACE) {
                why = platformName + ": cannot create a pbuffer: " + lastEglError();
                return false;
            }
        }
        if (!eglMakeCurrent(d, surface, surface, context)) {
            why = platformName + ": eglMakeCurrent failed: " + lastEglError();
            return false;
        }
        platform::pinGlDriversForLeakCheck();
        const char* vendor = eglQueryString(d, EGL_VENDOR);
        platformName = "EGL " + std::to_string(major) + "." + std::to_string(minor) + " " +
                       platformName + " (" + (vendor ? vendor : "?") + ")";
        return true;
    }

    void reset() {
        Impl empty;
        std::swap(display, empty.display);
        std::swap(context, empty.context);
        std::swap(surface, empty.surface);
        // `empty`'s destructor releases what a failed attempt created.
    }
};

EglContext::EglContext(const EglOptions& options, bool debug) : m_impl(std::make_unique<Impl>()) {
    std::vector<EglPlatform> order;
    if (options.platform == EglPlatform::Auto)
        order = {EglPlatform::Surfaceless, EglPlatform::Device, EglPlatform::Default};
    else
        order = {options.platform};

    std::string reasons;
    for (EglPlatform p : order) {
        std::string why;
        EGLDisplay d = m_impl->open(p, options.device, why);
        if (d != EGL_NO_DISPLAY && m_impl->initialize(d, debug, why)) {
            queryInfo(m_impl->platformName);
            return;
        }
        m_impl->reset();
        reasons += "\n  " + why;
    }
    throw Error("headless OpenGL: no usable EGL display (screen.egl.platform = " +
                std::string(toString(options.platform)) + "):" + reasons +
                "\n  install Mesa's EGL (libegl-mesa0 libgl1-mesa-dri) or a GPU driver with EGL, "
                "or run with a display and screen.mode = window");
}

EglContext::~EglContext() = default;

void EglContext::makeCurrent() {
    if (!eglMakeCurrent(m_impl->display, m_impl->surface, m_impl->surface, m_impl->context))
        throw Error("EGL: eglMakeCurrent failed: " + lastEglError());
}

std::vector<std::string> EglContext::listDevices() {
    std::vector<std::string> out;
    const auto devices = queryDevices();
    for (std::size_t i = 0; i < devices.size(); ++i)
        out.push_back(std::to_string(i) + ": " + describeDevice(devices[i]));
    return out;
}

} // namespace te
