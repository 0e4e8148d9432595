#include <algorithm>
#include <cctype>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/markers/Dictionary.hpp>
#include <utility>

namespace te {
namespace {

using cv::aruco::PREDEFINED_DICTIONARY_NAME;

const std::vector<std::pair<std::string, PREDEFINED_DICTIONARY_NAME>>& table() {
    static const std::vector<std::pair<std::string, PREDEFINED_DICTIONARY_NAME>> t = {
        {"DICT_4X4_50", cv::aruco::DICT_4X4_50},
        {"DICT_4X4_100", cv::aruco::DICT_4X4_100},
        {"DICT_4X4_250", cv::aruco::DICT_4X4_250},
        {"DICT_4X4_1000", cv::aruco::DICT_4X4_1000},
        {"DICT_5X5_50", cv::aruco::DICT_5X5_50},
        {"DICT_5X5_100", cv::aruco::DICT_5X5_100},
        {"DICT_5X5_250", cv::aruco::DICT_5X5_250},
        {"DICT_5X5_1000", cv::aruco::DICT_5X5_1000},
        {"DICT_6X6_50", cv::aruco::DICT_6X6_50},
        {"DICT_6X6_100", cv::aruco::DICT_6X6_100},
        {"DICT_6X6_250", cv::aruco::DICT_6X6_250},
        {"DICT_6X6_1000", cv::aruco::DICT_6X6_1000},
        {"DICT_7X7_50", cv::aruco::DICT_7X7_50},
        {"DICT_7X7_100", cv::aruco::DICT_7X7_100},
        {"DICT_7X7_250", cv::aruco::DICT_7X7_250},
        {"DICT_7X7_1000", cv::aruco::DICT_7X7_1000},
        {"DICT_ARUCO_ORIGINAL", cv::aruco::DICT_ARUCO_ORIGINAL},
        {"DICT_APRILTAG_16h5", cv::aruco::DICT_APRILTAG_16h5},
        {"DICT_APRILTAG_25h9", cv::aruco::DICT_APRILTAG_25h9},
        {"DICT_APRILTAG_36h10", cv::aruco::DICT_APRILTAG_36h10},
        {"DICT_APRILTAG_36h11", cv::aruco::DICT_APRILTAG_36h11},
    };
    return t;
}

std::string upper(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    return s;
}

} // namespace

const std::vector<std::string>& arucoDictionaryNames() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> n;
        for (const auto& [name, id] : table())
            n.push_back(name);
        return n;
    }();
    return names;
}

PREDEFINED_DICTIONARY_NAME arucoDictionaryId(const std::string& name) {
    const std::string key = upper(name);
    for (const auto& [n, id] : table())
        if (upper(n) == key)
            return id;
    std::string list;
    for (const auto& n : arucoDictionaryNames())
        list += (list.empty() ? "" : ", ") + n;
    throw Error("unknown ArUco dictionary '" + name + "'; valid names: " + list);
}

cv::Ptr<cv::aruco::Dictionary> arucoDictionary(const std::string& name) {
    return cv::aruco::getPredefinedDictionary(arucoDictionaryId(name));
}

} // namespace te
