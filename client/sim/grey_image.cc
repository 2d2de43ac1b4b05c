#include "client/sim/grey_image.h"

#include <fstream>
#include <string>
#include <system_error>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

namespace placegraph::sim {
namespace {

// OpenCV stores colour as BGR(A): the file's first channel (red) is the third.
int FirstFileChannel(int channels) { return channels >= 3 ? 2 : 0; }

Result<GreyImage> FromMat(const cv::Mat& mat) {
  GreyImage image;
  image.width = mat.cols;
  image.height = mat.rows;
  image.pixels.resize(static_cast<size_t>(mat.cols) * static_cast<size_t>(mat.rows));
  const int channels = mat.channels();
  const int channel = FirstFileChannel(channels);
  for (int r = 0; r < mat.rows; ++r) {
    for (int c = 0; c < mat.cols; ++c) {
      uint8_t v = 0;
      if (mat.depth() == CV_8U) {
        v = mat.ptr<uint8_t>(r)[c * channels + channel];
      } else {
        v = static_cast<uint8_t>(mat.ptr<uint16_t>(r)[c * channels + channel] >> 8);
      }
      image.pixels[static_cast<size_t>(r) * static_cast<size_t>(mat.cols) + static_cast<size_t>(c)] = v;
    }
  }
  return image;
}

Status WritePgm(const std::filesystem::path& path, const GreyImage& image) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) return Internal("cannot open '" + path.string() + "' for writing");
  out << "P5\n" << image.width << " " << image.height << "\n255\n";
  out.write(reinterpret_cast<const char*>(image.pixels.data()),
            static_cast<std::streamsize>(image.pixels.size()));
  out.close();
  if (!out) return Internal("failed writing '" + path.string() + "'");
  return Status::Ok();
}

}  // namespace

Result<GreyImage> ReadGreyImage(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    return NotFound("image file '" + path.string() + "' does not exist");
  }
  try {
    const cv::Mat mat = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
    if (mat.empty()) return InvalidArgument("cannot decode image file '" + path.string() + "'");
    if (mat.depth() != CV_8U && mat.depth() != CV_16U) {
      return InvalidArgument("image file '" + path.string() + "' is neither 8- nor 16-bit");
    }
    return FromMat(mat);
  } catch (const cv::Exception& e) {
    return InvalidArgument("cannot decode image file '" + path.string() + "': " + e.what());
  }
}

Status WriteGreyImage(const std::filesystem::path& path, const GreyImage& image) {
  if (path.extension() != ".png") return WritePgm(path, image);
  try {
    cv::Mat mat(image.height, image.width, CV_8UC1, const_cast<uint8_t*>(image.pixels.data()));
    if (!cv::imwrite(path.string(), mat)) return Internal("cannot write '" + path.string() + "'");
  } catch (const cv::Exception& e) {
    return Internal("cannot write '" + path.string() + "': " + e.what());
  }
  return Status::Ok();
}

}  // namespace placegraph::sim
