#include "mapwriter.h"

#include "numbertext.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>

namespace radar::mapping {

namespace {

std::string baseName(const std::string &path)
{
    const auto slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

bool writeBytes(const std::string &path, const void *data, std::size_t size, std::string &error)
{
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    if (!f) {
        error = path + ": cannot create the file (" + std::strerror(errno) + ")";
        return false;
    }
    f.write(static_cast<const char *>(data), static_cast<std::streamsize>(size));
    if (!f) {
        error = path + ": write failed";
        return false;
    }
    return true;
}

std::uint8_t mix(double a, double b, double t) { return static_cast<std::uint8_t>(std::lround(a + (b - a) * t)); }

void line(RgbImage &img, int x0, int y0, int x1, int y1, const std::uint8_t c[3])
{
    const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
    const int stepX = x0 < x1 ? 1 : -1, stepY = y0 < y1 ? 1 : -1;
    int err = dx + dy;
    for (int guard = 0; guard < 1000000; ++guard) {
        img.set(x0, y0, c[0], c[1], c[2]);
        if (x0 == x1 && y0 == y1)
            break;
        const int e2 = 2 * err;
        if (e2 >= dy) {
            err += dy;
            x0 += stepX;
        }
        if (e2 <= dx) {
            err += dx;
            y0 += stepY;
        }
    }
}

} // namespace

std::uint8_t trinary(float p, bool observed)
{
    if (!observed)
        return kPgmUnknown;
    if (p > static_cast<float>(kOccupiedThresh))
        return kPgmOccupied;
    if (p < static_cast<float>(kFreeThresh))
        return kPgmFree;
    return kPgmUnknown;
}

std::vector<std::uint8_t> encodePgm(const MapSnapshot &s)
{
    const std::string header = "P5\n" + std::to_string(s.width) + " " + std::to_string(s.height) + "\n255\n";
    std::vector<std::uint8_t> out(header.begin(), header.end());
    out.reserve(out.size() + s.cells());
    for (int row = s.height - 1; row >= 0; --row)
        for (int col = 0; col < s.width; ++col) {
            const std::size_t i = s.index(col, row);
            out.push_back(trinary(s.occupancy[i], s.observed(i)));
        }
    return out;
}

std::string yamlText(const MapSnapshot &s, const std::string &imageFile)
{
    // C-locale numbers: map_server reads "0.050000", not the "0,050000" of a Czech locale.
    return formatText("image: %s\nmode: trinary\nresolution: %.6f\norigin: [%.6f, %.6f, 0.0]\nnegate: 0\n"
                      "occupied_thresh: 0.65\nfree_thresh: 0.196\n",
                      imageFile, s.resolution, s.originXm(), s.originYm());
}

bool writeRosMap(const MapSnapshot &s, const std::string &prefix, std::string &error)
{
    if (s.width <= 0 || s.height <= 0) {
        error = "the map is empty: no measurement reached any cell";
        return false;
    }
    const std::vector<std::uint8_t> pgm = encodePgm(s);
    if (!writeBytes(prefix + ".pgm", pgm.data(), pgm.size(), error))
        return false;
    const std::string yaml = yamlText(s, baseName(prefix) + ".pgm");
    return writeBytes(prefix + ".yaml", yaml.data(), yaml.size(), error);
}

CellRgb occupancyColour(float pIn, bool observed)
{
    if (!observed)
        return {150, 150, 150};
    const double p = pIn, base[3] = {222, 205, 170};
    std::uint8_t c[3];
    if (p < 0.5) {
        const double t = std::min(1.0, (0.5 - p) / 0.5);
        for (int ch = 0; ch < 3; ++ch)
            c[ch] = mix(base[ch], 255, t);
    } else {
        const double t = std::min(1.0, (p - 0.5) / 0.5);
        for (int ch = 0; ch < 3; ++ch)
            c[ch] = mix(base[ch], 0, std::sqrt(t));
    }
    return {c[0], c[1], c[2]};
}

RgbImage renderImage(const MapSnapshot &s, const ImageOptions &o)
{
    const int k = std::max(1, o.scale);
    RgbImage img(s.width * k, s.height * k);
    for (int row = 0; row < s.height; ++row)
        for (int col = 0; col < s.width; ++col) {
            const std::size_t i = s.index(col, row);
            const CellRgb c = occupancyColour(s.occupancy.empty() ? 0.5f : s.occupancy[i], s.observed(i));
            const int y = (s.height - 1 - row) * k;
            for (int dy = 0; dy < k; ++dy)
                for (int dx = 0; dx < k; ++dx)
                    img.set(col * k + dx, y + dy, c.r, c.g, c.b);
        }
    auto px = [&](double x) { return static_cast<int>(std::floor((x / s.resolution - s.originX) * k)); };
    auto py = [&](double y) { return s.height * k - 1 - static_cast<int>(std::floor((y / s.resolution - s.originY) * k)); };
    if (o.normals && !s.normalX.empty()) {
        const std::uint8_t red[3] = {220, 30, 30};
        const int every = std::max(1, static_cast<int>(std::lround(0.25 / s.resolution)));
        for (int row = 0; row < s.height; row += every)
            for (int col = 0; col < s.width; col += every) {
                const std::size_t i = s.index(col, row);
                if (!(s.occupancy[i] > kOccupiedThresh) || (s.normalX[i] == 0 && s.normalY[i] == 0))
                    continue;
                const double x = s.cellCentreX(col), y = s.cellCentreY(row), len = 0.3;
                line(img, px(x), py(y), px(x + len * s.normalX[i]), py(y + len * s.normalY[i]), red);
            }
    }
    if (o.trajectory && s.trajectory.size() > 1) {
        const std::uint8_t blue[3] = {30, 80, 220};
        for (std::size_t i = 1; i < s.trajectory.size(); ++i)
            line(img, px(s.trajectory[i - 1].x), py(s.trajectory[i - 1].y), px(s.trajectory[i].x),
                 py(s.trajectory[i].y), blue);
    }
    return img;
}

bool writeImage(const MapSnapshot &s, const std::string &path, const ImageOptions &options, std::string &error)
{
    if (s.width <= 0 || s.height <= 0) {
        error = "the map is empty: no measurement reached any cell";
        return false;
    }
    return writePng(renderImage(s, options), path, error);
}

} // namespace radar::mapping
