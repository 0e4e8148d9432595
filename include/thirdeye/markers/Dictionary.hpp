// Marker dictionaries by name: OpenCV ArUco's predefined dictionaries
// ("DICT_4X4_50" ... "DICT_ARUCO_ORIGINAL", "DICT_APRILTAG_36h11" ...).
// Used by the synthetic input, the tracker, board definitions and `thirdeye markers`.
#pragma once

#include <opencv2/aruco.hpp>
#include <string>
#include <vector>

namespace te {

/// Every accepted dictionary name, in OpenCV's order.
const std::vector<std::string>& arucoDictionaryNames();
/// The predefined dictionary called `name` (exact, case-insensitive);
/// throws te::Error listing the valid names when unknown.
cv::Ptr<cv::aruco::Dictionary> arucoDictionary(const std::string& name);
/// OpenCV's enum value for `name` (same rules).
cv::aruco::PREDEFINED_DICTIONARY_NAME arucoDictionaryId(const std::string& name);

} // namespace te
