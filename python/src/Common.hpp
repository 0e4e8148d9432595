// What the translation units of the Python module share: the bind functions
// each defines, the schema the module validates with, the exception the
// module raises for configuration problems and the NumPy conversions.
//
// NumPy arrays made from a cv::Mat share its pixels (the array keeps a
// reference to the Mat), arrays given to the module are wrapped without a
// copy; small matrices (poses, K) are copied into fresh arrays.
#pragma once

#include <glm/mat4x4.hpp>
#include <opencv2/core.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>
#include <string>
#include <thirdeye/config/ParameterList.hpp>
#include <thirdeye/config/Schema.hpp>
#include <thirdeye/core/Error.hpp>

namespace tepy {

namespace py = pybind11;

/// A te::Error caused by the configuration: raised as thirdeye.ConfigError.
struct ConfigError : te::Error {
    using te::Error::Error;
};

void bindCore(py::module_& m);     // Module.cpp: errors, Camera, Config
void bindTracking(py::module_& m); // Tracking.cpp: Tracker and its results
void bindSources(py::module_& m);  // Sources.cpp: frames, sources, calibration, sheets

/// The input and tracker groups of the framework schema: what the module reads.
const te::Schema& moduleSchema();

/// `config` (or an empty list) with keyword overrides applied under
/// `prefix` ("tracker." ...), reduced to the groups of moduleSchema(),
/// validated and completed with the defaults. Throws ConfigError.
/// `special` maps keyword names to full paths outside the prefix.
te::ParameterList resolveConfig(const te::ParameterList* config, const std::string& prefix,
                                const py::kwargs& overrides,
                                const std::vector<std::pair<std::string, std::string>>& special);

/// Python value → configuration value (bool, int, float, str, os.PathLike,
/// lists of those); TypeError otherwise.
te::Value toValue(py::handle value);

/// A (rows, cols) float64 array copied from a fixed-size matrix.
template <int R, int C>
py::array_t<double> matxToArray(const cv::Matx<double, R, C>& m) {
    py::array_t<double> a({R, C});
    auto v = a.mutable_unchecked<2>();
    for (int r = 0; r < R; ++r)
        for (int c = 0; c < C; ++c)
            v(r, c) = m(r, c);
    return a;
}

inline py::array_t<double> vecToArray(const cv::Vec3d& v) {
    py::array_t<double> a(3);
    auto w = a.mutable_unchecked<1>();
    for (int i = 0; i < 3; ++i)
        w(i) = v[i];
    return a;
}

/// glm is column-major; the array is row-major as printed (a[row, col]).
inline py::array_t<float> glmToArray(const glm::mat4& m) {
    py::array_t<float> a({4, 4});
    auto v = a.mutable_unchecked<2>();
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            v(r, c) = m[c][r];
    return a;
}

/// An 8-bit array sharing `mat`'s pixels: (rows, cols) for one channel,
/// (rows, cols, channels) otherwise. The array keeps the Mat alive.
inline py::array matToArray(const cv::Mat& mat) {
    auto* keep = new cv::Mat(mat);
    py::capsule owner(keep, [](void* p) { delete static_cast<cv::Mat*>(p); });
    const auto es = static_cast<py::ssize_t>(mat.elemSize1());
    const auto cn = static_cast<py::ssize_t>(mat.channels());
    const auto step = static_cast<py::ssize_t>(mat.step[0]);
    py::dtype dt = mat.depth() == CV_8U    ? py::dtype::of<std::uint8_t>()
                   : mat.depth() == CV_16U ? py::dtype::of<std::uint16_t>()
                   : mat.depth() == CV_32F ? py::dtype::of<float>()
                                           : py::dtype::of<double>();
    if (cn == 1)
        return py::array(dt,
                         {static_cast<py::ssize_t>(mat.rows), static_cast<py::ssize_t>(mat.cols)},
                         {step, es}, keep->data, owner);
    return py::array(dt,
                     {static_cast<py::ssize_t>(mat.rows), static_cast<py::ssize_t>(mat.cols), cn},
                     {step, es * cn, es}, keep->data, owner);
}

/// A cv::Mat header over an 8-bit array's buffer (no copy): 1-D, 2-D, or
/// 3-D with up to 4 channels, pixels contiguous within each row (rows may
/// be strided, as in a crop). `what` names the argument in errors.
/// TypeError for another dtype, ValueError for another layout.
cv::Mat arrayToMat(const py::array& array, const std::string& what);

} // namespace tepy
