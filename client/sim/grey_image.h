// An 8-bit single-channel image in memory and its file I/O (PNG, PGM, ... via OpenCV).
// The grid and room-label loaders read through it; OpenCV stays inside grey_image.cc.
#ifndef PLACEGRAPH_CLIENT_SIM_GREY_IMAGE_H_
#define PLACEGRAPH_CLIENT_SIM_GREY_IMAGE_H_

#include <cstdint>
#include <filesystem>
#include <vector>

#include "service/core/status.h"

namespace placegraph::sim {

// Row-major, row 0 at the top, as in the file.
struct GreyImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> pixels;

  uint8_t at(int column, int row) const {
    return pixels[static_cast<size_t>(row) * static_cast<size_t>(width) + static_cast<size_t>(column)];
  }
};

// Reads any image OpenCV decodes. Colour files give their first channel (red), 16-bit
// files their high byte; alpha is ignored. NOT_FOUND when the file is missing,
// INVALID_ARGUMENT when it cannot be decoded; the message names the file.
Result<GreyImage> ReadGreyImage(const std::filesystem::path& path);

// Writes a binary PGM (P5) or, for a ".png" path, a PNG. INTERNAL on an I/O failure.
Status WriteGreyImage(const std::filesystem::path& path, const GreyImage& image);

}  // namespace placegraph::sim

#endif  // PLACEGRAPH_CLIENT_SIM_GREY_IMAGE_H_
