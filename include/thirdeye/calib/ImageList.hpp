// ImageList: the photos for `thirdeye calibrate`, from image files, globs
// ("calib/*.jpg", quoted so the shell leaves them) and folders (their image
// files, not recursing), each group sorted by name.
//
//   auto files = te::listImages({"shots/", "extra/left*.png"});
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace te {

/// Files with an image extension (.jpg .jpeg .png .bmp .tif .tiff .webp
/// .pgm .ppm .pnm, any case) are taken from folders and globs; a file named
/// explicitly is taken whatever its extension. Throws te::Error when a named
/// file does not exist or when nothing at all is found (naming the specs).
std::vector<std::filesystem::path> listImages(const std::vector<std::string>& specs);

} // namespace te
