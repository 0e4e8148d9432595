// The extension module thirdeye._core: errors, Camera and Config here, the
// tracker and the sources in their own files (few translation units:
// pybind11 compiles slowly).
#include "Common.hpp"

#include <filesystem>
#include <thirdeye/core/CameraIntrinsics.hpp>
#include <thirdeye/core/CameraModel.hpp>
#include <thirdeye/input/InputOptions.hpp>
#include <thirdeye/tracking/TrackerOptions.hpp>

namespace tepy {

namespace {

// Runs `fn`, turning any te::Error into a ConfigError (thirdeye.ConfigError).
template <class F>
auto asConfigError(F&& fn) -> decltype(fn()) {
    try {
        return fn();
    } catch (const ConfigError&) {
        throw;
    } catch (const te::Error& e) {
        throw ConfigError(e.what());
    }
}

py::object fromValue(const te::Value& v) {
    switch (v.type()) {
    case te::ValueType::Int:
        return py::int_(v.asInt());
    case te::ValueType::Float:
        return py::float_(v.asFloat());
    case te::ValueType::Bool:
        return py::bool_(v.asBool());
    case te::ValueType::String:
        return py::str(v.asString());
    case te::ValueType::List: {
        py::list l;
        for (const te::Value& e : v.asList())
            l.append(fromValue(e));
        return l;
    }
    case te::ValueType::Group:
        break;
    }
    return py::none();
}

py::dict groupToDict(const te::ParameterList& pl, const std::string& group) {
    py::dict d;
    for (const std::string& child : pl.children(group)) {
        const std::string path = group.empty() ? child : group + "." + child;
        if (pl.isGroup(path))
            d[py::str(child)] = groupToDict(pl, path);
        else
            d[py::str(child)] = fromValue(pl.value(path));
    }
    return d;
}

// get(key, type): the value converted as ParameterList::get<T> would (its
// errors name the key, both types and where the value was written).
py::object typedGet(const te::ParameterList& pl, const std::string& key, const py::object& type) {
    const py::module_ builtins = py::module_::import("builtins");
    if (type.is(builtins.attr("int")))
        return py::int_(pl.get<std::int64_t>(key));
    if (type.is(builtins.attr("float")))
        return py::float_(pl.get<double>(key));
    if (type.is(builtins.attr("bool")))
        return py::bool_(pl.get<bool>(key));
    if (type.is(builtins.attr("str")))
        return py::str(pl.get<std::string>(key));
    if (type.is(builtins.attr("list"))) {
        const te::Value& v = pl.value(key);
        if (v.isList())
            return fromValue(v);
        py::list l;
        l.append(fromValue(v));
        return l;
    }
    throw py::type_error("Config.get: type must be int, float, bool, str or list, not " +
                         py::repr(type).cast<std::string>());
}

std::string keyError(const std::string& key) {
    return "'" + key + "': no such key in the configuration";
}

} // namespace

const te::Schema& moduleSchema() {
    static const te::Schema schema = [] {
        te::Schema s;
        te::declareInputParameters(s);
        te::declareTrackerParameters(s);
        return s;
    }();
    return schema;
}

te::Value toValue(py::handle value) {
    if (py::isinstance<py::bool_>(value))
        return te::Value(value.cast<bool>());
    if (py::isinstance<py::int_>(value))
        return te::Value(value.cast<std::int64_t>());
    if (py::isinstance<py::float_>(value))
        return te::Value(value.cast<double>());
    if (py::isinstance<py::str>(value))
        return te::Value(value.cast<std::string>());
    if (py::hasattr(value, "__fspath__"))
        return te::Value(py::str(value.attr("__fspath__")()).cast<std::string>());
    if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
        te::Value::List l;
        for (py::handle e : value)
            l.push_back(toValue(e));
        return te::Value(std::move(l));
    }
    // NumPy scalars and arrays of numbers.
    if (py::hasattr(value, "tolist") && py::hasattr(value, "dtype"))
        return toValue(value.attr("tolist")());
    throw py::type_error("a configuration value must be bool, int, float, str, a path or a list "
                         "of those, not " +
                         py::str(py::type::of(value).attr("__name__")).cast<std::string>());
}

namespace {

void addOverrides(te::ParameterList& pl, const std::string& prefix, const py::dict& values,
                  const std::vector<std::pair<std::string, std::string>>& special) {
    for (auto [k, v] : values) {
        const std::string name = py::str(k).cast<std::string>();
        std::string path;
        for (const auto& [keyword, full] : special)
            if (keyword == name)
                path = full;
        if (path.empty()) {
            path = prefix + name;
            for (char& c : path)
                if (c == '_')
                    c = '.'; // keys have no underscores: aruco_dictionary is aruco.dictionary
        }
        if (py::isinstance<py::dict>(v)) {
            addOverrides(pl, path + ".", v.cast<py::dict>(), {});
            continue;
        }
        pl.set(path, toValue(v), {"keyword argument " + name, 0, 0});
    }
}

} // namespace

te::ParameterList resolveConfig(const te::ParameterList* config, const std::string& prefix,
                                const py::kwargs& overrides,
                                const std::vector<std::pair<std::string, std::string>>& special) {
    te::ParameterList pl = config ? *config : te::ParameterList();
    // Framework configuration files carry render, app, effects ... groups:
    // only what the module reads is validated.
    for (const std::string& child : pl.children(""))
        if (child != "input" && child != "tracker")
            pl.remove(child);
    return asConfigError([&] {
        addOverrides(pl, prefix, overrides, special);
        moduleSchema().validate(pl);
        moduleSchema().applyDefaults(pl);
        return pl;
    });
}

cv::Mat arrayToMat(const py::array& a, const std::string& what) {
    const py::dtype dt = a.dtype();
    if (dt.kind() != 'u' || dt.itemsize() != 1)
        throw py::type_error(what + ": the array must be of dtype uint8, not " +
                             py::str(static_cast<const py::handle&>(dt)).cast<std::string>());
    const auto nd = a.ndim();
    if (nd < 1 || nd > 3)
        throw py::value_error(what + ": the array must have 1, 2 or 3 dimensions, not " +
                              std::to_string(nd));
    const int rows = nd == 1 ? 1 : static_cast<int>(a.shape(0));
    const int cols = static_cast<int>(nd == 1 ? a.shape(0) : a.shape(1));
    const int channels = nd == 3 ? static_cast<int>(a.shape(2)) : 1;
    if (channels < 1 || channels > 4)
        throw py::value_error(what + ": a 3-D array must have 1 to 4 channels (H x W x C), not " +
                              std::to_string(channels));
    if (rows == 0 || cols == 0)
        return cv::Mat();
    // Pixels must be contiguous within a row; rows may be strided (a crop).
    bool ok = (nd == 1 || a.strides(nd - 1) == 1) && (nd < 3 || a.strides(1) == channels);
    if (nd == 1)
        ok = a.strides(0) == 1;
    const py::ssize_t rowStep = nd == 1 ? cols : a.strides(0);
    ok = ok && (rows <= 1 || rowStep >= static_cast<py::ssize_t>(cols) * channels);
    if (!ok) {
        std::string s;
        for (py::ssize_t i = 0; i < nd; ++i)
            s += (i ? ", " : "") + std::to_string(a.strides(i));
        throw py::value_error(what +
                              ": the array's pixels are not contiguous within its rows "
                              "(strides (" +
                              s + ")); pass numpy.ascontiguousarray(image)");
    }
    auto* data = static_cast<std::uint8_t*>(const_cast<void*>(a.data()));
    return cv::Mat(rows, cols, CV_8UC(channels), data,
                   rows <= 1 ? std::size_t{cv::Mat::AUTO_STEP} : static_cast<std::size_t>(rowStep));
}

void bindCore(py::module_& m) {
    static py::exception<te::Error> error(m, "Error", PyExc_RuntimeError);
    static py::exception<ConfigError> configError(m, "ConfigError", error.ptr());
    error.doc() = "A failure the user can cause (a missing file, bad input); the message says "
                  "where and what to do.";
    configError.doc() = "A configuration problem: the message names the file:line:column or the "
                        "keyword, and suggests the key meant for a near miss.";
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p)
                std::rethrow_exception(p);
        } catch (const ConfigError& e) {
            PyErr_SetString(configError.ptr(), e.what());
        } catch (const te::Error& e) {
            PyErr_SetString(error.ptr(), e.what());
        }
    });

    py::class_<te::CameraIntrinsics>(m, "Camera", R"doc(
A pinhole camera with OpenCV's lens distortion model, OpenCV conventions
(x right, y down, z forward; the centre of the top-left pixel at (0, 0)).

    cam = thirdeye.Camera(K, distortion=[k1, k2, p1, p2, k3], size=(1920, 1080))
    cam = thirdeye.Camera.from_file("camera.yml")   # OpenCV calibration file
)doc")
        .def(py::init([](const py::array_t<double, py::array::forcecast>& K,
                         std::optional<std::vector<double>> distortion,
                         std::optional<std::pair<int, int>> size) {
                 if (K.ndim() != 2 || K.shape(0) != 3 || K.shape(1) != 3)
                     throw py::value_error("Camera: K must be a 3x3 matrix");
                 te::CameraIntrinsics c;
                 auto k = K.unchecked<2>();
                 for (int r = 0; r < 3; ++r)
                     for (int col = 0; col < 3; ++col)
                         c.K(r, col) = k(r, col);
                 if (distortion) {
                     const auto n = distortion->size();
                     if (n != 4 && n != 5 && n != 8 && n != 12 && n != 14)
                         throw py::value_error("Camera: distortion must have 4, 5, 8, 12 or 14 "
                                               "coefficients (k1 k2 p1 p2 [k3 ...]), not " +
                                               std::to_string(n));
                     c.distortion = cv::Mat(*distortion, true).reshape(1, 1);
                 }
                 if (size)
                     c.imageSize = cv::Size(size->first, size->second);
                 return c;
             }),
             py::arg("K"), py::arg("distortion") = py::none(), py::arg("size") = py::none())
        .def_static(
            "from_file",
            [](const std::filesystem::path& file) {
                return te::CameraModel::fromFile(file, "Camera.from_file").intrinsics();
            },
            py::arg("path"), "Loads an OpenCV calibration file (YAML/XML/JSON FileStorage).")
        .def_static(
            "from_fov",
            [](double fov, std::pair<int, int> size) {
                return te::CameraModel::fromFieldOfView(fov, cv::Size(size.first, size.second))
                    .intrinsics();
            },
            py::arg("fov"), py::arg("size"),
            "A distortion-free pinhole with `fov` degrees across the width of `size` (w, h).")
        .def_property_readonly(
            "K", [](const te::CameraIntrinsics& c) { return matxToArray(c.K); },
            "3x3 float64 camera matrix (a copy).")
        .def_property_readonly(
            "distortion",
            [](const te::CameraIntrinsics& c) {
                cv::Mat d;
                c.distortion.convertTo(d, CV_64F);
                std::vector<double> v(d.begin<double>(), d.end<double>());
                return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
            },
            "Distortion coefficients k1 k2 p1 p2 [k3 [k4 k5 k6]] (float64, a copy).")
        .def_property_readonly(
            "size",
            [](const te::CameraIntrinsics& c) -> py::object {
                if (c.imageSize.width <= 0)
                    return py::none();
                return py::make_tuple(c.imageSize.width, c.imageSize.height);
            },
            "(width, height) the camera matrix is valid for, or None.")
        .def_property_readonly("fx", &te::CameraIntrinsics::fx)
        .def_property_readonly("fy", &te::CameraIntrinsics::fy)
        .def_property_readonly("cx", &te::CameraIntrinsics::cx)
        .def_property_readonly("cy", &te::CameraIntrinsics::cy)
        .def("__repr__", [](const te::CameraIntrinsics& c) {
            return "Camera(fx=" + std::to_string(c.fx()) + ", fy=" + std::to_string(c.fy()) +
                   ", cx=" + std::to_string(c.cx()) + ", cy=" + std::to_string(c.cy()) +
                   ", size=" + std::to_string(c.imageSize.width) + "x" +
                   std::to_string(c.imageSize.height) + ")";
        });

    py::class_<te::ParameterList>(m, "Config", R"doc(
A ThirdEye configuration: the tree of .plf files (docs/config-format.md),
merged in order (later wins), with keyword-style overrides.

    cfg = thirdeye.Config("configs/demo.plf")
    cfg.load("more.plf")                # merged over it
    cfg.set("tracker.fov", 55)
    cfg.get("tracker.fov")              # 55 (int), cfg.get("tracker.fov", float) -> 55.0
    cfg.to_dict()["tracker"]["fov"]

Parse errors, bad types and (on validate() or use by a Tracker or a source)
unknown keys raise thirdeye.ConfigError with file:line:column, the line
quoted and a "did you mean" suggestion.
)doc")
        .def(py::init([](std::optional<std::filesystem::path> file) {
                 return asConfigError(
                     [&] { return file ? te::ParameterList(*file) : te::ParameterList(); });
             }),
             py::arg("path") = py::none(), "An empty configuration, or the one in the .plf file.")
        .def_static(
            "from_string",
            [](const std::string& text, const std::string& name) {
                return asConfigError([&] { return te::ParameterList::fromString(text, name); });
            },
            py::arg("text"), py::arg("name") = "<string>",
            "Parses .plf text; `name` stands for the file in error messages.")
        .def_static(
            "defaults",
            [] {
                te::ParameterList pl;
                moduleSchema().applyDefaults(pl);
                return pl;
            },
            "Every input and tracker parameter with its default value.")
        .def(
            "load",
            [](te::ParameterList& pl, const std::filesystem::path& file) {
                asConfigError([&] { pl.load(file); });
            },
            py::arg("path"), "Parses the .plf file and merges it over this configuration.")
        .def(
            "load_string",
            [](te::ParameterList& pl, const std::string& text, const std::string& name) {
                asConfigError([&] { pl.loadString(text, name); });
            },
            py::arg("text"), py::arg("name") = "<string>")
        .def(
            "merge", [](te::ParameterList& pl, const te::ParameterList& other) { pl.merge(other); },
            py::arg("other"), "Merges another configuration over this one (later wins).")
        .def(
            "set",
            [](te::ParameterList& pl, const std::string& key, const py::object& value) {
                te::Value v = toValue(value);
                asConfigError([&] { pl.set(key, std::move(v), {"Config.set", 0, 0}); });
            },
            py::arg("key"), py::arg("value"),
            "Sets a value by dotted path (\"tracker.fov\"), adding missing groups.")
        .def(
            "apply_override",
            [](te::ParameterList& pl, const std::string& assignment) {
                asConfigError([&] { pl.applyOverride(assignment); });
            },
            py::arg("assignment"), "Applies \"path=value\" as the CLI's --set does.")
        .def(
            "get",
            [](const te::ParameterList& pl, const std::string& key, const py::object& type,
               const py::object& fallback) -> py::object {
                if (!pl.has(key)) {
                    if (!fallback.is(py::ellipsis()))
                        return fallback;
                    throw py::key_error(keyError(key));
                }
                if (pl.isGroup(key))
                    return groupToDict(pl, key);
                if (type.is_none())
                    return fromValue(pl.value(key));
                return asConfigError([&] { return typedGet(pl, key, type); });
            },
            py::arg("key"), py::arg("type") = py::none(), py::arg("default") = py::ellipsis(),
            R"doc(The value at `key` as stored (int, float, bool, str, list; a group as a
dict), or converted to `type` (int, float, bool, str, list) with the
configuration's rules: an int is accepted for a float, never the reverse
(ConfigError naming the key, both types and file:line:column).
KeyError when missing, unless `default` is given.)doc")
        .def("__contains__",
             [](const te::ParameterList& pl, const std::string& key) { return pl.has(key); })
        .def("__getitem__",
             [](const te::ParameterList& pl, const std::string& key) -> py::object {
                 if (!pl.has(key))
                     throw py::key_error(keyError(key));
                 if (pl.isGroup(key))
                     return groupToDict(pl, key);
                 return fromValue(pl.value(key));
             })
        .def("__setitem__",
             [](te::ParameterList& pl, const std::string& key, const py::object& value) {
                 te::Value v = toValue(value);
                 asConfigError([&] { pl.set(key, std::move(v), {"Config.set", 0, 0}); });
             })
        .def(
            "remove", [](te::ParameterList& pl, const std::string& key) { return pl.remove(key); },
            py::arg("key"), "Removes a key or group; returns whether it existed.")
        .def("keys", &te::ParameterList::keys, "Every value's dotted path, in file order.")
        .def(
            "location",
            [](const te::ParameterList& pl, const std::string& key) {
                if (!pl.has(key))
                    throw py::key_error(keyError(key));
                return pl.locationOf(key).str();
            },
            py::arg("key"), "Where the value was written: \"file:line:column\".")
        .def(
            "to_dict", [](const te::ParameterList& pl) { return groupToDict(pl, ""); },
            "The whole tree as nested dicts.")
        .def("to_plf", &te::ParameterList::toPlf, "The tree as .plf text that parses back equal.")
        .def(
            "save",
            [](const te::ParameterList& pl, const std::filesystem::path& file) {
                asConfigError([&] { pl.save(file); });
            },
            py::arg("path"))
        .def(
            "validate",
            [](const te::ParameterList& pl) { resolveConfig(&pl, "", py::kwargs(), {}); },
            "Checks the input and tracker groups against the schema (ConfigError if wrong).")
        .def("__eq__",
             [](const te::ParameterList& a, const te::ParameterList& b) { return a == b; })
        .def("__repr__", [](const te::ParameterList& pl) {
            return "<thirdeye.Config with " + std::to_string(pl.keys().size()) + " values>";
        });
}

} // namespace tepy

PYBIND11_MODULE(_core, m) {
    m.doc() = "ThirdEye's tracker, synthetic ground truth, configuration, input sources and "
              "calibration (see docs/python.md).";
    tepy::bindCore(m);
    tepy::bindTracking(m);
    tepy::bindSources(m);
}
