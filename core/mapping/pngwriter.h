#pragma once
// PNG output (8-bit RGB, through libpng) for the people-facing map image.

#include <cstdint>
#include <string>
#include <vector>

namespace radar::mapping {

struct RgbImage {
    int width = 0, height = 0;
    std::vector<std::uint8_t> rgb; // row-major from the top row, 3 bytes per pixel

    RgbImage() = default;
    RgbImage(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3, 0) {}
    void set(int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b)
    {
        if (x < 0 || y < 0 || x >= width || y >= height)
            return;
        std::uint8_t *p = &rgb[(static_cast<std::size_t>(y) * width + x) * 3];
        p[0] = r;
        p[1] = g;
        p[2] = b;
    }
};

// Encodes the image as PNG bytes.
std::vector<std::uint8_t> encodePng(const RgbImage &image);
// Writes the PNG file; on failure returns false and `error` names the file and the reason.
bool writePng(const RgbImage &image, const std::string &path, std::string &error);

} // namespace radar::mapping
