#pragma once
// PNG files through libpng: 8-bit gray, RGB or RGBA rows, top row first.
#include <string>
#include <vector>

namespace of {

struct Image {
    int width = 0, height = 0, channels = 4;  // 1, 3 or 4
    std::vector<uint8_t> pixels;              // height * width * channels
};

void write_png(const std::string& path, const Image& img);  // throws InvalidInput / std::runtime_error
Image read_png(const std::string& path);                    // expands to 8-bit; throws FileFormatError

}  // namespace of
